#include "harness/io/atomic_file.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string Slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::set<std::string> FileNames(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

TEST(AtomicFileTest, WritesTheBytesWithTheUsualMode) {
  const TempFolder scratch;
  const fs::path file = scratch.root() / "report.json";
  ASSERT_TRUE(WriteFileAtomically(file, "{}\n"));
  EXPECT_EQ(Slurp(file), "{}\n");
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
  EXPECT_EQ(FileNames(scratch.root()), std::set<std::string>{"report.json"});
}

// Another writer's temporary under the name the old writer used (`<name>.tmp`, opened with
// O_TRUNC) is not touched: each write makes a name of its own.
TEST(AtomicFileTest, AnotherWritersTemporaryIsLeftAlone) {
  const TempFolder scratch;
  const fs::path theirs = scratch.Write("report.json.tmp", "someone else's half file");
  ASSERT_TRUE(WriteFileAtomically(scratch.root() / "report.json", "mine"));
  EXPECT_EQ(Slurp(theirs), "someone else's half file");
  EXPECT_EQ(Slurp(scratch.root() / "report.json"), "mine");
}

TEST(AtomicFileTest, ASetThatCannotBeWrittenWholeLeavesThePreviousSet) {
  const TempFolder scratch;
  const fs::path first = scratch.Write("report.html", "old html");
  const fs::path last = scratch.Write("report.json", "old json");
  // The middle file's folder does not exist, so its temporary cannot be made.
  const FileContents files[] = {{first, "new html"},
                                {scratch.root() / "missing" / "junit.xml", "new junit"},
                                {last, "new json"}};
  const auto written = WriteFileSetAtomically(files);
  ASSERT_FALSE(written);
  EXPECT_THAT(written.error().message,
              HasSubstr((scratch.root() / "missing" / "junit.xml").string() +
                        ": cannot create a temporary file beside it: No such file or directory"));
  EXPECT_EQ(Slurp(first), "old html");
  EXPECT_EQ(Slurp(last), "old json");
  EXPECT_EQ(FileNames(scratch.root()), (std::set<std::string>{"report.html", "report.json"}));
}

TEST(AtomicFileTest, AWholeSetReplacesThePreviousOne) {
  const TempFolder scratch;
  const fs::path first = scratch.Write("report.html", "old html");
  const fs::path last = scratch.Write("report.json", "old json");
  const FileContents files[] = {{first, "new html"}, {last, "new json"}};
  ASSERT_TRUE(WriteFileSetAtomically(files));
  EXPECT_EQ(Slurp(first), "new html");
  EXPECT_EQ(Slurp(last), "new json");
  EXPECT_EQ(FileNames(scratch.root()), (std::set<std::string>{"report.html", "report.json"}));
}

// A write that fails halfway (here a file-size limit, as a full disk would) renames nothing: in a
// child, so that the limit does not reach the test process.
TEST(AtomicFileTest, AWriteCutShortByTheFileSizeLimitRenamesNothing) {
  const TempFolder scratch;
  const fs::path first = scratch.Write("report.html", "old html");
  const fs::path last = scratch.Write("report.json", "old json");
  constexpr rlim_t kLimit = 4096;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // as main() does: EFBIG instead of death
    const rlimit limit{kLimit, kLimit};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(3);
    const FileContents files[] = {{first, "new html"}, {last, std::string(2 * kLimit, 'x')}};
    const auto written = WriteFileSetAtomically(files);
    ::_exit(!written && written.error().message == last.string() + ": cannot write: File too large"
                ? 0
                : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the write did not fail with the limit's error";
  EXPECT_EQ(Slurp(first), "old html");
  EXPECT_EQ(Slurp(last), "old json");
  EXPECT_EQ(FileNames(scratch.root()), (std::set<std::string>{"report.html", "report.json"}));
}

TEST(AtomicFileTest, StaleTemporariesOfAnyNameAreRemoved) {
  const TempFolder scratch;
  scratch.Write("report.json.tmp", "old style");
  scratch.Write("report.json.a1B2c3.tmp", "new style");
  scratch.Write("images/x.png.Zz9Yy8.tmp", "image");
  scratch.Write("report.json", "kept");
  RemoveStaleTemporaries(scratch.root());
  RemoveStaleTemporaries(scratch.root() / "images");
  EXPECT_EQ(FileNames(scratch.root()), (std::set<std::string>{"images", "report.json"}));
  EXPECT_EQ(FileNames(scratch.root() / "images"), std::set<std::string>());
}

}  // namespace
}  // namespace shadecheck
