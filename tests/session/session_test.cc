#include "harness/session/session.h"

#include <filesystem>
#include <sstream>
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

// A session over a scratch folder whose cases get 2 points each, planned over Keys() and
// started with SampleReport()'s environment; its lines go to out_.
class SessionTest : public ::testing::Test {
 protected:
  Session Started(bool resume = false) {
    auto session = Session::Open(
        {folder_.root(), resume, "grade", "--cases", [](ReportCase& r) { r.points = 2.0; }});
    EXPECT_TRUE(session) << session.error().message;
    EXPECT_TRUE(session->Plan(Keys(), std::nullopt));
    const auto started = session->Start(SampleReport().environment, out_, /*terminal=*/false);
    EXPECT_TRUE(started) << started.error().message;
    return std::move(*session);
  }
  void Record(Session& session, std::size_t i, CaseStatus status = CaseStatus::kPass) {
    CaseResult result = Journaled(Keys()[i].submission, Keys()[i].case_id, status).result;
    session.Record(i, result, "line " + std::to_string(i));
  }
  TempFolder folder_;
  std::ostringstream out_;
};

TEST_F(SessionTest, RecordedCasesAreAmendedJournaledAndReportedInRunOrder) {
  Session session = Started();
  for (std::size_t i : {5, 0, 1, 2, 3, 4})
    Record(session, i, i == 5 ? CaseStatus::kFail : CaseStatus::kPass);
  EXPECT_TRUE(session.HasResult(5));
  EXPECT_EQ(session.counts().passed, 5);
  EXPECT_EQ(out_.str(), "line 5\nline 0\nline 1\nline 2\nline 3\nline 4\n");
  const auto journal = ReadJournal(folder_.root());
  ASSERT_TRUE(journal) << journal.error().message;
  ASSERT_EQ(journal->cases.size(), 6u);
  EXPECT_EQ(journal->cases[0].result.id, "fog/far");
  EXPECT_EQ(journal->cases[0].points, 2.0);
  auto report = session.Finish(/*interrupted=*/false);
  ASSERT_TRUE(report) << report.error().message;
  ASSERT_EQ(report->cases.size(), 6u);
  EXPECT_EQ(report->cases[0].result.id, "ambient/basic");
  EXPECT_EQ(report->cases[5].result.status, CaseStatus::kFail);
  EXPECT_EQ(report->cases[5].points, 2.0);
  EXPECT_EQ(report->environment, SampleReport().environment);
}

TEST_F(SessionTest, AResumedSessionKeepsTheJournalsCasesAmended) {
  auto journal = JournalWriter::Create(
      folder_.root(),
      {SampleReport().environment, {Journaled("bob", "spot/cone", CaseStatus::kFail)}});
  ASSERT_TRUE(journal) << journal.error().message;
  Session session = Started(/*resume=*/true);
  EXPECT_EQ(out_.str(), "resuming: 1 of 6 cases from the journal\n");
  EXPECT_TRUE(session.HasResult(4));
  EXPECT_FALSE(session.HasResult(3));
  for (std::size_t i : {0, 1, 2, 3, 5}) Record(session, i);
  auto report = session.Finish(/*interrupted=*/false);
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_EQ(report->cases[4].result.status, CaseStatus::kFail);
  EXPECT_EQ(report->cases[4].points, 2.0);
}

TEST_F(SessionTest, AnotherEnvironmentThanTheJournalsIsRefusedAtTheStart) {
  ASSERT_TRUE(JournalWriter::Create(folder_.root(), {SampleReport().environment, {}}));
  auto session = Session::Open({folder_.root(), true, "run", "--cases", nullptr});
  ASSERT_TRUE(session) << session.error().message;
  ASSERT_TRUE(session->Plan(Keys(), std::nullopt));
  Environment other = SampleReport().environment;
  other.frontend = "glsl";
  const auto started = session->Start(other, out_, false);
  ASSERT_FALSE(started);
  EXPECT_EQ(started.error().message, (folder_.root() / kJournalFile).string() +
                                         ": front end 'spirv' in the journal, 'glsl' here; "
                                         "run again without --resume");
}

TEST_F(SessionTest, InterruptedWithCasesLeftItStopsSayingHowFarItGot) {
  Session session = Started();
  Record(session, 0);
  const auto report = session.Finish(/*interrupted=*/true);
  ASSERT_FALSE(report);
  EXPECT_TRUE(report.error().interrupted);
  EXPECT_EQ(report.error().message, InterruptedLine(1, 6));
}

TEST_F(SessionTest, InterruptedAfterTheLastCaseItReports) {
  Session session = Started();
  for (std::size_t i = 0; i < Keys().size(); ++i) Record(session, i);
  EXPECT_TRUE(session.Finish(/*interrupted=*/true));
}

TEST_F(SessionTest, ARejectedSessionJournalsNoMoreCasesAndFailsWithItsMessage) {
  Session session = Started();
  Record(session, 0);
  session.Reject("error: a worker ran elsewhere");
  for (std::size_t i = 1; i < Keys().size(); ++i) Record(session, i);
  const auto journal = ReadJournal(folder_.root());
  ASSERT_TRUE(journal) << journal.error().message;
  EXPECT_EQ(journal->cases.size(), 1u);
  const auto report = session.Finish(/*interrupted=*/false);
  ASSERT_FALSE(report);
  EXPECT_FALSE(report.error().interrupted);
  EXPECT_EQ(report.error().message, "error: a worker ran elsewhere");
}

TEST_F(SessionTest, ACaseWithoutAResultIsNamed) {
  Session session = Started();
  for (std::size_t i : {0, 2, 3, 4, 5}) Record(session, i);
  const auto report = session.Finish(/*interrupted=*/false);
  ASSERT_FALSE(report);
  EXPECT_EQ(report.error().message, "error: no result for alice/spot/cone");
}

TEST_F(SessionTest, AReportFileThatCannotBeWrittenSaysTheJournalKeepsTheCases) {
  Session session = Started();
  const auto refuse = [](const Report&, const std::filesystem::path&, const ReportFileOptions&) {
    return Result<void>(Fail("report.json: disk full"));
  };
  const auto written = session.Write(SampleReport(), refuse, {});
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message, "error: report.json: disk full\n" + KeptAfterWriteErrorLine());
}

TEST_F(SessionTest, WithoutAJournalAWriteErrorSaysOnlyWhatFailed) {
  auto session = Session::Open({folder_.root(), false, "merge", "", nullptr});
  ASSERT_TRUE(session) << session.error().message;
  std::filesystem::path written_to;
  const auto write = [&](const Report&, const std::filesystem::path& dir,
                         const ReportFileOptions&) {
    written_to = dir;
    return Result<void>(Fail("report.json: disk full"));
  };
  const auto written = session->Write(SampleReport(), write, {});
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message, "error: report.json: disk full");
  EXPECT_EQ(written_to, folder_.root());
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
