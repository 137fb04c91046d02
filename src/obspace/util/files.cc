#include "obspace/util/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace obspace {
namespace {

[[noreturn]] void Fail(const std::string& path, int err) {
  throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
}

// Writes all of `bytes` to fd; returns 0 or the errno of the failure.
int WriteAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<size_t>(n);
  }
  return 0;
}

// Flushes a rename in `path`'s folder to disk (best effort: some file
// systems cannot fsync a folder).
void SyncFolderOf(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

// Fault injection for the tests (docs/experiments.md): with
// OBSPACE_INJECT_ENOSPC=<suffix>, every write of a file whose path ends with
// <suffix> fails as on a full disk, after its temporary file was written.
bool InjectedFullDisk(const std::string& path) {
  const char* suffix = std::getenv("OBSPACE_INJECT_ENOSPC");
  if (suffix == nullptr || *suffix == '\0') return false;
  const std::string s(suffix);
  return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void WriteFileAtomic(const std::string& path, const std::string& bytes) {
  // A name of its own per process and call: two writers of one file (a
  // report written while another is) never share a temporary file.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail(path, errno);
  int err = WriteAll(fd, bytes);
  // ENOSPC and EIO may only show at fsync or close (delayed allocation, NFS).
  if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && InjectedFullDisk(path)) err = ENOSPC;
  if (err == 0 && ::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    Fail(path, err);
  }
  SyncFolderOf(path);
}

void AppendToFile(const std::string& path, const std::string& text) {
  // O_NOFOLLOW: a log that is a symlink (out of its folder) is not written through.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) Fail(path, errno);
  int err = WriteAll(fd, text);
  if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) Fail(path, err);
}

void CheckFolderName(const std::string& what, const std::string& name) {
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument(what + " '" + name + "' " + why +
                                " (it names a folder: use letters, digits and '_', '-', '.', '+', ',', '@')");
  };
  if (name.empty()) bad("is empty");
  if (name == "." || name == "..") bad("is not a folder name");
  if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos) bad("holds a path separator");
  if (name.find("..") != std::string::npos) bad("holds '..'");
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) bad("holds a control character");
}

std::string SafeFolderName(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool ctrl = static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    out += (c == '/' || c == '\\' || ctrl) ? '_' : c;
  }
  for (size_t at = out.find(".."); at != std::string::npos; at = out.find("..", at)) out.replace(at, 2, "__");
  return out.empty() ? "_" : out;
}

void MakeDirInside(const std::string& root, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + root + "': " + ec.message());
  const fs::path r = fs::canonical(root, ec);
  if (ec) throw std::runtime_error("cannot resolve folder '" + root + "': " + ec.message());
  // Resolve before creating: a symlink on the way is not followed to make
  // folders outside.
  const fs::path d = fs::weakly_canonical(dir, ec);
  if (ec) throw std::runtime_error("cannot resolve folder '" + dir + "': " + ec.message());
  const auto [end, at] = std::mismatch(r.begin(), r.end(), d.begin(), d.end());
  if (end != r.end()) {
    throw std::runtime_error("folder '" + dir + "' leads outside '" + root + "' (to '" + d.string() +
                             "', through a symlink): obspace writes only inside the folder it was given");
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + dir + "': " + ec.message());
}

FolderLock::FolderLock(const std::string& dir, bool wait) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + dir + "': " + ec.message());
  const std::string path = dir + "/.obspace.lock";
  // O_CLOEXEC: pool children (exec'd) must not inherit the lock.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    throw std::runtime_error("cannot open the lock file '" + path + "': " + std::strerror(err));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (err != EWOULDBLOCK) {
      ::close(fd_);
      throw std::runtime_error("cannot lock '" + dir + "': " + std::strerror(err));
    }
    if (!wait) {
      std::string holder = ReadTextFile(path);
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      ::close(fd_);
      throw std::runtime_error("folder '" + dir + "' is in use by another obspace process (pid " +
                               (holder.empty() ? std::string("unknown") : holder) +
                               "); wait for it to end, stop it, or pass --wait to start when it is done");
    }
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno != EINTR) {
        const int e = errno;
        ::close(fd_);
        throw std::runtime_error("cannot lock '" + dir + "': " + std::strerror(e));
      }
    }
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)::pwrite(fd_, pid.data(), pid.size(), 0);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace obspace
