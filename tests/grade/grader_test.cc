// The scheduler's planning and its handling of workers that die, with stand-in worker scripts (the
// real worker, through glslang and OSMesa, is tested in tests/e2e/grade_test.cc).
#include "harness/grade/grader.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/grade/worker_protocol.h"
#include "tests/support/as_nobody.h"
#include "tests/support/stand_in_worker.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::Script;

namespace fs = std::filesystem;

Suite TwoShaders() {
  Suite suite;
  for (const std::string name : {"directional", "point"}) {
    ShaderBinding binding;
    binding.name = name;
    binding.vertex_file = name + ".vert";
    binding.fragment_file = name + ".frag";
    suite.bindings[name] = binding;
    for (const std::string c : {"a", "b"}) {
      CaseSpec spec;
      spec.id = name + "/" + c;
      spec.shader = name;
      suite.cases.push_back(spec);
    }
  }
  return suite;
}

std::string ReadAll(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Grader, CasesOfShadersWithoutFilesAreMissing) {
  const TempFolder folder;
  folder.Write("sub/point.vert", "");
  const SubmissionPlan plan = PlanSubmission(TwoShaders(), (folder.root() / "sub").string());
  EXPECT_EQ(plan.results[0].status, CaseStatus::kMissing);
  EXPECT_EQ(plan.results[0].message,
            "the submission has neither directional.vert nor directional.frag");
  EXPECT_THAT(plan.to_run, ElementsAre(2, 3));
  EXPECT_EQ(plan.results[2].submission, (folder.root() / "sub").string());
}

TEST(Grader, FolderThatDoesNotExistMakesEveryCaseMissing) {
  const SubmissionPlan plan = PlanSubmission(TwoShaders(), "no/such/folder");
  EXPECT_TRUE(plan.to_run.empty());
  EXPECT_EQ(plan.results[3].status, CaseStatus::kMissing);
  EXPECT_EQ(plan.results[3].message, "no/such/folder: no such submission folder");
}

TEST(Grader, SymlinkLoopFolderMakesEveryCaseErrorSayingWhy) {
  const TempFolder folder;
  const fs::path loop = folder.root() / "loop";
  fs::create_symlink("loop", loop);
  const SubmissionPlan plan = PlanSubmission(TwoShaders(), loop.string());
  EXPECT_TRUE(plan.to_run.empty());
  EXPECT_EQ(
      plan.problem,
      loop.string() + ": cannot open the submission folder: Too many levels of symbolic links");
  EXPECT_EQ(plan.results[3].status, CaseStatus::kError);
  EXPECT_EQ(plan.results[3].message, plan.problem);
}

TEST(Grader, RegularFileAsFolderMakesEveryCaseError) {
  const TempFolder folder;
  const fs::path file = folder.Write("alice", "not a folder");
  const SubmissionPlan plan = PlanSubmission(TwoShaders(), file.string());
  EXPECT_TRUE(plan.to_run.empty());
  EXPECT_EQ(plan.results[0].status, CaseStatus::kError);
  EXPECT_EQ(plan.results[0].message, file.string() + ": a regular file, not a submission folder");
}

TEST(Grader, UnreadableFolderMakesEveryCaseError) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  const fs::path sub = folder.root() / "sub";
  fs::permissions(sub, fs::perms::none);
  const std::string message = testing::AsNobody([&sub] {
    const SubmissionPlan plan = PlanSubmission(TwoShaders(), sub.string());
    return std::string(StatusName(plan.results[2].status)) + " " + plan.results[2].message;
  });
  fs::permissions(sub, fs::perms::owner_all);
  EXPECT_EQ(message,
            "error " + sub.string() + ": cannot read the submission folder: Permission denied");
}

TEST(Grader, DanglingShaderLinkIsTheSubmissionsFileNotMissing) {
  const TempFolder folder;
  fs::create_directories(folder.root() / "sub");
  fs::create_symlink("nowhere.frag", folder.root() / "sub" / "point.frag");
  const SubmissionPlan plan = PlanSubmission(TwoShaders(), (folder.root() / "sub").string());
  EXPECT_THAT(plan.to_run, ElementsAre(2, 3));  // run, so that ReadStage names the broken link
}

