// Every file shadecheck reads is untrusted (docs/using.md#files-shadecheck-reads): baselines,
// shards' report.json, journals and the paths they name, through the real binary. Each hostile
// file is refused with exit 2 and a message naming it, never a hang, an abort or a read elsewhere.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::Outcome;
using testing::Quote;
using testing::Slurp;

// A run that waits on a FIFO or reads a device for ever is ended after this, failing the test.
constexpr const char* kGiveUp = "timeout 60 ";
// An address-space limit under which a whole /dev/zero read runs out long before the timeout.
constexpr const char* kBoundedMemory = "prlimit --as=4000000000 ";
// Over kMaxReportFileBytes (256 MiB), made sparse: no disk, no time.
constexpr off_t kOverTheReportLimit = off_t{300} << 20;
constexpr const char* kOneCase = " --filter ambient/basic";

// `shadecheck ARGS`, given up on after a while; in bounded memory for a test that hands it a
// device to read.
Outcome Shadecheck(const TempFolder& scratch, const std::string& args, bool bounded = false) {
  return testing::RunShadecheck(scratch.root(), args,
                                std::string(kGiveUp) + (bounded ? kBoundedMemory : ""));
}

// `shadecheck run --baseline FILE` of one case.
Outcome RunWithBaseline(const TempFolder& scratch, const fs::path& baseline, bool bounded = false) {
  return Shadecheck(scratch,
                    std::string("run") + kOneCase + " --report-dir " +
                        Quote((scratch.root() / "r").string()) + " --baseline " +
                        Quote(baseline.string()),
                    bounded);
}

// A finished run of one case in `scratch`/`name`, whose journal a test then alters.
fs::path FinishedRun(const TempFolder& scratch, const std::string& name) {
  const fs::path report = scratch.root() / name;
  EXPECT_EQ(
      Shadecheck(scratch, std::string("run") + kOneCase + " --report-dir " + Quote(report.string()))
          .exit_code,
      0);
  return report;
}

// `run --resume` of FinishedRun's case into `report`, with report.html's images inline.
Outcome Resume(const TempFolder& scratch, const fs::path& report, bool bounded = false) {
  return Shadecheck(scratch,
                    std::string("run --resume --inline-images") + kOneCase + " --report-dir " +
                        Quote(report.string()),
                    bounded);
}

// The journal's header line and `line` after it.
void WriteJournal(const fs::path& report, const std::string& line) {
  const std::string journal = Slurp(report / "journal.jsonl");
  std::ofstream(report / "journal.jsonl", std::ios::binary | std::ios::trunc)
      << journal.substr(0, journal.find('\n') + 1) << line << "\n";
}

// The journal's case line with `images` set to `images`, and failed, so that report.html shows
// them.
std::string FailedCaseLineWithImages(const fs::path& report, const nlohmann::json& images) {
  const std::string journal = Slurp(report / "journal.jsonl");
  const std::size_t second = journal.find('\n') + 1;
  nlohmann::json line =
      nlohmann::json::parse(journal.substr(second, journal.find('\n', second) - second));
  line["images"] = images;
  line["status"] = "fail";
  return line.dump();
}

TEST(UntrustedFiles, ABaselineNumberBeyondADoubleIsAnErrorAtItsLineAndColumn) {
  const TempFolder scratch;
  const fs::path baseline = scratch.Write("baseline.json", "{\n  \"schema_version\": 1e999\n}\n");
  const Outcome o = RunWithBaseline(scratch, baseline);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err, baseline.string() + ":2:21: the number 1e999 is beyond the range of a double\n");
}

TEST(UntrustedFiles, ABaselineThatIsAFifoIsRefusedWithoutWaiting) {
  const TempFolder scratch;
  const fs::path fifo = scratch.root() / "baseline.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const Outcome o = RunWithBaseline(scratch, fifo);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err, fifo.string() + ": the report is a FIFO (named pipe), not a regular file\n");
}

TEST(UntrustedFiles, ABaselineThatIsADeviceIsRefusedUnread) {
  const TempFolder scratch;
  const Outcome o = RunWithBaseline(scratch, "/dev/zero", true);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err, "/dev/zero: the report is a character device, not a regular file\n");
}

TEST(UntrustedFiles, ABaselineOverTheSizeLimitIsRefusedUnread) {
  const TempFolder scratch;
  const fs::path huge = scratch.Write("baseline.json", "");
  ASSERT_EQ(::truncate(huge.c_str(), kOverTheReportLimit), 0);
  const Outcome o = RunWithBaseline(scratch, huge);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err,
            huge.string() + ": the report is 314572800 bytes, over the limit of 268435456\n");
}

TEST(UntrustedFiles, AJournalNumberBeyondADoubleIsAnErrorAtItsLineAndColumn) {
  const TempFolder scratch;
  const fs::path report = FinishedRun(scratch, "r");
  WriteJournal(report, "{\"id\": 1e999}");
  const Outcome o = Resume(scratch, report);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr((report / "journal.jsonl").string() +
                               ":2:8: the number 1e999 is beyond the range of a double\n"));
}

TEST(UntrustedFiles, AJournalThatIsAFifoIsRefusedWithoutWaiting) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "r";
  fs::create_directories(report);
  ASSERT_EQ(::mkfifo((report / "journal.jsonl").c_str(), 0644), 0);
  const Outcome o = Resume(scratch, report);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr((report / "journal.jsonl").string() +
                               ": the journal is a FIFO (named pipe), not a regular file"));
}

