// `shadecheck run` over the real pipeline: interrupted and resumed runs, shards merged back,
// baselines and the expectations file. Every comparison is with an uninterrupted real run.
#include <sys/stat.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/broken_shaders.h"
#include "tests/support/cli_runner.h"
#include "tests/support/process.h"
#include "tests/support/report_folders.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Outcome;
using testing::Process;
using testing::Quote;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
// The cases the interrupted runs run: one shader's 50, so that the test stays short.
constexpr const char* kInterruptedCases = "directional/*";
// The journal lines (header included) to wait for before interrupting a run: well into those
// cases, far from their end.
constexpr int kLinesBeforeKill = 20;
// How long a run may take to reach them before the test gives up (a hang, not a timing check).
constexpr auto kGiveUpAfter = std::chrono::seconds(60);

Outcome Shadecheck(const TempFolder& scratch, const std::string& args) {
  return testing::RunShadecheck(scratch.root(), args);
}

int CountLines(const fs::path& file) {
  const std::string text = Slurp(file);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Starts a run of kInterruptedCases into `report`, interrupts it with `signal_number` once the
// journal holds kLinesBeforeKill lines, and returns its exit code.
int InterruptedRun(const TempFolder& scratch, const fs::path& report, int signal_number) {
  Process run({"run", "--filter", kInterruptedCases, "--report-dir", report.string()},
              scratch.root() / "out.txt", scratch.root() / "err.txt");
  const auto give_up = std::chrono::steady_clock::now() + kGiveUpAfter;
  while (CountLines(report / "journal.jsonl") < kLinesBeforeKill &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  run.Signal(signal_number);
  return run.Wait();
}

// How a run is interrupted, and what it leaves behind.
struct Interruption {
  int signal_number;
  int exit_code;     // the interrupted run's
  const char* said;  // on its stderr; empty: nothing (SIGKILL leaves no last words)
  const char* name;
};

class InterruptedRunTest : public ::testing::TestWithParam<Interruption> {};

TEST_P(InterruptedRunTest, ResumeGivesTheUninterruptedReport) {
  const Interruption& interruption = GetParam();
  const TempFolder scratch;
  const fs::path whole = scratch.root() / "whole";
  const fs::path cut = scratch.root() / "cut";
  ASSERT_EQ(Shadecheck(scratch, std::string("run --filter '") + kInterruptedCases +
                                    "' --report-dir " + Quote(whole.string()))
                .exit_code,
            0);
  const int total = nlohmann::json::parse(Slurp(whole / "report.json"))["summary"]["total"];

  EXPECT_EQ(InterruptedRun(scratch, cut, interruption.signal_number), interruption.exit_code);
  EXPECT_THAT(Slurp(scratch.root() / "err.txt"), HasSubstr(interruption.said));
  EXPECT_FALSE(fs::exists(cut / "report.json"));
  const int journaled = CountLines(cut / "journal.jsonl") - 1;
  ASSERT_GE(journaled, kLinesBeforeKill - 1);
  ASSERT_LT(journaled, total) << "the run ended before it was interrupted: the test proves nothing";

  const Outcome resumed =
      Shadecheck(scratch, std::string("run --resume --filter '") + kInterruptedCases +
                              "' --report-dir " + Quote(cut.string()));
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("resuming: " + std::to_string(journaled) + " of " +
                                     std::to_string(total) + " cases from the journal"));
  testing::ExpectSameReportFolders(whole, cut);
}

INSTANTIATE_TEST_SUITE_P(
    RunCommand, InterruptedRunTest,
    ::testing::Values(Interruption{SIGKILL, 128 + SIGKILL, "", "sigkill"},
                      Interruption{SIGINT, 130, "; continue with the same command and --resume",
                                   "sigint"}),
    [](const ::testing::TestParamInfo<Interruption>& param) { return param.param.name; });

// Two runs into one report folder would interleave its journal and reports: the second is
// refused at once, and the first finishes as if alone.
TEST(RunCommand, ASecondRunIntoTheSameReportFolderIsRefused) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "r";
  Process first({"run", "--filter", kInterruptedCases, "--report-dir", report.string()},
                scratch.root() / "out.txt", scratch.root() / "err.txt");
  const auto give_up = std::chrono::steady_clock::now() + kGiveUpAfter;
  while (CountLines(report / "journal.jsonl") < 2 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  first.Signal(SIGSTOP);  // still holding the folder, however fast the machine
  const Outcome second =
      Shadecheck(scratch, "run --filter 'ambient/basic' --report-dir " + Quote(report.string()));
  first.Signal(SIGCONT);
  const int first_exit = first.Wait();
  EXPECT_EQ(second.exit_code, 2) << second.out;
  EXPECT_THAT(second.err, HasSubstr("error: " + report.string() + " is being written by process " +
                                    std::to_string(first.pid()) + ";"));
  EXPECT_THAT(second.err, HasSubstr("; wait for it or choose another --report-dir"));
  EXPECT_EQ(first_exit, 0) << Slurp(scratch.root() / "err.txt");
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  EXPECT_GT(json["summary"]["total"].get<int>(), 2);
  EXPECT_EQ(json["summary"]["failed"], 0);
  for (const auto& reported : json["cases"]) {  // the first run's cases, none of the second's
    EXPECT_EQ(reported["id"].get<std::string>().rfind("directional/", 0), 0u) << reported["id"];
  }
  // Once the first is done the folder is free again.
  EXPECT_EQ(
      Shadecheck(scratch, "run --filter 'ambient/basic' --report-dir " + Quote(report.string()))
          .exit_code,
      0);
}

// The report folder's files that are not being written, by name.
std::set<std::string> Temporaries(const fs::path& report) {
  std::set<std::string> names;
  for (const fs::path& folder : {report, report / "images"}) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() == ".tmp") names.insert(entry.path().filename().string());
    }
  }
  return names;
}