TEST(Grader, SpellingsOfOneFolderHaveOneIdentity) {
  const TempFolder folder;
  fs::create_directories(folder.root() / "alice");
  fs::create_symlink("alice", folder.root() / "link");
  const std::string alice = (folder.root() / "alice").string();
  const std::string identity = SubmissionIdentity(alice);
  EXPECT_EQ(SubmissionIdentity(alice + "/"), identity);
  EXPECT_EQ(SubmissionIdentity((folder.root() / "." / "alice").string()), identity);
  EXPECT_EQ(SubmissionIdentity((folder.root() / "link").string()), identity);
  EXPECT_NE(SubmissionIdentity((folder.root() / "bob").string()), identity);
}

TEST(Grader, MissingAndLoopingFoldersHaveIdentitiesWithoutThrowing) {
  const TempFolder folder;
  fs::create_symlink("loop", folder.root() / "loop");
  const std::string loop = (folder.root() / "loop").string();
  EXPECT_EQ(SubmissionIdentity(loop + "/"), SubmissionIdentity(loop));
  const std::string missing = (folder.root() / "missing").string();
  EXPECT_EQ(SubmissionIdentity(missing + "/"), missing);
}

TEST(Grader, WorkerCommandPassesValuesAttachedToTheirOptions) {
  GradeConfig config;
  config.worker_binary = "shadecheck";
  config.timeout_seconds = 2;
  config.llvmpipe_threads = 3;
  EXPECT_THAT(WorkerCommand(config, "-odd", {"point/a"}),
              ElementsAre("shadecheck", "grade-worker", "--submission=-odd", "--cpu-seconds=6",
                          "--", "point/a"));
}

TEST(Grader, WorkerKilledBySignalMakesItsCasesCrashNamingTheSignal) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  GradeConfig config;
  config.worker_binary = Script(folder, "kill -SEGV $$");
  int reported = 0;
  const GradeRun run =
      Grade({PlanSubmission(TwoShaders(), (folder.root() / "sub").string())}, config,
            {.on_case = [&](const SubmissionPlan&, const CaseResult&) { ++reported; },
             .on_environment = nullptr,
             .stop = nullptr});
  EXPECT_EQ(reported, 4);
  const std::vector<CaseResult>& results = run.submissions[0].results;
  EXPECT_EQ(results[0].status, CaseStatus::kMissing);
  EXPECT_EQ(results[2].status, CaseStatus::kCrash);
  EXPECT_THAT(results[2].message, HasSubstr("died of SIGSEGV"));
  EXPECT_EQ(results[3].status, CaseStatus::kCrash);
}

TEST(Grader, WorkerExitingEarlySaysWhatItPrinted) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  GradeConfig config;
  config.worker_binary = Script(folder, "echo 'error: out of luck' >&2; exit 3");
  const GradeRun run =
      Grade({PlanSubmission(TwoShaders(), (folder.root() / "sub").string())}, config, {});
  EXPECT_EQ(run.submissions[0].results[2].status, CaseStatus::kCrash);
  EXPECT_EQ(run.submissions[0].results[2].message,
            "the worker exited with code 3 running this case (it said: error: out of luck)");
}

TEST(Grader, KeepResultsKeepsTheChosenCasesAndRenumbersTheOnesToRun) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  SubmissionPlan plan = PlanSubmission(TwoShaders(), (folder.root() / "sub").string());
  KeepResults(plan, [](std::size_t i) { return i != 2; });  // drops point/a
  ASSERT_EQ(plan.results.size(), 3u);
  EXPECT_EQ(plan.results[0].id, "directional/a");
  EXPECT_EQ(plan.results[2].id, "point/b");
  EXPECT_THAT(plan.to_run, ElementsAre(2));
}

// The messages a worker sends for a failing point/a with images, as the real one does; their file.
std::string FailingPointMessages(const TempFolder& folder);

// A stand-in worker that sends a hello and a failing case with images, as the real one does.
std::string ReplayingWorker(const TempFolder& folder) {
  return Script(folder, "cat '" + FailingPointMessages(folder) + "' >&3");
}

