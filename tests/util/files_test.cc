// File helpers: atomic writes that name the file and the cause of a failure
// and keep the last good file, and the folder lock (exclusive, released by
// the kernel when its holder is killed).
#include "obspace/util/files.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <functional>
#include <string>
#include <thread>

namespace obspace {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const std::string dir = testing::TempDir() + "obspace_util_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(WriteFileAtomic, WritesWholeAndReplaces) {
  const std::string dir = TempDir("write");
  WriteFileAtomic(dir + "/a.txt", "one\n");
  WriteFileAtomic(dir + "/a.txt", std::string("two\0bytes", 9));
  EXPECT_EQ(ReadTextFile(dir + "/a.txt"), std::string("two\0bytes", 9));
  EXPECT_FALSE(fs::exists(dir + "/a.txt.tmp"));
  fs::remove_all(dir);
}

TEST(WriteFileAtomic, AFullDiskNamesTheFileAndKeepsTheOldOne) {
  const std::string dir = TempDir("full");
  const std::string path = dir + "/record.yaml";
  WriteFileAtomic(path, "good\n");
  ::setenv("OBSPACE_INJECT_ENOSPC", "/record.yaml", 1);  // fails as on a full disk
  const std::string msg = ErrorOf([&] { WriteFileAtomic(path, "new\n"); });
  ::unsetenv("OBSPACE_INJECT_ENOSPC");
  EXPECT_EQ(msg, "cannot write '" + path + "': No space left on device");
  EXPECT_EQ(ReadTextFile(path), "good\n");
  // No temporary file is left behind.
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().filename() == "record.yaml" ? 0 : 1;
  EXPECT_EQ(files, 0u);
  fs::remove_all(dir);
}

TEST(WriteFileAtomic, AFullDeviceGivesTheSameLine) {
  // The real error path of write(2): /dev/full fails every write with ENOSPC.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  EXPECT_EQ(ErrorOf([] { AppendToFile("/dev/full", "x"); }), "cannot write '/dev/full': No space left on device");
}

TEST(WriteFileAtomic, AMissingFolderIsNamed) {
  const std::string msg = ErrorOf([] { WriteFileAtomic("/nonexistent/obspace/x.yaml", "x"); });
  EXPECT_EQ(msg, "cannot write '/nonexistent/obspace/x.yaml': No such file or directory");
}

TEST(AppendToFile, AppendsAndNamesFailures) {
  const std::string dir = TempDir("append");
  AppendToFile(dir + "/j", "a\n");
  AppendToFile(dir + "/j", "b\n");
  EXPECT_EQ(ReadTextFile(dir + "/j"), "a\nb\n");
  if (fs::exists("/dev/full")) {
    EXPECT_EQ(ErrorOf([] { AppendToFile("/dev/full", "x"); }), "cannot write '/dev/full': No space left on device");
  }
  fs::remove_all(dir);
}

TEST(FolderLock, ASecondHolderIsRefusedWithThePid) {
  const std::string dir = TempDir("lock");
  {
    FolderLock first(dir);
    const std::string msg = ErrorOf([&] { FolderLock second(dir); });
    EXPECT_NE(msg.find("folder '" + dir + "' is in use by another obspace process (pid " +
                       std::to_string(::getpid()) + ")"),
              std::string::npos)
        << msg;
  }
  // Released with its holder.
  EXPECT_NO_THROW(FolderLock again(dir));
  fs::remove_all(dir);
}

TEST(FolderLock, KillNineReleasesIt) {
  const std::string dir = TempDir("kill");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    FolderLock held(dir);
    const char c = 'x';
    (void)::write(ready[1], &c, 1);
    ::pause();
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_NE(ErrorOf([&] { FolderLock busy(dir); }).find("pid " + std::to_string(child)), std::string::npos);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_NO_THROW(FolderLock after(dir));
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(dir);
}

TEST(FolderLock, WaitBlocksUntilTheHolderEnds) {
  const std::string dir = TempDir("wait");
  auto holder = std::make_unique<FolderLock>(dir);
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    holder.reset();
  });
  const auto t0 = std::chrono::steady_clock::now();
  FolderLock waited(dir, /*wait=*/true);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(150));
  release.join();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace obspace
