// The scheduler's planning and its handling of workers that die, with stand-in worker scripts (the
// real worker, through glslang and OSMesa, is tested in tests/e2e/grade_test.cc).
#include "harness/grade/grader.h"

#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
  const GradeRun run = Grade({PlanSubmission(TwoShaders(), (folder.root() / "sub").string())},
                             config, [&](const SubmissionPlan&, const CaseResult&) { ++reported; });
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
      Grade({PlanSubmission(TwoShaders(), (folder.root() / "sub").string())}, config, nullptr);
  EXPECT_EQ(run.submissions[0].results[2].status, CaseStatus::kCrash);
  EXPECT_EQ(run.submissions[0].results[2].message,
            "the worker exited with code 3 running this case (it said: error: out of luck)");
}

}  // namespace
}  // namespace shadecheck
