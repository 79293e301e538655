#include "harness/session/session.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness/report/journal.h"
#include "tests/support/sample_report.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using testing::SampleCase;
using testing::SampleReport;

// Two submissions of three cases; the second's "b" stems like the first's would without the
// submission, so only the (submission, case) pair tells them apart.
std::vector<CaseKey> Keys() {
  return {{"alice", "ambient/basic"}, {"alice", "spot/cone"}, {"alice", "fog/far"},
          {"bob", "ambient/basic"},   {"bob", "spot/cone"},   {"bob", "fog/far"}};
}

ReportCase Journaled(const std::string& submission, const std::string& id, CaseStatus status) {
  ReportCase reported = SampleCase(id, status);
  reported.result.submission = submission;
  return reported;
}

TEST(PlanSessionTest, UnshardedRunsEveryItemInOrder) {
  const SessionPlan plan = PlanSession(Keys(), std::nullopt);
  EXPECT_EQ(plan.selected, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(plan.Find({"bob", "spot/cone"}), 4u);
  EXPECT_FALSE(plan.Find({"carol", "spot/cone"}));
  EXPECT_FALSE(plan.shard_info());
}

// Stems are computed over the whole run, so every shard names a case's images alike.
TEST(PlanSessionTest, ShardsKeepTheWholeRunsStems) {
  const SessionPlan whole = PlanSession(Keys(), std::nullopt);
  for (int index = 0; index < 2; ++index) {
    const SessionPlan shard = PlanSession(Keys(), Shard{index, 2});
    EXPECT_EQ(shard.stems, whole.stems);
    for (std::size_t i = 0; i < Keys().size(); ++i) {
      EXPECT_EQ(shard.Find(Keys()[i]).has_value(), static_cast<int>(i % 2) == index) << i;
    }
    ASSERT_TRUE(shard.shard_info());
    EXPECT_EQ(*shard.shard_info(), (ShardInfo{index, 2, 6}));
  }
}

TEST(PlanSessionTest, StemsAreUnique) {
  // "a/b" of no submission and "b" of submission "a" would both stem "a/b".
  const SessionPlan plan = PlanSession({{"", "a/b"}, {"a", "b"}}, std::nullopt);
  ASSERT_EQ(plan.stems.size(), 2u);
  EXPECT_NE(plan.stems[0], plan.stems[1]);
}

// Submissions `x_y` and `x/y` once both stemmed "x_y_a": the first given kept it, so given in
// another order (a resumed run) each named the other's images.
TEST(PlanSessionTest, StemsOfSubmissionsDifferAndDoNotDependOnTheirOrder) {
  const SessionPlan plan = PlanSession({{"x_y", "a"}, {"x/y", "a"}}, std::nullopt);
  const SessionPlan reordered = PlanSession({{"x/y", "a"}, {"x_y", "a"}}, std::nullopt);
  EXPECT_NE(plan.stems[0], plan.stems[1]);
  EXPECT_EQ(plan.stems[0], reordered.stems[1]);
  EXPECT_EQ(plan.stems[1], reordered.stems[0]);
}

class ResumeSessionTest : public ::testing::Test {
 protected:
  void WriteJournal(const std::vector<ReportCase>& cases) {
    auto journal = JournalWriter::Create(folder_.root(), {SampleReport().environment, cases});
    ASSERT_TRUE(journal) << journal.error().message;
  }
  TempFolder folder_;
};

TEST_F(ResumeSessionTest, JournaledCasesLandAtTheirItems) {
  WriteJournal({Journaled("bob", "spot/cone", CaseStatus::kFail),
                Journaled("alice", "ambient/basic", CaseStatus::kPass)});
  const SessionPlan plan = PlanSession(Keys(), std::nullopt);
  const auto resumed = ResumeSession(folder_.root(), plan, "--cases");
  ASSERT_TRUE(resumed) << resumed.error().message;
  EXPECT_EQ(resumed->count, 2u);
  ASSERT_EQ(resumed->finished.size(), 6u);
  ASSERT_TRUE(resumed->finished[4]);
  EXPECT_EQ(resumed->finished[4]->result.status, CaseStatus::kFail);
  ASSERT_TRUE(resumed->finished[0]);
  EXPECT_EQ(resumed->finished[0]->result.submission, "alice");
  EXPECT_FALSE(resumed->finished[3]);  // bob's ambient/basic is not alice's
  EXPECT_EQ(resumed->environment, SampleReport().environment);
}

TEST_F(ResumeSessionTest, ACaseJournaledTwiceCountsOnceAndKeepsTheLater) {
  WriteJournal({Journaled("bob", "spot/cone", CaseStatus::kFail),
                Journaled("bob", "spot/cone", CaseStatus::kPass)});
  const auto resumed = ResumeSession(folder_.root(), PlanSession(Keys(), std::nullopt), "x");
  ASSERT_TRUE(resumed) << resumed.error().message;
  EXPECT_EQ(resumed->count, 1u);
  EXPECT_EQ(resumed->finished[4]->result.status, CaseStatus::kPass);
}

TEST_F(ResumeSessionTest, ACaseOfAnotherShardIsAnError) {
  WriteJournal({Journaled("alice", "spot/cone", CaseStatus::kPass)});  // item 1: shard 1 of 2
  const auto resumed =
      ResumeSession(folder_.root(), PlanSession(Keys(), Shard{0, 2}), "--cases and --shard");
  ASSERT_FALSE(resumed);
  EXPECT_EQ(resumed.error().message,
            (folder_.root() / kJournalFile).string() +
                ": case 'alice/spot/cone' is not part of this run; resume with the same --cases "
                "and --shard");
}

TEST_F(ResumeSessionTest, AnotherEnvironmentIsRefusedByName) {
  WriteJournal({});
  const auto resumed = ResumeSession(folder_.root(), PlanSession(Keys(), std::nullopt), "x");
  ASSERT_TRUE(resumed) << resumed.error().message;
  EXPECT_TRUE(CheckResumedEnvironment(*resumed, SampleReport().environment, folder_.root(), "run"));
  Environment other = SampleReport().environment;
  other.frontend = "glsl";
  const auto checked = CheckResumedEnvironment(*resumed, other, folder_.root(), "grade");
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message, (folder_.root() / kJournalFile).string() +
                                         ": front end 'spirv' in the journal, 'glsl' here; "
                                         "grade again without --resume");
}

