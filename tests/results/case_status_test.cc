#include "harness/results/case_status.h"

#include <cstdint>
#include <set>
#include <string_view>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(CaseStatus, EveryStatusHasOneRow) {
  std::set<CaseStatus> seen;
  for (const StatusRow& row : kStatuses) EXPECT_TRUE(seen.insert(row.status).second);
  for (std::size_t i = 0; i < kStatusCount; ++i) {
    EXPECT_TRUE(seen.contains(static_cast<CaseStatus>(i))) << i;
  }
}

TEST(CaseStatus, EveryRowCountsIntoItsOwnCount) {
  for (const StatusRow& row : kStatuses) {
    StatusCounts tally;
    tally.Add(row.status, 2);
    EXPECT_EQ(tally.*row.count, 2) << row.spelling;
    std::int64_t others = 0;
    for (const StatusRow& other : kStatuses) {
      if (other.status != row.status) others += tally.*other.count;
    }
    EXPECT_EQ(others, 0) << row.spelling;
  }
}

TEST(CaseStatus, SpellingsAndCountNamesAreDistinct) {
  std::set<std::string_view> spellings;
  std::set<std::string_view> count_names;
  for (const StatusRow& row : kStatuses) {
    EXPECT_TRUE(spellings.insert(row.spelling).second) << row.spelling;
    EXPECT_TRUE(count_names.insert(row.count_name).second) << row.count_name;
  }
  EXPECT_EQ(StatusName(CaseStatus::kDisagree), "disagree");
  EXPECT_EQ(StatusName(CaseStatus::kMissing), "missing");
}

TEST(CaseStatus, OnlyWhatTheCaseFilesAskForIsExpected) {
  for (const StatusRow& row : kStatuses) {
    const bool asked = row.status == CaseStatus::kPass || row.status == CaseStatus::kXfail ||
                       row.status == CaseStatus::kSkip;
    EXPECT_EQ(Unexpected(row.status), !asked) << row.spelling;
  }
}

TEST(CaseStatus, DisagreeIsRunsAloneAndTheWorkersFailuresGradesAlone) {
  EXPECT_EQ(RowOf(CaseStatus::kDisagree).given_by, StatusGivenBy::kRun);
  for (const CaseStatus status : {CaseStatus::kTimeout, CaseStatus::kCrash, CaseStatus::kMissing}) {
    EXPECT_EQ(RowOf(status).given_by, StatusGivenBy::kGrade) << StatusName(status);
  }
  EXPECT_EQ(RowOf(CaseStatus::kPass).given_by, StatusGivenBy::kEvery);
}

TEST(CaseStatus, TheWorseStatusIsTheGreater) {
  EXPECT_LT(CaseStatus::kPass, CaseStatus::kFail);
  EXPECT_LT(CaseStatus::kFail, CaseStatus::kError);
}

}  // namespace
}  // namespace shadecheck
