#include "harness/cases/expectations.h"

#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

std::vector<CaseSpec> Cases(std::initializer_list<const char*> ids) {
  std::vector<CaseSpec> cases;
  for (const char* id : ids) {
    CaseSpec spec;
    spec.id = id;
    cases.push_back(spec);
  }
  return cases;
}

Result<Expectations> Load(const TempFolder& scratch, const std::string& text) {
  return LoadExpectations(scratch.Write("expectations.toml", text));
}

TEST(MatchesCaseTest, ExactIdEvenWithBrackets) {
  EXPECT_TRUE(MatchesCase("spot/a[x=1]", "spot/a[x=1]"));
  EXPECT_TRUE(MatchesCase("spot/*", "spot/a[x=1]"));
  EXPECT_FALSE(MatchesCase("spot/a", "spot/a[x=1]"));
}

TEST(LoadExpectationsTest, AbsentFileIsNoExpectations) {
  const TempFolder scratch;
  const auto loaded = LoadExpectations(scratch.root() / "expectations.toml");
  ASSERT_TRUE(loaded);
  EXPECT_TRUE(loaded->fails.empty());
  EXPECT_TRUE(loaded->skips.empty());
}

TEST(LoadExpectationsTest, ReadsFailsAndSkips) {
  const TempFolder scratch;
  const auto loaded = Load(scratch,
                           "[[fail]]\ncase = \"spot/*\"\nreason = \"Mesa bug\"\n\n"
                           "[[skip]]\ncase = \"fog/far\"\nreason = \"slow\"\n");
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_EQ(loaded->fails.size(), 1u);
  EXPECT_EQ(loaded->fails[0].pattern, "spot/*");
  EXPECT_EQ(loaded->fails[0].reason, "Mesa bug");
  EXPECT_EQ(loaded->fails[0].where.line, 2);
  ASSERT_EQ(loaded->skips.size(), 1u);
  EXPECT_EQ(loaded->skips[0].pattern, "fog/far");
}

TEST(LoadExpectationsTest, MissingReasonIsErrorAtTheEntry) {
  const TempFolder scratch;
  const auto loaded = Load(scratch, "[[fail]]\ncase = \"spot/*\"\n");
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message,
            (scratch.root() / "expectations.toml").string() + ":1:1: [[fail]] has no 'reason'");
}

TEST(LoadExpectationsTest, UnknownKeyIsError) {
  const TempFolder scratch;
  const auto loaded = Load(scratch, "[[skip]]\ncase = \"a\"\nreason = \"r\"\nwhy = \"x\"\n");
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message, (scratch.root() / "expectations.toml").string() +
                                        ":4:1: unknown key 'why' in [[skip]]");
}

TEST(LoadExpectationsTest, WrongTypeIsError) {
  const TempFolder scratch;
  const auto loaded = Load(scratch, "[[skip]]\ncase = 3\nreason = \"r\"\n");
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message, (scratch.root() / "expectations.toml").string() +
                                        ":2:8: 'case' must be a string, not an integer");
}

TEST(LoadExpectationsTest, SamePatternTwiceIsError) {
  const TempFolder scratch;
  const auto loaded = Load(scratch,
                           "[[fail]]\ncase = \"a\"\nreason = \"r\"\n"
                           "[[skip]]\ncase = \"a\"\nreason = \"s\"\n");
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message, (scratch.root() / "expectations.toml").string() +
                                        ":5:8: 'a' is already listed at line 2");
}

TEST(CheckExpectationsTest, PatternMatchingNoCaseIsError) {
  const TempFolder scratch;
  const auto loaded = Load(scratch, "[[fail]]\ncase = \"nope/*\"\nreason = \"r\"\n");
  ASSERT_TRUE(loaded);
  const auto checked = CheckExpectations(*loaded, Cases({"a/b"}));
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message,
            (scratch.root() / "expectations.toml").string() + ":2:8: 'nope/*' matches no case");
}

TEST(CheckExpectationsTest, CaseBothFailingAndSkippedIsError) {
  const TempFolder scratch;
  const auto loaded = Load(scratch,
                           "[[fail]]\ncase = \"a/*\"\nreason = \"r\"\n"
                           "[[skip]]\ncase = \"a/b\"\nreason = \"s\"\n");
  ASSERT_TRUE(loaded);
  const auto checked = CheckExpectations(*loaded, Cases({"a/b", "a/c"}));
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message,
            (scratch.root() / "expectations.toml").string() +
                ":5:8: case 'a/b' is skipped here and expected to fail at line 2; list it once");
}

TEST(ApplyExpectedFailuresTest, MarksAndJoinsReasons) {
  const TempFolder scratch;
  const auto loaded = Load(scratch, "[[fail]]\ncase = \"a/*\"\nreason = \"Mesa bug\"\n");
  ASSERT_TRUE(loaded);
  std::vector<CaseSpec> cases = Cases({"a/b", "a/c", "z/y"});
  cases[1].expect_xfail = true;
  cases[1].expect_reason = "lecture defect";
  ApplyExpectedFailures(*loaded, cases);
  EXPECT_TRUE(cases[0].expect_xfail);
  EXPECT_EQ(cases[0].expect_reason, "Mesa bug");
  EXPECT_EQ(cases[1].expect_reason, "lecture defect; Mesa bug");
  EXPECT_FALSE(cases[2].expect_xfail);
}

TEST(SkipReasonTest, FirstMatchingSkip) {
  const TempFolder scratch;
  const auto loaded = Load(scratch, "[[skip]]\ncase = \"a/*\"\nreason = \"slow\"\n");
  ASSERT_TRUE(loaded);
  EXPECT_EQ(SkipReason(*loaded, "a/b"), "slow");
  EXPECT_EQ(SkipReason(*loaded, "b/a"), std::nullopt);
}

}  // namespace
}  // namespace shadecheck