std::string FailingPointMessages(const TempFolder& folder) {
  CaseResult failed;
  failed.id = "point/a";
  failed.shader = "point";
  failed.status = CaseStatus::kFail;
  failed.width = 2;
  failed.height = 1;
  failed.expected.assign(8, 0.25f);
  failed.actual.assign(8, 0.75f);
  failed.comparison = CompareResult{};
  failed.comparison->error_map.assign(2, 0.5f);
  const auto messages = folder.root() / "messages.bin";
  {
    const int fd = ::open(messages.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    EXPECT_TRUE(WriteMessage(fd, HelloMessage(Environment{"osmesa", "spirv", "llvmpipe", "4.5",
                                                          "glslang", "spirv-tools"})));
    EXPECT_TRUE(WriteMessage(fd, ResultMessage(failed)));
    ::close(fd);
  }
  return messages.string();
}

TEST(Grader, ImagesAreSeenByOnCaseAndNotKeptAfterwards) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  GradeConfig config;
  config.worker_binary = ReplayingWorker(folder);
  SubmissionPlan plan = PlanSubmission(TwoShaders(), (folder.root() / "sub").string());
  KeepResults(plan, [](std::size_t i) { return i == 2; });  // point/a only
  std::vector<std::string> events;
  std::size_t pixels_seen = 0;
  const GradeRun run = Grade({std::move(plan)}, config,
                             {.on_case =
                                  [&](const SubmissionPlan&, const CaseResult& result) {
                                    events.push_back("case " + result.id);
                                    pixels_seen += result.expected.size() + result.actual.size() +
                                                   result.comparison->error_map.size();
                                  },
                              .on_environment =
                                  [&](const Environment& environment) {
                                    events.push_back("hello " + environment.renderer);
                                  },
                              .stop = nullptr});
  EXPECT_THAT(events, ElementsAre("hello llvmpipe", "case point/a"));
  EXPECT_EQ(pixels_seen, 18u);
  const CaseResult& kept = run.submissions[0].results[0];
  EXPECT_EQ(kept.status, CaseStatus::kFail);
  EXPECT_EQ(kept.width, 0);
  EXPECT_EQ(kept.expected.capacity(), 0u);  // freed, not only emptied
  EXPECT_EQ(kept.actual.capacity(), 0u);
  EXPECT_EQ(kept.comparison->error_map.capacity(), 0u);
  EXPECT_EQ(run.environment.renderer, "llvmpipe");
}

TEST(Grader, WorkerKilledFromOutsideIsRetriedOnceAndSaysSo) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  const fs::path first = folder.root() / "first-worker-ran";
  GradeConfig config;
  // The first worker is killed as the OOM killer would; the second one runs the case.
  config.worker_binary = Script(folder, "if [ -e '" + first.string() + "' ]; then cat '" +
                                            FailingPointMessages(folder) + "' >&3; else touch '" +
                                            first.string() + "'; kill -KILL $$; fi");
  SubmissionPlan plan = PlanSubmission(TwoShaders(), (folder.root() / "sub").string());
  KeepResults(plan, [](std::size_t i) { return i == 2; });  // point/a only
  const GradeRun run = Grade({std::move(plan)}, config, {});
  const CaseResult& result = run.submissions[0].results[0];
  EXPECT_EQ(result.status, CaseStatus::kFail);
  EXPECT_TRUE(result.grade.retried);
  EXPECT_EQ(result.grade.retry_signal, "SIGKILL");
  EXPECT_EQ(ReportedMessage(result),
            "retried in a fresh worker: the first one was killed by SIGKILL, which the grader "
            "did not send");
}

TEST(Grader, WorkerKilledFromOutsideTwiceIsCrashSayingItWasRetried) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  GradeConfig config;
  config.worker_binary = Script(folder, "kill -KILL $$");
  const GradeRun run =
      Grade({PlanSubmission(TwoShaders(), (folder.root() / "sub").string())}, config, {});
  const CaseResult& in_flight = run.submissions[0].results[2];
  EXPECT_EQ(in_flight.status, CaseStatus::kCrash);
  EXPECT_TRUE(in_flight.grade.retried);
  EXPECT_EQ(in_flight.message, "the worker died of SIGKILL running this case");
  EXPECT_EQ(ReportedMessage(in_flight),
            "the worker died of SIGKILL running this case; retried in a fresh worker: the first "
            "one was killed by SIGKILL, which the grader did not send");
  EXPECT_FALSE(run.submissions[0].results[3].grade.retried);
  EXPECT_EQ(run.submissions[0].results[3].status, CaseStatus::kCrash);
}

TEST(Grader, SegfaultIsNotRetried) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  const fs::path count = folder.root() / "starts";
  GradeConfig config;
  config.worker_binary = Script(folder, "echo x >> '" + count.string() + "'; kill -SEGV $$");
  const GradeRun run =
      Grade({PlanSubmission(TwoShaders(), (folder.root() / "sub").string())}, config, {});
  EXPECT_EQ(run.submissions[0].results[2].status, CaseStatus::kCrash);
  EXPECT_FALSE(run.submissions[0].results[2].grade.retried);
  EXPECT_EQ(ReadAll(count), "x\n");  // one worker started, not two
}