// A disk that fills while the last files are written: the file-size limit of a child (prlimit,
// where mounting a small tmpfs needs privileges) lets the journal and the images through but not
// report.json, measured from the same run without a limit.
TEST(RunCommand, AReportThatDoesNotFitLeavesThePreviousReportAndTheJournalResumes) {
  const TempFolder scratch;
  const fs::path whole = scratch.root() / "whole";
  const fs::path report = scratch.root() / "r";
  const std::string cases = std::string(" --filter '") + kInterruptedCases + "' --report-dir ";
  ASSERT_EQ(Shadecheck(scratch, "run --all-images" + cases + Quote(whole.string())).exit_code, 0);
  ASSERT_EQ(Shadecheck(scratch, "run --filter 'ambient/*' --report-dir " + Quote(report.string()))
                .exit_code,
            0);
  std::map<std::string, std::string> previous;
  for (const char* name : {"report.json", "junit.xml", "report.html"}) {
    previous[name] = Slurp(report / name);
  }

  const std::uintmax_t journal = fs::file_size(whole / "journal.jsonl");
  const std::uintmax_t json = fs::file_size(whole / "report.json");
  const std::uintmax_t limit = (journal + json) / 2;
  for (const auto& entry : fs::recursive_directory_iterator(whole)) {
    if (!entry.is_regular_file() || entry.path().filename() == "report.json") continue;
    ASSERT_LT(entry.file_size(), limit) << entry.path() << ": the limit would stop it first";
  }
  ASSERT_GT(json, limit);

  const Outcome full =
      testing::RunShadecheck(scratch.root(), "run --all-images" + cases + Quote(report.string()),
                             "prlimit --fsize=" + std::to_string(limit));
  EXPECT_EQ(full.exit_code, 2) << full.out;
  EXPECT_THAT(full.err, HasSubstr("error: " + (report / "report.json").string() +
                                  ": cannot write: File too large\n"));
  EXPECT_THAT(full.err, HasSubstr("the report folder keeps its previous report files, and the "
                                  "finished cases are in its journal"));
  for (const auto& [name, bytes] : previous) {
    EXPECT_TRUE(Slurp(report / name) == bytes) << name << " is not the previous run's any more";
  }
  EXPECT_EQ(Temporaries(report), std::set<std::string>());

  const Outcome resumed =
      Shadecheck(scratch, "run --resume --all-images" + cases + Quote(report.string()));
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, Not(HasSubstr("PASS ")));  // every case came from the journal
  testing::ExpectSameReportFolders(whole, report);
}

