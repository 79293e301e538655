#include "harness/grade/feedback.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

// Two images agree at a channel within kMatchRelative of the larger magnitude plus
// kMatchAbsolute, and not beyond; NaN only with NaN, an infinity only with itself.
TEST(PixelsAgree, WithinTheToleranceOfTwoOrderingsAndNotBeyond) {
  const auto agree = [](float a, float b) {
    const float x[4] = {0.5f, 0.5f, 0.5f, a};
    const float y[4] = {0.5f, 0.5f, 0.5f, b};
    return PixelsAgree(x, y);
  };
  EXPECT_TRUE(agree(0.75f, 0.75f));
  const double inside = 0.75 * (1.0 + 0.9 * kMatchRelative);
  const double outside = 0.75 * (1.0 + 1.1 * kMatchRelative) + kMatchAbsolute;
  EXPECT_TRUE(agree(0.75f, static_cast<float>(inside)));
  EXPECT_FALSE(agree(0.75f, static_cast<float>(outside)));
  EXPECT_TRUE(agree(0.0f, static_cast<float>(0.9 * kMatchAbsolute)));
  EXPECT_FALSE(agree(0.0f, static_cast<float>(2.0 * kMatchAbsolute)));
  // An edit's smallest effect the vocabulary writes (a constant by 5%) is far outside.
  EXPECT_FALSE(agree(0.75f, 0.75f * 1.05f));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(agree(nan, nan));
  EXPECT_FALSE(agree(nan, 0.0f));
  EXPECT_FALSE(agree(0.0f, nan));
  EXPECT_TRUE(agree(inf, inf));
  EXPECT_FALSE(agree(inf, -inf));
  EXPECT_FALSE(agree(inf, std::numeric_limits<float>::max()));
}

CaseResult Failing(std::string sentence, std::vector<std::string> edits = {}) {
  CaseResult r;
  r.status = CaseStatus::kFail;
  r.grade.feedback = {.sentence = std::move(sentence), .edits = std::move(edits)};
  return r;
}

// The gradebook's summary is the most common finding over the shader's failing cases: the edit
// as the sentence names it, or that none explains it and where the output is wrong; the first
// of equally common ones.
TEST(FeedbackSummary, TheMostCommonFindingAndHowManySayIt) {
  const CaseResult named = Failing(
      "explained: d.frag:27: max(0.0, x) behaves as x at every pixel of the shader's 52 cases",
      {"d.frag:27:21: max(0.0, x) → x"});
  const CaseResult alpha = Failing(
      "no single edit of the lecture's d shader (80 tried) explains the wrong pixels; the "
      "output is wrong only in alpha");
  const CaseResult none = Failing("no single edit of the lecture's d shader (80 tried) explains "
                                  "the output (case d/a showed it)");
  const CaseResult quiet = Failing("");
  EXPECT_EQ(FeedbackSummary("d", {&named, &alpha, &named, &quiet}),
            "d: d.frag:27: max(0.0, x) behaves as x (2 of 4 failing cases)");
  EXPECT_EQ(FeedbackSummary("d", {&alpha, &none}),
            "d: no single edit explains it, wrong only in alpha (1 of 2 failing cases)");
  EXPECT_EQ(FeedbackSummary("d", {&none, &alpha, &alpha}),
            "d: no single edit explains it, wrong only in alpha (2 of 3 failing cases)");
  EXPECT_EQ(FeedbackSummary("d", {&quiet}), "");
}

}  // namespace
}  // namespace shadecheck