TEST_F(ResumeSessionTest, TheNewJournalKeepsTheSlicesFinishedCasesInRunOrder) {
  const SessionPlan plan = PlanSession(Keys(), Shard{1, 2});  // items 1, 3, 5
  Finished finished(plan.items.size());
  finished[5] = Journaled("bob", "fog/far", CaseStatus::kSkip);
  finished[1] = Journaled("alice", "spot/cone", CaseStatus::kError);
  folder_.Write("images/stale.png.tmp", "half a file");
  auto journal = OpenSessionJournal(folder_.root(), SampleReport().environment, plan, finished);
  ASSERT_TRUE(journal) << journal.error().message;
  EXPECT_FALSE(std::filesystem::exists(folder_.root() / "images/stale.png.tmp"));
  const auto read = ReadJournal(folder_.root());
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->cases.size(), 2u);
  EXPECT_EQ(read->cases[0].result.id, "spot/cone");
  EXPECT_EQ(read->cases[1].result.id, "fog/far");
}

TEST(AssembleReportTest, TheSlicesResultsInRunOrderWithTheShard) {
  const SessionPlan plan = PlanSession(Keys(), Shard{0, 2});  // items 0, 2, 4
  Finished finished(plan.items.size());
  finished[4] = Journaled("bob", "spot/cone", CaseStatus::kFail);
  finished[0] = Journaled("alice", "ambient/basic", CaseStatus::kPass);
  EXPECT_EQ(FirstMissingResult(plan, finished), "alice/fog/far");
  const Report report = AssembleReport(plan, finished, SampleReport().environment);
  ASSERT_EQ(report.cases.size(), 2u);
  EXPECT_EQ(report.cases[0].result.submission, "alice");
  EXPECT_EQ(report.cases[1].result.submission, "bob");
  EXPECT_EQ(report.shard, (ShardInfo{0, 2, 6}));
  EXPECT_EQ(report.environment, SampleReport().environment);
}