// The same on a real full disk: a tmpfs, mounted in a mount namespace of its own (unshare -m,
// which needs root; without it the file-size limit above stands in), sized from the same runs
// measured without a limit so that the journal and the images fit and the final set does not.
TEST(RunCommand, AFullDiskLeavesThePreviousReportAndTheJournalResumes) {
  const TempFolder scratch;
  if (std::system("unshare -m true 2>/dev/null") != 0) {
    GTEST_SKIP() << "no mount namespace here (unshare -m needs root); the file-size limit test "
                    "stands in";
  }
  const fs::path whole = scratch.root() / "whole";
  const fs::path before = scratch.root() / "before";
  const std::string cases = std::string(" --filter '") + kInterruptedCases + "' --report-dir ";
  ASSERT_EQ(Shadecheck(scratch, "run" + cases + Quote(whole.string())).exit_code, 0);
  ASSERT_EQ(Shadecheck(scratch, "run --filter 'ambient/*' --report-dir " + Quote(before.string()))
                .exit_code,
            0);
  // tmpfs gives each file whole pages.
  const auto pages = [](std::uintmax_t bytes) { return (bytes + 4095) / 4096 * 4096; };
  std::uintmax_t previous_set = 0;
  for (const char* name : {"report.json", "junit.xml", "report.html"}) {
    previous_set += pages(fs::file_size(before / name));
  }
  std::uintmax_t run = pages(fs::file_size(whole / "journal.jsonl"));
  for (const auto& image : fs::directory_iterator(whole / "images")) {
    run += pages(image.file_size());
  }
  const std::uintmax_t final_set = pages(fs::file_size(whole / "report.json")) +
                                   pages(fs::file_size(whole / "junit.xml")) +
                                   pages(fs::file_size(whole / "report.html"));
  const std::uintmax_t size = previous_set + run + final_set / 2;

  const fs::path disk = scratch.root() / "disk";
  const fs::path report = disk / "r";
  fs::create_directories(disk);
  const std::string binary = Quote(SHADECHECK_BINARY);
  const std::string run_b = binary + " run" + cases + Quote(report.string());
  const std::string script =
      "set -u\ncd " + Quote(SHADECHECK_SOURCE_DIR) +
      "\nmount --make-rprivate / && mount -t tmpfs -o size=" + std::to_string(size) + " tmpfs " +
      Quote(disk.string()) + " || exit 3\n" + "cp -r " + Quote(before.string()) + " " +
      Quote(report.string()) + " || exit 4\n" + run_b + " >/dev/null 2>" +
      Quote((scratch.root() / "full.err").string()) + "\necho $? > " +
      Quote((scratch.root() / "full.rc").string()) + "\ncp -r " + Quote(report.string()) + " " +
      Quote((scratch.root() / "after").string()) + "\nmount -o remount,size=16m " +
      Quote(disk.string()) + " || exit 5\n" + binary + " run --resume" + cases +
      Quote(report.string()) + " >" + Quote((scratch.root() / "resumed.out").string()) + " 2>&1" +
      "\necho $? > " + Quote((scratch.root() / "resumed.rc").string()) + "\ncp -r " +
      Quote(report.string()) + " " + Quote((scratch.root() / "resumed").string()) + "\n";
  scratch.Write("full-disk.sh", script);
  const std::string command = std::string(testing::kWithoutRunVariables) + "unshare -m sh " +
                              Quote((scratch.root() / "full-disk.sh").string());
  ASSERT_EQ(std::system(command.c_str()), 0) << script;

  const std::string said = Slurp(scratch.root() / "full.err");
  EXPECT_EQ(Slurp(scratch.root() / "full.rc"), "2\n") << said;
  EXPECT_THAT(said, HasSubstr(": cannot write: No space left on device\n"));
  EXPECT_THAT(said, HasSubstr("the report folder keeps its previous report files"));
  ASSERT_TRUE(said.find("/images/") == std::string::npos)
      << "the disk filled before the final set: the test proves nothing about it\n"
      << said;
  const fs::path after = scratch.root() / "after";
  for (const char* name : {"report.json", "junit.xml", "report.html"}) {
    EXPECT_TRUE(Slurp(after / name) == Slurp(before / name)) << name << " is not the previous one";
  }
  EXPECT_EQ(Temporaries(after), std::set<std::string>());
  EXPECT_EQ(Slurp(scratch.root() / "resumed.rc"), "0\n") << Slurp(scratch.root() / "resumed.out");
  testing::ExpectSameReportFolders(whole, scratch.root() / "resumed");
}

TEST(RunCommand, ResumeOfAFinishedRunRunsNothing) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "r";
  ASSERT_EQ(Shadecheck(scratch, "run --filter 'ambient/*' --report-dir " + Quote(report.string()))
                .exit_code,
            0);
  const std::string first = Slurp(report / "report.json");
  const Outcome again = Shadecheck(
      scratch, "run --resume --filter 'ambient/*' --report-dir " + Quote(report.string()));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, Not(HasSubstr("PASS ")));
  EXPECT_EQ(Slurp(report / "report.json"), first);
}

