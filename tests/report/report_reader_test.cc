#include "harness/report/report_reader.h"

#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "harness/report/report_writer.h"
#include "tests/support/sample_report.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using testing::SampleReport;

TEST(ReportReaderTest, ReadsBackWhatWasWritten) {
  const TempFolder scratch;
  Report report = SampleReport();
  report.shard = ShardInfo{1, 3, 14};
  report.cases[0].result.submission = "students/zoe";
  report.cases[1].result.comparison->max_abs_error = std::numeric_limits<double>::infinity();
  report.cases[1].result.comparison->worst.lo = -std::numeric_limits<double>::infinity();
  ASSERT_TRUE(WriteReportFiles(report, scratch.root()));
  const auto read = ReadReport(scratch.root());
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->shard, report.shard);
  EXPECT_EQ(ReportJson(*read), ReportJson(report));
}

TEST(ReportReaderTest, ReadsBackPointsAndWhetherItIsAGradeReport) {
  const TempFolder scratch;
  Report report = SampleReport();
  report.cases[2].points = 10.0 / 3.0;
  ASSERT_TRUE(WriteReportFiles(report, scratch.root()));
  const auto plain = ReadReport(scratch.root());
  ASSERT_TRUE(plain) << plain.error().message;
  EXPECT_FALSE(plain->graded);
  EXPECT_EQ(plain->cases[2].points, 10.0 / 3.0);  // exactly: the shortest round-tripping digits
  EXPECT_EQ(plain->cases[1].points, std::nullopt);
  scratch.Write("graded/report.json",
                R"({"schema_version": 2, "environment": {"backend": "", "renderer": "", )"
                R"("gl_version": "", "glslang_version": "", "spirv_tools_version": ""}, )"
                R"("cases": [], "grades": []})");
  const auto graded = ReadReport(scratch.root() / "graded");
  ASSERT_TRUE(graded) << graded.error().message;
  EXPECT_TRUE(graded->graded);
}

TEST(ReportReaderTest, MissingKeyNamesFileAndCase) {
  const TempFolder scratch;
  const auto file = scratch.Write(
      "report.json",
      R"({"schema_version": 2, "environment": {"backend": "", "renderer": "", "gl_version": "",)"
      R"( "glslang_version": "", "spirv_tools_version": ""}, "cases": [{"id": "a"}]})");
  const auto read = ReadReport(file);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message, file.string() + ": cases[0]: missing 'shader'");
}

TEST(ReportReaderTest, UnknownSchemaIsError) {
  const TempFolder scratch;
  const auto file = scratch.Write("report.json", R"({"schema_version": 99})");
  const auto read = ReadReport(file);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message,
            file.string() + ": schema_version 99 is not one this build reads (1 to 2)");
}

TEST(ReportReaderTest, NotJsonIsError) {
  const TempFolder scratch;
  const auto file = scratch.Write("report.json", "{oops");
  const auto read = ReadReport(file);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message.rfind(file.string() + ": not JSON: ", 0), 0u);
}

}  // namespace
}  // namespace shadecheck
