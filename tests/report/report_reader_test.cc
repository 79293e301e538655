#include "harness/report/report_reader.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "harness/report/report_writer.h"
#include "tests/support/sample_report.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using testing::SampleReport;

std::string Slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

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

TEST(ReportReaderTest, SchemaTwosLectureFormulaIsReadAsTheFormulaAsWritten) {
  const TempFolder scratch;
  const auto file = scratch.Write(
      "report.json",
      R"({"schema_version": 2, "environment": {"backend": "", "renderer": "", "gl_version": "",)"
      R"( "glslang_version": "", "spirv_tools_version": ""}, "cases": [)"
      R"({"id": "a", "shader": "s", "path": "a.toml", "status": "pass", "matched": "lecture"},)"
      R"({"id": "b", "shader": "s", "path": "b.toml", "status": "pass", "matched": "fixed"}]})");
  const auto read = ReadReport(file);
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->cases.size(), 2u);
  EXPECT_EQ(read->cases[0].result.grade.matched, "as_written");
  EXPECT_EQ(read->cases[1].result.grade.matched, "fixed");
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
            file.string() + ": schema_version 99 is not one this build reads (1 to 3)");
}

TEST(ReportReaderTest, NotJsonIsError) {
  const TempFolder scratch;
  const auto file = scratch.Write("report.json", "{oops");
  const auto read = ReadReport(file);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message.rfind(file.string() + ":1:2: not JSON: ", 0), 0u)
      << read.error().message;
}

TEST(ReportReaderTest, ANumberBeyondADoubleIsAnErrorAtItsLineAndColumn) {
  const TempFolder scratch;
  const auto file = scratch.Write("report.json", "{\n  \"schema_version\": 2,\n  \"x\": -1e999\n}");
  const auto read = ReadReport(file);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message,
            file.string() + ":3:8: the number -1e999 is beyond the range of a double");
}

TEST(ReportReaderTest, AnIntegerBeyondItsFieldsRangeIsAnError) {
  const TempFolder scratch;
  Report report = SampleReport();
  report.shard = ShardInfo{1, 3, 14};
  ASSERT_TRUE(WriteReportFiles(report, scratch.root()));
  const auto file = scratch.root() / "report.json";
  auto json = nlohmann::json::parse(Slurp(file));
  json["shard"]["index"] = 4294967297;  // 2^32 + 1: 1 again, were it cast to int
  scratch.Write("report.json", json.dump());
  const auto read = ReadReport(file);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message,
            file.string() + ": 'index' is 4294967297, outside 0 to 2147483647");
}

TEST(ReportReaderTest, AnImagePathLeadingOutOfTheReportsFolderIsAnError) {
  const TempFolder scratch;
  Report report = SampleReport();
  report.cases[0].images.heatmap = "../elsewhere.png";
  ASSERT_TRUE(WriteReportFiles(report, scratch.root()));
  const auto read = ReadReport(scratch.root());
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message, (scratch.root() / "report.json").string() +
                                      ": cases[0]: images.heatmap: '../elsewhere.png' leads "
                                      "outside the folder " +
                                      scratch.root().string());
}

TEST(ReportReaderTest, AFifoIsRefusedWithoutBlocking) {
  const TempFolder scratch;
  const auto fifo = scratch.root() / "report.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto read = ReadReport(fifo);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message,
            fifo.string() + ": the report is a FIFO (named pipe), not a regular file");
}

}  // namespace
}  // namespace shadecheck