/// A stand-in worker's timeout: it either answers at once or never.
constexpr double kStandInTimeoutSeconds = 0.5;

// A file holding a worker's hello and, for each of `passed`, a passing result, as the real
// worker writes them; its path.
std::string MessagesFile(const TempFolder& folder, const std::string& name,
                         const std::vector<std::string>& passed) {
  const auto path = folder.root() / name;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (passed.empty()) {
    EXPECT_TRUE(WriteMessage(fd, HelloMessage(Environment{"osmesa", "spirv", "llvmpipe", "4.5",
                                                          "glslang", "spirv-tools"})));
  }
  for (const std::string& id : passed) {
    CaseResult result;
    result.id = id;
    result.shader = id.substr(0, id.find('/'));
    result.status = CaseStatus::kPass;
    EXPECT_TRUE(WriteMessage(fd, ResultMessage(result)));
  }
  ::close(fd);
  return path.string();
}

// A stand-in worker that says hello and then, for each case it is given in order, runs
// `on_case_a` for directional/a and passes every other case.
std::string WorkerStuckOnOneCase(const TempFolder& folder, const std::string& on_case_a) {
  std::string script = "cat '" + MessagesFile(folder, "hello.bin", {}) + "' >&3\nfor arg; do\n";
  script += "  case \"$arg\" in\n    directional/a) " + on_case_a + " ;;\n";
  for (const std::string id : {"directional/b", "point/a", "point/b"}) {
    std::string file = id + ".bin";
    std::replace(file.begin(), file.end(), '/', '_');
    script += "    " + id + ") cat '" + MessagesFile(folder, file, {id}) + "' >&3 ;;\n";
  }
  return Script(folder, script + "  esac\ndone");
}

// The statuses of `run`'s one submission's results, in order.
std::vector<CaseStatus> StatusesOf(const GradeRun& run) {
  std::vector<CaseStatus> statuses;
  for (const CaseResult& result : run.submissions[0].results) statuses.push_back(result.status);
  return statuses;
}

// Grades a submission of both shaders with WorkerStuckOnOneCase(folder, on_case_a), each case
// under kStandInTimeoutSeconds.
GradeRun GradeStuckOnOneCase(const TempFolder& folder, const std::string& on_case_a) {
  folder.Write("sub/directional.frag", "");
  folder.Write("sub/point.frag", "");
  GradeConfig config;
  config.timeout_seconds = kStandInTimeoutSeconds;
  config.worker_binary = WorkerStuckOnOneCase(folder, on_case_a);
  return Grade({PlanSubmission(TwoShaders(), (folder.root() / "sub").string())}, config, {});
}

// Expects `run`'s first case a timeout with `message` and its other cases passing.
void ExpectTheFirstCaseAloneTimedOut(const GradeRun& run, const std::string& message) {
  EXPECT_THAT(StatusesOf(run), ElementsAre(CaseStatus::kTimeout, CaseStatus::kPass,
                                           CaseStatus::kPass, CaseStatus::kPass));
  EXPECT_EQ(run.submissions[0].results[0].message, message);
}

// A program slow on one scene only times out on that case; the submission's other cases, of the
// same shader too, run in a fresh worker and pass.
TEST(Grader, WallClockTimeoutChargesOnlyTheCaseThatRanOutOfTime) {
  const TempFolder folder;
  const fs::path starts = folder.root() / "starts";
  const GradeRun run =
      GradeStuckOnOneCase(folder, "echo x >> '" + starts.string() + "'; exec sleep 60");
  ExpectTheFirstCaseAloneTimedOut(
      run, "did not finish within 0.5 s (wall clock); the worker was killed");
  EXPECT_EQ(run.workers_started, 2);
  EXPECT_EQ(ReadAll(starts), "x\n");  // the stuck case was not run again
}

// A worker stopped from outside (SIGSTOP, by an operator or a scheduler) for longer than the
// timeout is the machine's delay, not the submission's: its case goes on when it is continued.
TEST(Grader, WorkerStoppedLongerThanTheTimeoutIsNotChargedATimeout) {
  const TempFolder folder;
  const std::string passes = MessagesFile(folder, "stopped.bin", {"directional/a"});
  const GradeRun run = GradeStuckOnOneCase(
      folder, "(sleep 2; kill -CONT $$) & kill -STOP $$; cat '" + passes + "' >&3");
  EXPECT_THAT(StatusesOf(run), ElementsAre(CaseStatus::kPass, CaseStatus::kPass, CaseStatus::kPass,
                                           CaseStatus::kPass));
  EXPECT_EQ(run.workers_started, 1);
}