TEST(RunCommand, ResumeWithADifferentFilterIsBadInput) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "r";
  ASSERT_EQ(Shadecheck(scratch, "run --filter 'ambient/*' --report-dir " + Quote(report.string()))
                .exit_code,
            0);
  const Outcome o =
      Shadecheck(scratch, "run --resume --filter 'spot/*' --report-dir " + Quote(report.string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("journal.jsonl: case 'ambient/basic' is not part of this run"));
}

TEST(RunCommand, ResumeWithoutJournalIsBadInput) {
  const TempFolder scratch;
  const Outcome o =
      Shadecheck(scratch, "run --resume --report-dir " + Quote((scratch.root() / "r").string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("no journal to resume from"));
}

TEST(RunCommand, ThreeShardProcessesMergeIntoTheSingleRunsReport) {
  const TempFolder scratch;
  const fs::path whole = scratch.root() / "whole";
  ASSERT_EQ(Shadecheck(scratch, "run --report-dir " + Quote(whole.string())).exit_code, 0);
  // Three ways of naming a shard, each in its own process, all at once: a Slurm array task
  // (`--array=5-7`), GoogleTest's variables, Kubernetes' index with `--shard N`.
  const fs::path s0 = scratch.root() / "s0", s1 = scratch.root() / "s1", s2 = scratch.root() / "s2";
  Process p0({"run", "--report-dir", s0.string()}, scratch.root() / "o0", scratch.root() / "e0",
             {"SLURM_ARRAY_TASK_ID=5", "SLURM_ARRAY_TASK_MIN=5", "SLURM_ARRAY_TASK_COUNT=3"});
  Process p1({"run", "--report-dir", s1.string()}, scratch.root() / "o1", scratch.root() / "e1",
             {"GTEST_SHARD_INDEX=1", "GTEST_TOTAL_SHARDS=3"});
  Process p2({"run", "--shard", "3", "--report-dir", s2.string()}, scratch.root() / "o2",
             scratch.root() / "e2", {"JOB_COMPLETION_INDEX=2"});
  EXPECT_EQ(p0.Wait(), 0) << Slurp(scratch.root() / "e0");
  EXPECT_EQ(p1.Wait(), 0) << Slurp(scratch.root() / "e1");
  EXPECT_EQ(p2.Wait(), 0) << Slurp(scratch.root() / "e2");
  const auto shard0 = nlohmann::json::parse(Slurp(s0 / "report.json"));
  EXPECT_EQ(shard0["shard"]["index"], 0);
  EXPECT_EQ(shard0["shard"]["total"], 3);
  const auto shard1 = nlohmann::json::parse(Slurp(s1 / "report.json"));
  EXPECT_EQ(shard1["shard"]["index"], 1);
  EXPECT_EQ(shard1["shard"]["total"], 3);

  const fs::path merged = scratch.root() / "merged";
  const Outcome o = Shadecheck(scratch, "merge " + Quote((s2 / "report.json").string()) + " " +
                                            Quote(s0.string()) + " " + Quote(s1.string()) +
                                            " --report-dir " + Quote(merged.string()));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("merged 3 reports: "));
  testing::ExpectSameReportFolders(whole, merged);
}

TEST(RunCommand, MergeOfTwoOfThreeShardsIsBadInput) {
  const TempFolder scratch;
  const fs::path s0 = scratch.root() / "s0", s1 = scratch.root() / "s1";
  ASSERT_EQ(
      Shadecheck(scratch, "run --filter 'ambient/*' --shard 0/3 --report-dir " + Quote(s0.string()))
          .exit_code,
      0);
  ASSERT_EQ(
      Shadecheck(scratch, "run --filter 'ambient/*' --shard 1/3 --report-dir " + Quote(s1.string()))
          .exit_code,
      0);
  const Outcome o =
      Shadecheck(scratch, "merge " + Quote(s0.string()) + " " + Quote(s1.string()) +
                              " --report-dir " + Quote((scratch.root() / "m").string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "error: shard 2 of 3 is missing\n");
}

TEST(RunCommand, BadShardIsBadInput) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "run --shard 3/3");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "error: --shard '3/3': the index must be below the total (shards count from 0)\n");
}

using testing::BrokenShaders;

