#include "harness/grade/worker_main.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

constexpr int kNoPipe = -1;  // the errors come before anything is written

TEST(WorkerMain, ACaseIdTheSuiteLacksIsAnError) {
  GradeWorkerArgs args;
  args.case_ids = {"directional/nowhere"};
  const Result<void> served = RunGradeWorker(Suite{}, args, kNoPipe);
  ASSERT_FALSE(served);
  EXPECT_EQ(served.error().message, "error: no case 'directional/nowhere'");
}

TEST(WorkerMain, AnAcceptWithoutItsShaderIsAnError) {
  GradeWorkerArgs args;
  args.accept = {"phong=lecture,fixed", "fixed"};
  const Result<void> served = RunGradeWorker(Suite{}, args, kNoPipe);
  ASSERT_FALSE(served);
  EXPECT_EQ(served.error().message, "error: --accept 'fixed' is not SHADER=FORMULA,...");
}

}  // namespace
}  // namespace shadecheck