std::vector<std::string> IdsOf(const Result<std::vector<CaseSpec>>& cases) {
  std::vector<std::string> ids;
  if (!cases) {
    ADD_FAILURE() << cases.error().message;
    return ids;
  }
  for (const CaseSpec& spec : *cases) ids.push_back(spec.id);
  return ids;
}

std::vector<CaseSpec> CasesWithIds(std::initializer_list<const char*> ids) {
  std::vector<CaseSpec> cases;
  for (const char* id : ids) cases.emplace_back().id = id;
  return cases;
}

TEST(SelectCasesTest, FiltersByGlobAndRefusesAnEmptySelection) {
  const std::vector<CaseSpec> cases = CasesWithIds({"spot/cone", "ambient/basic", "spot/rim"});
  EXPECT_EQ(IdsOf(SelectCases(cases, {{"spot/*"}, {}})),
            (std::vector<std::string>{"spot/cone", "spot/rim"}));
  EXPECT_EQ(IdsOf(SelectCases(cases, {{""}, {}})).size(), 3u);
  EXPECT_EQ(IdsOf(SelectCases(cases, {})).size(), 3u);
  const auto none = SelectCases(cases, {{"fog/*"}, {}});
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().message, "error: no case matches --filter 'fog/*'");
}

// As ctest -R/-E and gtest's filter: any --filter selects, every --exclude removes, in the suite's
// order whatever the order of the globs.
TEST(SelectCasesTest, RepeatedFiltersSelectAnyAndExcludesRemove) {
  const std::vector<CaseSpec> cases =
      CasesWithIds({"ambient/basic", "fog/far", "spot/cone", "spot/cone[x=1]", "spot/rim"});
  EXPECT_EQ(IdsOf(SelectCases(cases, {{"spot/*", "ambient/*"}, {}})),
            (std::vector<std::string>{"ambient/basic", "spot/cone", "spot/cone[x=1]", "spot/rim"}));
  EXPECT_EQ(IdsOf(SelectCases(cases, {{"spot/*", "ambient/*"}, {"*\\[*", "*/rim"}})),
            (std::vector<std::string>{"ambient/basic", "spot/cone"}));
  EXPECT_EQ(IdsOf(SelectCases(cases, {{}, {"spot/*"}})),
            (std::vector<std::string>{"ambient/basic", "fog/far"}));
}

TEST(SelectCasesTest, AnEmptySelectionNamesTheGlobsThatEmptiedIt) {
  const std::vector<CaseSpec> cases = CasesWithIds({"ambient/basic", "spot/cone"});
  const auto unmatched = SelectCases(cases, {{"fog/*", "phong/*"}, {"spot/*"}});
  ASSERT_FALSE(unmatched);
  EXPECT_EQ(unmatched.error().message,
            "error: no case matches --filter 'fog/*' or --filter 'phong/*'");
  const auto excluded = SelectCases(cases, {{"spot/*"}, {"*/cone"}});
  ASSERT_FALSE(excluded);
  EXPECT_EQ(excluded.error().message,
            "error: --exclude '*/cone' leaves no case of --filter 'spot/*'");
  const auto all = SelectCases(cases, {{}, {"ambient/*", "spot/*"}});
  ASSERT_FALSE(all);
  EXPECT_EQ(all.error().message,
            "error: --exclude 'ambient/*' or --exclude 'spot/*' leaves no case");
  const auto empty = SelectCases({}, {});
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().message, "error: the case folder has no cases");
}

}  // namespace
}  // namespace shadecheck