TEST(RunCommand, BaselineReportsNewFailuresAndFixes) {
  const TempFolder scratch;
  const fs::path good = scratch.root() / "good";
  const fs::path bad = scratch.root() / "bad";
  const std::string filter = " --filter 'directional/backlit*'";
  ASSERT_EQ(Shadecheck(scratch, "run" + filter + " --report-dir " + Quote(good.string())).exit_code,
            0);
  const Outcome broken =
      Shadecheck(scratch, "run" + filter + " --shaders " + Quote(BrokenShaders(scratch).string()) +
                              " --report-dir " + Quote(bad.string()) + " --baseline " +
                              Quote((good / "report.json").string()));
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_THAT(broken.out, HasSubstr("  NEW FAILURE directional/backlit  pass -> fail  max "));
  const auto json = nlohmann::json::parse(Slurp(bad / "report.json"));
  EXPECT_GE(json["baseline"]["new_failures"], 1);
  EXPECT_EQ(json["baseline"]["changes"][0]["kind"], "new_failure");
  EXPECT_EQ(json["baseline"]["changes"][0]["before"]["status"], "pass");

  const Outcome fixed = Shadecheck(
      scratch, "run" + filter + " --report-dir " + Quote((scratch.root() / "fixed").string()) +
                   " --baseline " + Quote((bad / "report.json").string()));
  EXPECT_EQ(fixed.exit_code, 0);
  EXPECT_THAT(fixed.out, HasSubstr("  FIXED       directional/backlit  fail -> pass  max "));
  EXPECT_THAT(fixed.out, HasSubstr(" 0 new failures, "));
  const auto fixed_json = nlohmann::json::parse(Slurp(scratch.root() / "fixed" / "report.json"));
  EXPECT_EQ(fixed_json["baseline"]["new_failures"], 0);
  EXPECT_GE(fixed_json["baseline"]["fixes"], 1);
  EXPECT_EQ(fixed_json["baseline"]["changes"][0]["kind"], "fix");
}

TEST(RunCommand, MissingBaselineIsBadInput) {
  const TempFolder scratch;
  const Outcome o =
      Shadecheck(scratch, "run --baseline " + Quote((scratch.root() / "no.json").string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, (scratch.root() / "no.json").string() +
                       ": cannot read the report: No such file or directory\n");
}

// A case folder holding the project's cases of `shader` and `expectations` as expectations.toml.
fs::path CasesWith(const TempFolder& scratch, const std::string& expectations,
                   const std::string& shader = "ambient") {
  const fs::path dir = scratch.root() / "cases";
  fs::create_directories(dir);
  fs::copy(kProject / "cases" / shader, dir / shader, fs::copy_options::recursive);
  scratch.Write("cases/expectations.toml", expectations);
  return dir;
}

TEST(RunCommand, SkipsAndExpectedFailuresFromTheExpectationsFile) {
  const TempFolder scratch;
  const fs::path cases =
      CasesWith(scratch, "[[skip]]\ncase = \"ambient/basic\"\nreason = \"too plain\"\n");
  const fs::path report = scratch.root() / "r";
  const Outcome o = Shadecheck(
      scratch, "run --cases " + Quote(cases.string()) + " --report-dir " + Quote(report.string()));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("SKIP  ambient/basic\n      too plain\n"));
  EXPECT_THAT(o.out, HasSubstr(", 1 skipped\n"));
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  EXPECT_EQ(json["summary"]["skipped"], 1);
  EXPECT_EQ(json["cases"][0]["status"], "skip");
  EXPECT_THAT(Slurp(report / "junit.xml"), HasSubstr("<skipped message=\"too plain\"/>"));
}

TEST(RunCommand, ExpectedFailureThatPassesIsUnexpected) {
  const TempFolder scratch;
  const fs::path cases =
      CasesWith(scratch, "[[fail]]\ncase = \"ambient/b*\"\nreason = \"Mesa bug 1234\"\n");
  const Outcome o = Shadecheck(scratch, "run --cases " + Quote(cases.string()) + " --report-dir " +
                                            Quote((scratch.root() / "r").string()));
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_THAT(o.out, HasSubstr("FAIL  ambient/basic"));
  EXPECT_THAT(o.out, HasSubstr("expected to fail (Mesa bug 1234) but passed"));
}

