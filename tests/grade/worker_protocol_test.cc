#include "harness/grade/worker_protocol.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

CaseResult Failing() {
  CaseResult result;
  result.id = "directional/backlit";
  result.shader = "directional";
  result.path = "cases/directional/backlit.toml";
  result.status = CaseStatus::kFail;
  result.message = "closest: ...";
  result.grade.matched = "fixed";
  result.grade.corrections = {"renormalize_normal"};
  result.grade.feedback = {.sentence = "explained: a", .edits = {"point.frag:1:2: a → b"}};
  result.width = 1;
  result.height = 1;
  result.expected = {0.25f, 0.5f, 0.75f, 1.0f};
  result.actual = {std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.75f, 1.0f};
  CompareResult comparison;
  comparison.compared = 1;
  comparison.over_tolerance = 1;
  comparison.max_abs_error = std::numeric_limits<double>::infinity();
  comparison.error_map = {std::numeric_limits<float>::infinity()};
  comparison.worst.x = 0;
  comparison.worst.margin = -0.5;
  result.comparison = comparison;
  // Each stage a different count of nanoseconds, so that a swap shows.
  using std::chrono::nanoseconds;
  result.times = {.compile = nanoseconds(1),
                  .setup = nanoseconds(2),
                  .render = nanoseconds(3),
                  .readback = nanoseconds(4),
                  .reference = nanoseconds(5),
                  .compare = nanoseconds(6),
                  .report = nanoseconds(7),
                  .feedback = nanoseconds(8'000'000'000'123)};
  return result;
}

TEST(WorkerProtocol, ResultRoundTripsThroughAPipe) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ASSERT_TRUE(WriteMessage(fds[1], HelloMessage({"osmesa", "spirv", "llvmpipe", "4.5", "g", "s"})));
  ASSERT_TRUE(WriteMessage(fds[1], ResultMessage(Failing())));
  ::close(fds[1]);
  MessageReader reader;
  char buffer[7];  // small reads: messages arrive in pieces
  ssize_t n = 0;
  while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0) {
    reader.Append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  auto hello = reader.Next();
  ASSERT_TRUE(hello && *hello);
  auto environment = ParseHello(**hello);
  ASSERT_TRUE(environment);
  EXPECT_EQ(environment->renderer, "llvmpipe");
  auto message = reader.Next();
  ASSERT_TRUE(message && *message);
  auto result = ParseResult(**message);
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(result->id, "directional/backlit");
  EXPECT_EQ(result->status, CaseStatus::kFail);
  EXPECT_EQ(result->expected, Failing().expected);
  EXPECT_EQ(result->message, "closest: ...");
  EXPECT_EQ(result->grade.matched, "fixed");
  EXPECT_EQ(result->grade.corrections, Failing().grade.corrections);
  EXPECT_EQ(result->grade.feedback.sentence, "explained: a");
  EXPECT_EQ(result->grade.feedback.edits, Failing().grade.feedback.edits);
  EXPECT_TRUE(std::isnan(result->actual[0]));
  ASSERT_TRUE(result->comparison);
  EXPECT_TRUE(std::isinf(result->comparison->max_abs_error));
  EXPECT_EQ(result->comparison->worst.margin, -0.5);
  const StageTimes sent = Failing().times;
  const StageTimes& got = result->times;
  EXPECT_EQ(got.compile, sent.compile);
  EXPECT_EQ(got.setup, sent.setup);
  EXPECT_EQ(got.render, sent.render);
  EXPECT_EQ(got.readback, sent.readback);
  EXPECT_EQ(got.reference, sent.reference);
  EXPECT_EQ(got.compare, sent.compare);
  EXPECT_EQ(got.report, sent.report);
  EXPECT_EQ(got.feedback, sent.feedback);
  auto none = reader.Next();
  ASSERT_TRUE(none);
  EXPECT_FALSE(*none);
}

TEST(WorkerProtocol, OversizedLengthIsAnError) {
  MessageReader reader;
  const char header[4] = {'\xff', '\xff', '\xff', '\x7f'};
  reader.Append(header, sizeof header);
  EXPECT_FALSE(reader.Next());
}

}  // namespace
}  // namespace shadecheck
