#include "harness/session/folder_lock.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

// A child process that holds `dir`'s lock until it is told to let go.
class Holder {
 public:
  explicit Holder(const std::filesystem::path& dir) {
    int locked[2];
    int release[2];
    if (::pipe(locked) != 0 || ::pipe(release) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(locked[0]);
      ::close(release[1]);  // else the read below never sees the parent let go
      auto lock = FolderLock::Acquire(dir);
      const char said = lock ? 'y' : 'n';
      [[maybe_unused]] const ssize_t w = ::write(locked[1], &said, 1);
      char ignored;
      [[maybe_unused]] const ssize_t r = ::read(release[0], &ignored, 1);
      ::_exit(0);
    }
    ::close(locked[1]);
    ::close(release[0]);
    char said = 'n';
    holds_ = ::read(locked[0], &said, 1) == 1 && said == 'y';
    ::close(locked[0]);
    release_ = release[1];
  }
  ~Holder() { Release(); }

  void Release() {
    if (pid_ <= 0) return;
    ::close(release_);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  bool holds() const { return holds_; }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int release_ = -1;
  bool holds_ = false;
};

TEST(FolderLockTest, ASecondWriterIsRefusedNamingTheFolderAndTheHolder) {
  const TempFolder folder;
  const std::filesystem::path report = folder.root() / "report";
  Holder holder(report);
  ASSERT_TRUE(holder.holds());
  const auto second = FolderLock::Acquire(report);
  ASSERT_FALSE(second);
  EXPECT_EQ(second.error().message, "error: " + report.string() + " is being written by process " +
                                        std::to_string(holder.pid()) +
                                        "; wait for it or choose another --report-dir");
  holder.Release();
  EXPECT_TRUE(FolderLock::Acquire(report)) << "the lock outlived its holder";
}

TEST(FolderLockTest, TheLockEndsWithItsObject) {
  const TempFolder folder;
  {
    auto first = FolderLock::Acquire(folder.root());
    ASSERT_TRUE(first) << first.error().message;
  }
  Holder holder(folder.root());  // another process can take it now
  EXPECT_TRUE(holder.holds());
}

TEST(FolderLockTest, AFolderThatCannotBeMadeIsAnError) {
  const TempFolder folder;
  folder.Write("file", "not a folder");
  const auto lock = FolderLock::Acquire(folder.root() / "file" / "report");
  ASSERT_FALSE(lock);
  EXPECT_EQ(
      lock.error().message.rfind("error: cannot create " + (folder.root() / "file").string(), 0),
      0u)
      << lock.error().message;
}

}  // namespace
}  // namespace shadecheck