TEST(RunCommand, ExpectedFailureOfABrokenShaderIsXfail) {
  const TempFolder scratch;
  const fs::path cases = CasesWith(
      scratch, "[[fail]]\ncase = \"directional/backlit\"\nreason = \"diffuse unclamped\"\n",
      "directional");
  const Outcome o = Shadecheck(scratch, "run --filter 'directional/backlit' --shaders " +
                                            Quote(BrokenShaders(scratch).string()) + " --cases " +
                                            Quote(cases.string()) + " --report-dir " +
                                            Quote((scratch.root() / "r").string()));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("XFAIL directional/backlit  outside by "));
  EXPECT_THAT(o.out, HasSubstr("\n      diffuse unclamped\n"));
}

TEST(RunCommand, BadExpectationsFileIsBadInputWithFileAndLine) {
  const TempFolder scratch;
  const fs::path cases =
      CasesWith(scratch, "[[fail]]\ncase = \"ambient/nothing\"\nreason = \"x\"\n");
  const Outcome o = Shadecheck(scratch, "run --cases " + Quote(cases.string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            (cases / "expectations.toml").string() + ":2:8: 'ambient/nothing' matches no case\n");
}

TEST(RunCommand, MissingGlDriverIsBadInputNamingIt) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "report";
  const Outcome outcome = testing::RunShadecheck(
      scratch.root(), "run --filter directional/backlit --report-dir " + Quote(report.string()),
      "GALLIUM_DRIVER=nonexistent");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_EQ(outcome.err,
            "error: render: creating the osmesa context crashed with SIGSEGV: "
            "GALLIUM_DRIVER=nonexistent may name no Gallium driver of this Mesa: unset it, or "
            "name an installed one such as llvmpipe\n");
  EXPECT_FALSE(fs::exists(report / "report.json"));
}

TEST(RunCommand, ResumeWithAJournalWithoutEnvironmentIsBadInput) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "report";
  const std::string args =
      "run --filter directional/backlit --report-dir " + Quote(report.string());
  ASSERT_EQ(Shadecheck(scratch, args).exit_code, 0);
  const fs::path journal = report / "journal.jsonl";
  std::string text = Slurp(journal);
  nlohmann::json header = nlohmann::json::parse(text.substr(0, text.find('\n')));
  for (auto& [key, value] : header["environment"].items()) value = "";
  text.replace(0, text.find('\n'), header.dump());
  std::ofstream(journal, std::ios::binary) << text;
  const Outcome outcome = Shadecheck(scratch, args + " --resume");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_EQ(outcome.err, journal.string() +
                             ": the journal records no renderer or compiler; run again without "
                             "--resume\n");
}

TEST(RunCommand, ShaderFolderWithAFifoIsErrorNotAHang) {
  const TempFolder scratch;
  const fs::path mine = scratch.root() / "mine";
  fs::create_directories(mine);
  ASSERT_EQ(::mkfifo((mine / "directional.frag").c_str(), 0644), 0);
  const Outcome outcome = Shadecheck(
      scratch, "run --filter directional/backlit --shaders " + Quote(mine.string()) +
                   " --shaders shaders --report-dir " + Quote((scratch.root() / "r").string()));
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_THAT(outcome.out,
              HasSubstr("ERROR directional/backlit\n      " + (mine / "directional.frag").string() +
                        ": error: the shader file is a FIFO (named pipe), not a regular file\n"));
}

TEST(RunCommand, ShaderLinkLeadingOutOfTheShaderFolderIsError) {
  const TempFolder scratch;
  const fs::path mine = scratch.root() / "mine";
  fs::create_directories(mine);
  fs::create_symlink(kProject / "shaders" / "directional.frag", mine / "directional.frag");
  const Outcome outcome = Shadecheck(
      scratch, "run --filter directional/backlit --shaders " + Quote(mine.string()) +
                   " --shaders shaders --report-dir " + Quote((scratch.root() / "r").string()));
  EXPECT_EQ(outcome.exit_code, 1);
  EXPECT_THAT(outcome.out,
              HasSubstr((mine / "directional.frag").string() +
                        ": error: the shader file is a symbolic link leading outside its folder " +
                        mine.string() + " (to " +
                        fs::canonical(kProject / "shaders" / "directional.frag").string() + ")"));
}

TEST(RunCommand, ReportDefaultsToShadecheckReportInTheWorkingFolder) {
  const TempFolder scratch;
  const Outcome o =
      testing::RunShadecheckIn(scratch.root(), scratch.root(), "run --filter 'ambient/basic'");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("\nreport: shadecheck-report/report.json\n"));
  EXPECT_THAT(Slurp(scratch.root() / "shadecheck-report" / "report.json"),
              HasSubstr("\"ambient/basic\""));
}

}  // namespace
}  // namespace shadecheck
