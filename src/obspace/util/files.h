// Small file helpers shared by the learner, the executors, the search stage,
// the report and the CLI: every record is written whole or not at all, and
// any I/O error becomes one line naming the file and the cause.
#pragma once

#include <string>

namespace obspace {

// The whole file as text ("" when it cannot be read).
std::string ReadTextFile(const std::string& path);

// Writes `bytes` to path.tmp.<pid>.<n>, flushes it to disk (fsync) and renames it over
// `path`: a reader sees the old or the new file, never half of one, and a
// full disk keeps the last good file. On any error (ENOSPC, EROFS, EIO, ...)
// the temporary file is removed and std::runtime_error says
// "cannot write 'path': <cause>".
void WriteFileAtomic(const std::string& path, const std::string& bytes);

// Appends `text` to `path` (created if missing), flushed; throws like
// WriteFileAtomic on any error.
void AppendToFile(const std::string& path, const std::string& text);

// Refuses a name that comes from a file (an experiment's, a task's, a
// search variant's, a preset's) and that a path would be built from: empty,
// "." or "..", or holding '/', '\\', "..", or a control character. `what`
// names it ("experiment name"); throws std::invalid_argument with one line.
void CheckFolderName(const std::string& what, const std::string& name);

// `text` as one folder name: '/', '\\' and control characters become '_'
// and ".." becomes "__" (a default folder name built from a space's text).
std::string SafeFolderName(const std::string& text);

// Creates `dir` (and its parents) and checks that it lies inside `root`
// once symlinks are resolved: a symlink in a results folder that points out
// of it is refused, not written through. Throws std::runtime_error naming
// both folders.
void MakeDirInside(const std::string& root, const std::string& dir);

// An exclusive lock on a folder (an OS file lock on <dir>/.obspace.lock,
// released by the kernel when the holder exits or is killed, so no stale
// lock survives kill -9). The holder's pid is written into the lock file.
class FolderLock {
 public:
  // Takes the lock, creating the folder if needed. If another process holds
  // it: with `wait`, blocks until it is free; without, throws
  // std::runtime_error naming the folder and the holder's pid.
  FolderLock(const std::string& dir, bool wait = false);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace obspace
