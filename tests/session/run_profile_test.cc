#include "harness/session/run_profile.h"

#include <chrono>
#include <cstdlib>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace shadecheck {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// A case whose stages took `each` apiece, `feedback` of it the feedback's.
CaseResult CaseTaking(std::chrono::nanoseconds each, std::chrono::nanoseconds feedback = 0ns) {
  CaseResult result;
  result.times.compile = each;
  result.times.render = each;
  result.times.feedback = feedback;
  return result;
}

TEST(RunProfile, TheTableGivesEachStagesTotalShareAndMeanPerCase) {
  RunResult run;
  run.cases = {CaseTaking(2ms), CaseTaking(2ms)};
  run.totals.compile = 4ms;
  run.totals.render = 4ms;
  run.wall = 10ms;
  run.threads = 3;
  const std::string table = ProfileTable(run, 2ms, "0");
  EXPECT_THAT(table, StartsWith("stage        total ms   share  per case ms\n"
                                "compile           4.0   40.0%        2.000\n"
                                "setup             0.0    0.0%        0.000\n"
                                "render            4.0   40.0%        2.000\n"));
  EXPECT_THAT(table, HasSubstr("report            2.0   20.0%        1.000\n"
                               "sum              10.0  100.0%        5.000\n"));
  EXPECT_THAT(table, HasSubstr("wall 12.0 ms for 2 cases (6.000 ms per case); 3 reference "
                               "threads, LP_NUM_THREADS=0\n"));
  EXPECT_THAT(table, Not(HasSubstr("feedback")));
}

TEST(RunProfile, GradesProfileCountsJudgedCasesAndTheFeedbackApart) {
  GradeProfile profile;
  profile.Add(CaseTaking(1ms));
  profile.Add(CaseTaking(1ms, 3ms));
  profile.Add(CaseResult{});  // not judged in a worker (timed out, crashed, missing)
  EXPECT_EQ(profile.cases, 2);
  EXPECT_EQ(profile.feedback_cases, 1);
  EXPECT_EQ(profile.totals.compile, 2ms);
  EXPECT_EQ(profile.given_feedback.feedback, 3ms);
  EXPECT_THAT(GradeProfileTable(profile, 2),
              HasSubstr("feedback: 1 failing cases, 3.000 ms each against 2.000 ms of their own "
                        "judging (1.500 of it)\n"));
}

TEST(RunProfile, LlvmpipeThreadsSetInTheEnvironmentAreKept) {
  ::setenv("LP_NUM_THREADS", "5", 1);
  EXPECT_EQ(ChooseLlvmpipeThreads(1), "5");
  ::unsetenv("LP_NUM_THREADS");
}

TEST(RunProfile, ReferenceThreadsOnEveryCoreLeaveLlvmpipeNone) {
  ::unsetenv("LP_NUM_THREADS");
  EXPECT_EQ(ChooseLlvmpipeThreads(DefaultRunThreads()), "0");
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
  ::unsetenv("LP_NUM_THREADS");
}

}  // namespace
}  // namespace shadecheck
