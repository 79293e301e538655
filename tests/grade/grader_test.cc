// The scheduler's planning and its handling of workers that die, with stand-in worker scripts (the
// real worker, through glslang and OSMesa, is tested in tests/e2e/grade_test.cc).
#include "harness/grade/grader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/grade/worker_protocol.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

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

TEST(Grader, WorkerCommandPassesValuesAttachedToTheirOptions) {
  GradeConfig config;
  config.worker_binary = "shadecheck";
  config.timeout_seconds = 2;
  config.llvmpipe_threads = 3;
  EXPECT_THAT(WorkerCommand(config, "-odd", {"point/a"}),
              ElementsAre("shadecheck", "grade-worker", "--submission=-odd", "--cpu-seconds=6",
                          "--", "point/a"));
}

// A stand-in worker: a shell script `body`.
std::string Script(const TempFolder& folder, const std::string& body) {
  const auto path = folder.Write("worker.sh", "#!/bin/sh\n" + body + "\n");
  ::chmod(path.c_str(), 0755);
  return path.string();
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
             .on_environment = nullptr});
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

// A stand-in worker that sends a hello and a failing case with images, as the real one does.
std::string ReplayingWorker(const TempFolder& folder) {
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
  return Script(folder, "cat '" + messages.string() + "' >&3");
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
                                  }});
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

}  // namespace
}  // namespace shadecheck
