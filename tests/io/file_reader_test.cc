#include "harness/io/file_reader.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr FileKind kSmall{"the file", 16};  // bytes: a limit a test reaches in a few characters

TEST(ReadFile, ReadsARegularFile) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("a.txt", "text");
  auto text = ReadFile(file, kSmall);
  ASSERT_TRUE(text) << text.error().message;
  EXPECT_EQ(*text, "text");
}

TEST(ReadFile, TheLabelGoesBeforeTheReason) {
  auto text = ReadFile("no/such.txt", kSmall, "error: ");
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().message,
            "no/such.txt: error: cannot read the file: No such file or directory");
}

TEST(ReadFile, AFifoIsRefusedWithoutBlocking) {
  const TempFolder scratch;
  const fs::path fifo = scratch.root() / "a.txt";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  auto text = ReadFile(fifo, kSmall);  // opened to read, it would wait for a writer forever
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().message,
            fifo.string() + ": the file is a FIFO (named pipe), not a regular file");
}

TEST(ReadFile, ADeviceIsRefusedUnread) {
  auto text = ReadFile("/dev/zero", kSmall);
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().message, "/dev/zero: the file is a character device, not a regular file");
}

TEST(ReadFile, ALinkLeadingOutOfItsFolderIsRefused) {
  const TempFolder scratch;
  fs::create_directories(scratch.root() / "sub");
  const fs::path link = scratch.root() / "sub" / "a.txt";
  fs::create_symlink("/dev/zero", link);
  auto text = ReadFile(link, kSmall);
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().message, link.string() +
                                      ": the file is a symbolic link leading outside its folder " +
                                      (scratch.root() / "sub").string() + " (to /dev/zero)");
}

TEST(ReadFile, AFileOverTheLimitIsRefusedUnread) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("a.txt", std::string(17, 'x'));
  auto text = ReadFile(file, kSmall);
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().message, file.string() + ": the file is 17 bytes, over the limit of 16");
}

TEST(ReadFile, AFileOfExactlyTheLimitIsRead) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("a.txt", std::string(16, 'x'));
  auto text = ReadFile(file, kSmall);
  ASSERT_TRUE(text) << text.error().message;
  EXPECT_EQ(text->size(), 16u);
}

TEST(CheckFile, RefusesWhatReadFileWouldWithItsMessage) {
  const TempFolder scratch;
  const fs::path folder = scratch.root() / "a.txt";
  fs::create_directories(folder);
  const auto checked = CheckFile(folder, kSmall);
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message,
            folder.string() + ": the file is a folder, not a regular file");
  EXPECT_TRUE(CheckFile(scratch.Write("b.txt", "x"), kSmall));
}

TEST(ResolveInside, APathInsideIsTheFolderAndThePath) {
  const TempFolder scratch;
  auto inside = ResolveInside(scratch.root(), "images/../a.png");
  ASSERT_TRUE(inside) << inside.error().message;
  EXPECT_EQ(*inside, scratch.root() / "images/../a.png");
}

TEST(ResolveInside, AnAbsolutePathIsRefused) {
  const auto inside = ResolveInside("shard", "/etc/passwd");
  ASSERT_FALSE(inside);
  EXPECT_EQ(inside.error().message,
            "'/etc/passwd' is an absolute path; it must be relative to the folder shard");
}

TEST(ResolveInside, APathLeadingUpOutOfTheFolderIsRefused) {
  const auto inside = ResolveInside("shard", "images/../../evil.txt");
  ASSERT_FALSE(inside);
  EXPECT_EQ(inside.error().message, "'images/../../evil.txt' leads outside the folder shard");
}

TEST(ResolveInside, ALinkedFolderLeadingOutIsRefused) {
  const TempFolder scratch;
  fs::create_directory_symlink("/etc", scratch.root() / "images");
  const auto inside = ResolveInside(scratch.root(), "images/passwd");
  ASSERT_FALSE(inside);
  EXPECT_EQ(inside.error().message, "'images/passwd' leads outside the folder " +
                                        scratch.root().string() + " (to /etc/passwd)");
}

TEST(ResolveInside, AnEmptyFolderIsTheWorkingFolder) {
  const auto inside = ResolveInside("", "../x");
  ASSERT_FALSE(inside);
  EXPECT_EQ(inside.error().message, "'../x' leads outside the folder .");
}

}  // namespace
}  // namespace shadecheck
