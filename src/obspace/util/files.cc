#include "obspace/util/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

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
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) Fail(path, errno);
  int err = WriteAll(fd, text);
  if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) Fail(path, err);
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