// A case that runs on a CPU past its timeout is charged it, and says it ran out of CPU time.
TEST(Grader, CaseRunningOnACpuPastItsTimeoutIsATimeoutOfCpuTime) {
  const TempFolder folder;
  const GradeRun run = GradeStuckOnOneCase(folder, "while :; do :; done");
  ExpectTheFirstCaseAloneTimedOut(run,
                                  "did not finish within 0.5 s of CPU time; the worker was killed");
}

TEST(Grader, MachineCpusAreAtLeastOneAndNoMoreThanThisProcessMayRunOn) {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  ASSERT_EQ(::sched_getaffinity(0, sizeof allowed, &allowed), 0);
  EXPECT_GE(MachineCpus(), 1);
  EXPECT_LE(MachineCpus(), CPU_COUNT(&allowed));
}

// The CPU-time limit (SIGXCPU) is a timeout too, and charges its case alone.
TEST(Grader, CpuLimitChargesOnlyTheCaseThatRanOutOfTime) {
  const TempFolder folder;
  const GradeRun run = GradeStuckOnOneCase(folder, "kill -XCPU $$");
  ExpectTheFirstCaseAloneTimedOut(
      run, "used more than its CPU-time limit of 0.5 s; the worker was stopped (SIGXCPU)");
}

// A crash, unlike a timeout, is the program's: the shader's later cases are not run, the other
// shader's are.
TEST(Grader, CrashChargesTheShadersLaterCasesWithoutRunningThem) {
  const TempFolder folder;
  const GradeRun run = GradeStuckOnOneCase(folder, "kill -SEGV $$");
  EXPECT_THAT(StatusesOf(run), ElementsAre(CaseStatus::kCrash, CaseStatus::kCrash,
                                           CaseStatus::kPass, CaseStatus::kPass));
  EXPECT_EQ(run.submissions[0].results[1].message,
            "not run: directional/a of the same shader crashed");
}

volatile std::sig_atomic_t g_alarm = 0;
extern "C" void OnAlarm(int) { g_alarm = 1; }

TEST(Grader, StopKillsTheWorkersAndReportsNothingInFlight) {
  const TempFolder folder;
  folder.Write("sub/point.frag", "");
  const fs::path pid_file = folder.root() / "pid";
  GradeConfig config;
  config.worker_binary = Script(folder, "echo $$ > '" + pid_file.string() + "'; exec sleep 60");
  std::vector<std::string> reported;
  g_alarm = 0;
  std::signal(SIGALRM, OnAlarm);
  ::alarm(1);  // a signal wakes Grade as SIGINT would
  const GradeRun run = Grade(
      {PlanSubmission(TwoShaders(), (folder.root() / "sub").string())}, config,
      {.on_case = [&](const SubmissionPlan&, const CaseResult& r) { reported.push_back(r.id); },
       .on_environment = nullptr,
       .stop = [] { return g_alarm != 0; }});
  std::signal(SIGALRM, SIG_DFL);
  EXPECT_TRUE(run.interrupted);
  EXPECT_THAT(reported, ElementsAre("directional/a", "directional/b"));  // the missing ones
  const pid_t worker = std::stoi(ReadAll(pid_file));
  EXPECT_EQ(::kill(worker, 0), -1);  // killed and reaped
  EXPECT_EQ(errno, ESRCH);
}

TEST(Grader, BudgetTimeoutIsEachCasesShareWithinItsBounds) {
  // 540 s for 320 cases on one worker: 1.6875 s each, less the overhead.
  EXPECT_DOUBLE_EQ(BudgetTimeout(540, 320, 1), 540.0 / 320 - kCaseOverheadSeconds);
  EXPECT_DOUBLE_EQ(BudgetTimeout(540, 320, 2), 2 * 540.0 / 320 - kCaseOverheadSeconds);
  EXPECT_EQ(BudgetTimeout(60, 320, 1), kMinBudgetTimeoutSeconds);     // too little: the floor
  EXPECT_EQ(BudgetTimeout(3600, 10, 1), kDefaultCaseTimeoutSeconds);  // plenty: the default
  EXPECT_EQ(BudgetTimeout(100, 0, 1), kDefaultCaseTimeoutSeconds);    // nothing to grade
}

}  // namespace
}  // namespace shadecheck