TEST(UntrustedFiles, AJournalLinkedToADeviceIsRefusedUnread) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "r";
  fs::create_directories(report);
  fs::create_symlink("/dev/zero", report / "journal.jsonl");
  const Outcome o = Resume(scratch, report, true);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr((report / "journal.jsonl").string() +
                               ": the journal is a symbolic link leading outside its folder " +
                               report.string() + " (to /dev/zero)"));
}

TEST(UntrustedFiles, AJournalsImagePathOutsideTheReportFolderIsNotEmbedded) {
  const TempFolder scratch;
  const fs::path report = FinishedRun(scratch, "r");
  WriteJournal(report, FailedCaseLineWithImages(report, {{"actual", "/etc/passwd"}}));
  const Outcome o = Resume(scratch, report);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr((report / "journal.jsonl").string() +
                               ":2: images.actual: '/etc/passwd' is an absolute path; it must be "
                               "relative to the folder " +
                               report.string()));
  EXPECT_THAT(Slurp(report / "report.html"), Not(HasSubstr("base64,")));  // the first run's
}

// Two shards of one run of two cases, in s0 and s1.
void TwoShards(const TempFolder& scratch) {
  for (const std::string index : {"0", "1"}) {
    ASSERT_EQ(
        Shadecheck(scratch, "run --filter 'directional/b*' --shard " + index + "/2 --report-dir " +
                                Quote((scratch.root() / ("s" + index)).string()))
            .exit_code,
        0);
  }
}

// `merge s0 s1` into deep/merged, a folder two below the scratch folder.
Outcome MergeShards(const TempFolder& scratch) {
  return Shadecheck(scratch, "merge " + Quote((scratch.root() / "s0").string()) + " " +
                                 Quote((scratch.root() / "s1").string()) + " --report-dir " +
                                 Quote((scratch.root() / "deep" / "merged").string()));
}

// Sets the first case's images of shard 0's report.json to `images`.
void SetShardImages(const TempFolder& scratch, const nlohmann::json& images) {
  const fs::path file = scratch.root() / "s0" / "report.json";
  nlohmann::json json = nlohmann::json::parse(Slurp(file));
  json["cases"][0]["images"] = images;
  std::ofstream(file, std::ios::trunc) << json.dump(2) << "\n";
}

TEST(UntrustedFiles, AShardsImagePathLeadingUpIsRefusedAndNothingIsWrittenOutside) {
  const TempFolder scratch;
  TwoShards(scratch);
  // Read from beside s0, it would be copied to beside deep/merged: outside the report folder.
  scratch.Write("x/evil.txt", "outside");
  SetShardImages(scratch, {{"actual", "images/../../x/evil.txt"}});
  const Outcome o = MergeShards(scratch);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err, (scratch.root() / "s0" / "report.json").string() +
                       ": cases[0]: images.actual: 'images/../../x/evil.txt' leads outside the "
                       "folder " +
                       (scratch.root() / "s0").string() + "\n");
  EXPECT_FALSE(fs::exists(scratch.root() / "deep" / "x" / "evil.txt"));
}

TEST(UntrustedFiles, AShardsAbsoluteImagePathIsRefused) {
  const TempFolder scratch;
  TwoShards(scratch);
  SetShardImages(scratch, {{"actual", "/etc/passwd"}});
  const Outcome o = MergeShards(scratch);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err, (scratch.root() / "s0" / "report.json").string() +
                       ": cases[0]: images.actual: '/etc/passwd' is an absolute path; it must be "
                       "relative to the folder " +
                       (scratch.root() / "s0").string() + "\n");
}

TEST(UntrustedFiles, AShardsNumberBeyondADoubleIsAnErrorAtItsLineAndColumn) {
  const TempFolder scratch;
  TwoShards(scratch);
  const fs::path file = scratch.root() / "s1" / "report.json";
  std::string text = Slurp(file);
  const std::size_t version = text.find("\"schema_version\": ");
  ASSERT_EQ(version, 4u) << text.substr(0, 40);  // line 2, column 3
  text.replace(version + 18, 1, "1e999");
  std::ofstream(file, std::ios::trunc) << text;
  const Outcome o = MergeShards(scratch);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err, file.string() + ":2:21: the number 1e999 is beyond the range of a double\n");
}

TEST(UntrustedFiles, MergingADeviceIsRefusedUnread) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(
      scratch, "merge /dev/zero --report-dir " + Quote((scratch.root() / "merged").string()), true);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_EQ(o.err, "/dev/zero: the report is a character device, not a regular file\n");
}

// An installed binary whose share/shadecheck is missing says so, rather than grading against the
// source tree it was built from.
TEST(UntrustedFiles, AnInstalledBinaryWithoutItsDataSaysWhereItLooked) {
  const TempFolder scratch;
  fs::create_directories(scratch.root() / "bin");
  const fs::path copy = scratch.root() / "bin" / "shadecheck";
  fs::copy_file(SHADECHECK_BINARY, copy);
  const std::string command = "cd " + Quote(scratch.root().string()) + " && " +
                              testing::kWithoutRunVariables + Quote(copy.string()) +
                              " list > out.txt 2> err.txt";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << Slurp(scratch.root() / "out.txt");
  EXPECT_EQ(Slurp(scratch.root() / "err.txt"),
            "error: " + (scratch.root() / "share" / "shadecheck").string() +
                ": no shadecheck data here (the lecture suite's shaders/ and cases/, which an "
                "installed shadecheck keeps in ../share/shadecheck beside its binary): reinstall "
                "it, or give --suite\n");
}

}  // namespace
}  // namespace shadecheck
