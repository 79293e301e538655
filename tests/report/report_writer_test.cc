#include "harness/report/report_writer.h"

#include <png.h>
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr double kTolerance = 1.0 / 1024.0;
constexpr int kWidth = 2;
constexpr int kHeight = 3;

// A comparison of a kWidth x kHeight image with one pixel over tolerance.
CompareResult FailingComparison() {
  CompareResult comparison;
  comparison.passed = false;
  comparison.compared = 5;
  comparison.excluded = 1;
  comparison.over_tolerance = 1;
  comparison.non_finite = 0;
  comparison.fraction_over = 0.2;
  comparison.max_abs_error = 0.25;
  comparison.max_x = 1;
  comparison.max_y = 2;
  comparison.max_channel = 1;
  comparison.rmse = 0.125;
  comparison.abs_tolerance = kTolerance;
  comparison.error_map = {0.0f, 0.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f, 0.25f};
  return comparison;
}

CompareResult PassingComparison() {
  CompareResult comparison;
  comparison.passed = true;
  comparison.compared = kWidth * kHeight;
  comparison.abs_tolerance = kTolerance;
  comparison.error_map.assign(kWidth * kHeight, 0.0f);
  return comparison;
}

// kWidth x kHeight RGBA, row 0 at the bottom; every pixel's R encodes its row: 0.0, 0.5, 1.0.
std::vector<float> RowCodedImage() {
  std::vector<float> rgba;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      rgba.insert(rgba.end(), {static_cast<float>(y) / 2.0f, 0.25f, 0.0f, 1.0f});
    }
  }
  return rgba;
}

CaseResult PassingCase() {
  CaseResult result;
  result.id = "directional/lit";
  result.shader = "lambert";
  result.path = "cases/directional/lit.toml";
  result.status = CaseStatus::kPass;
  result.comparison = PassingComparison();
  return result;
}

CaseResult FailingCase() {
  CaseResult result;
  result.id = "point/a[x=1]";
  result.shader = "phong";
  result.path = "cases/point/a.toml";
  result.status = CaseStatus::kFail;
  result.comparison = FailingComparison();
  result.width = kWidth;
  result.height = kHeight;
  result.expected = RowCodedImage();
  result.actual = RowCodedImage();
  result.actual[static_cast<std::size_t>((2 * kWidth + 1) * 4 + 1)] = 0.5f;
  return result;
}

CaseResult ErrorCase() {
  CaseResult result;
  result.id = "broken";
  result.shader = "phong";
  result.path = "cases/broken.toml";
  result.status = CaseStatus::kError;
  result.message = "cases/broken.toml:3:1: unknown key 'foo'";
  return result;
}

RunResult SampleRun() {
  RunResult run;
  run.environment = {.backend = "osmesa",
                     .frontend = "spirv",
                     .renderer = "llvmpipe (LLVM 15.0.6, 256 bits)",
                     .gl_version = "4.5 (Core Profile) Mesa 22.3.6",
                     .glslang_version = "11:11.13.0",
                     .spirv_tools_version = "v2022.4"};
  run.cases = {PassingCase(), FailingCase(), ErrorCase()};
  return run;
}

// An empty folder for one test, removed afterwards.
class ReportFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() /
           ("shadecheck_report_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

struct Png {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // top row first

  std::array<std::uint8_t, 4> Pixel(int x, int row_from_top) const {
    const std::size_t i = static_cast<std::size_t>((row_from_top * width + x) * 4);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

Png ReadPng(const fs::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Png png;
  if (png_image_begin_read_from_file(&image, file.c_str()) == 0) {
    ADD_FAILURE() << file << ": " << image.message;
    return png;
  }
  image.format = PNG_FORMAT_RGBA;
  png.width = static_cast<int>(image.width);
  png.height = static_cast<int>(image.height);
  png.rgba.resize(static_cast<std::size_t>(png.width) * static_cast<std::size_t>(png.height) * 4);
  if (png_image_finish_read(&image, nullptr, png.rgba.data(), 0, nullptr) == 0) {
    ADD_FAILURE() << file << ": " << image.message;
  }
  return png;
}

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using Rgba = std::array<std::uint8_t, 4>;

TEST(ReportJsonTest, SummaryCountsStatuses) {
  const nlohmann::ordered_json report = ReportJson(SampleRun());
  EXPECT_EQ(report["schema_version"], 3);
  EXPECT_EQ(report["summary"]["passed"], 1);
  EXPECT_EQ(report["summary"]["failed"], 1);
  EXPECT_EQ(report["summary"]["errors"], 1);
  EXPECT_EQ(report["summary"]["total"], 3);
}

TEST(ReportJsonTest, RecordsEnvironment) {
  const nlohmann::ordered_json environment = ReportJson(SampleRun())["environment"];
  EXPECT_EQ(environment["renderer"], "llvmpipe (LLVM 15.0.6, 256 bits)");
  EXPECT_EQ(environment["gl_version"], "4.5 (Core Profile) Mesa 22.3.6");
  EXPECT_EQ(environment["glslang_version"], "11:11.13.0");
  EXPECT_EQ(environment["spirv_tools_version"], "v2022.4");
}

TEST(ReportJsonTest, CasesKeepRunOrder) {
  const nlohmann::ordered_json cases = ReportJson(SampleRun())["cases"];
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[0]["id"], "directional/lit");
  EXPECT_EQ(cases[1]["id"], "point/a[x=1]");
  EXPECT_EQ(cases[2]["id"], "broken");
}

TEST(ReportJsonTest, FailingCaseHasMetricsAndImages) {
  const nlohmann::ordered_json failing = ReportJson(SampleRun())["cases"][1];
  EXPECT_EQ(failing["shader"], "phong");
  EXPECT_EQ(failing["path"], "cases/point/a.toml");
  EXPECT_EQ(failing["status"], "fail");
  EXPECT_FALSE(failing.contains("message"));
  const nlohmann::ordered_json& metrics = failing["metrics"];
  EXPECT_EQ(metrics["compared"], 5);
  EXPECT_EQ(metrics["excluded"], 1);
  EXPECT_EQ(metrics["over_tolerance"], 1);
  EXPECT_EQ(metrics["non_finite"], 0);
  EXPECT_EQ(metrics["fraction_over"], 0.2);
  EXPECT_EQ(metrics["max_abs_error"], 0.25);
  EXPECT_EQ(metrics["max_pixel"], nlohmann::ordered_json::array({1, 2}));
  EXPECT_EQ(metrics["max_channel"], "g");
  EXPECT_EQ(metrics["rmse"], 0.125);
  EXPECT_EQ(metrics["tolerance"], kTolerance);
  EXPECT_EQ(failing["images"]["expected"], "images/point_a_x_1_.expected.png");
  EXPECT_EQ(failing["images"]["actual"], "images/point_a_x_1_.actual.png");
  EXPECT_EQ(failing["images"]["heatmap"], "images/point_a_x_1_.heatmap.png");
}

TEST(ReportJsonTest, PassingCaseHasMetricsAndNoImages) {
  const nlohmann::ordered_json passing = ReportJson(SampleRun())["cases"][0];
  EXPECT_EQ(passing["status"], "pass");
  EXPECT_TRUE(passing.contains("metrics"));
  EXPECT_EQ(passing["metrics"]["max_pixel"], nullptr);
  EXPECT_EQ(passing["metrics"]["max_channel"], nullptr);
  EXPECT_FALSE(passing.contains("images"));
  EXPECT_FALSE(passing.contains("message"));
}

TEST(ReportJsonTest, ErrorCaseHasMessageAndNoMetrics) {
  const nlohmann::ordered_json error = ReportJson(SampleRun())["cases"][2];
  EXPECT_EQ(error["status"], "error");
  EXPECT_EQ(error["message"], "cases/broken.toml:3:1: unknown key 'foo'");
  EXPECT_FALSE(error.contains("metrics"));
  EXPECT_FALSE(error.contains("images"));
}

TEST(ReportJsonTest, InfiniteErrorIsNull) {
  RunResult run;
  run.cases = {FailingCase()};
  run.cases[0].comparison->max_abs_error = std::numeric_limits<double>::infinity();
  run.cases[0].comparison->non_finite = 1;
  const nlohmann::ordered_json metrics = ReportJson(run)["cases"][0]["metrics"];
  EXPECT_EQ(metrics["max_abs_error"], nullptr);
  EXPECT_EQ(metrics["non_finite"], 1);
}

TEST(ReportJsonTest, KeysInDocumentedOrder) {
  RunResult run = SampleRun();
  run.cases = {PassingCase(), ErrorCase()};
  const std::string expected =
      R"j({"schema_version":3,)j"
      R"j("environment":{"backend":"osmesa","frontend":"spirv",)j"
      R"j("renderer":"llvmpipe (LLVM 15.0.6, 256 bits)",)j"
      R"j("gl_version":"4.5 (Core Profile) Mesa 22.3.6","glslang_version":"11:11.13.0",)j"
      R"j("spirv_tools_version":"v2022.4"},)j"
      R"j("summary":{"passed":1,"failed":0,"xfail":0,"disagree":0,"errors":1,"skipped":0,"total":2},)j"
      R"j("cases":[)j"
      R"j({"id":"directional/lit","submission":"","shader":"lambert","path":"cases/directional/lit.toml",)j"
      R"j("status":"pass","metrics":{"compared":6,"excluded":0,"over_tolerance":0,)j"
      R"j("non_finite":0,"fraction_over":0.0,"max_abs_error":0.0,"max_pixel":null,)j"
      R"j("max_channel":null,"rmse":0.0,"tolerance":0.0009765625,"depth_ties":0}},)j"
      R"j({"id":"broken","submission":"","shader":"phong","path":"cases/broken.toml","status":"error",)j"
      R"j("message":"cases/broken.toml:3:1: unknown key 'foo'"}]})j";
  EXPECT_EQ(ReportJson(run).dump(), expected);
}

TEST(ReportJsonTest, CollidingStemsGetSuffixes) {
  RunResult run;
  run.cases = {FailingCase(), FailingCase()};
  run.cases[1].id = "point/a[x_1]";  // the same stem as "point/a[x=1]"
  const nlohmann::ordered_json cases = ReportJson(run)["cases"];
  EXPECT_EQ(cases[0]["images"]["heatmap"], "images/point_a_x_1_.heatmap.png");
  EXPECT_EQ(cases[1]["images"]["heatmap"], "images/point_a_x_1_-2.heatmap.png");
}

TEST(ToReportCaseTest, FreesThePixelDataAndKeepsTheRest) {
  CaseResult result;
  result.id = "point/near";
  result.status = CaseStatus::kFail;
  result.width = 2;
  result.height = 1;
  result.expected.assign(8, 0.5f);
  result.actual.assign(8, 0.25f);
  result.comparison = CompareResult{};
  result.comparison->error_map.assign(2, 0.25f);
  result.comparison->max_abs_error = 0.25;
  const ReportCase reported = ToReportCase(result, CaseImages{"e.png", "a.png", "h.png"});
  EXPECT_EQ(reported.result.width, 0);
  EXPECT_EQ(reported.result.expected.capacity(), 0u);  // freed, not only emptied
  EXPECT_EQ(reported.result.actual.capacity(), 0u);
  EXPECT_EQ(reported.result.comparison->error_map.capacity(), 0u);
  EXPECT_EQ(reported.result.comparison->max_abs_error, 0.25);
  EXPECT_EQ(reported.images.heatmap, "h.png");
}

TEST(ImageStemTest, KeepsAllowedCharacters) { EXPECT_EQ(ImageStem("Spot-1.v2_b"), "Spot-1.v2_b"); }

TEST(ImageStemTest, ReplacesOtherCharacters) {
  EXPECT_EQ(ImageStem("directional/a[x=1]"), "directional_a_x_1_");
  EXPECT_EQ(ImageStem("a b\\c:d"), "a_b_c_d");
}

TEST(ImageStemTest, EmptyIdGivesUnderscore) { EXPECT_EQ(ImageStem(""), "_"); }

TEST(HeatmapColorTest, ZeroIsBlack) {
  EXPECT_EQ(HeatmapColor(0.0f, kTolerance), (Rgba{0, 0, 0, 255}));
}

TEST(HeatmapColorTest, AtToleranceIsBlue) {
  EXPECT_EQ(HeatmapColor(static_cast<float>(kTolerance), kTolerance), (Rgba{0, 0, 255, 255}));
}

TEST(HeatmapColorTest, JustOverToleranceIsRed) {
  const float just_over = static_cast<float>(kTolerance) * 1.001f;
  EXPECT_EQ(HeatmapColor(just_over, kTolerance), (Rgba{255, 0, 0, 255}));
}

TEST(HeatmapColorTest, BrightensWithError) {
  // Log-scaled over [tolerance, 1]: 2^-5 is half way between 2^-10 and 2^0, i.e. yellow.
  EXPECT_EQ(HeatmapColor(1.0f / 32.0f, kTolerance), (Rgba{255, 255, 0, 255}));
  EXPECT_EQ(HeatmapColor(1.0f, kTolerance), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(HeatmapColor(std::numeric_limits<float>::infinity(), kTolerance),
            (Rgba{255, 255, 255, 255}));
}

TEST(HeatmapColorTest, ExcludedIsGrey) {
  EXPECT_EQ(HeatmapColor(std::numeric_limits<float>::quiet_NaN(), kTolerance),
            (Rgba{128, 128, 128, 255}));
}

TEST_F(ReportFolderTest, WritePngFlipsRowsAndRounds) {
  ASSERT_TRUE(fs::create_directories(dir_));
  const fs::path file = dir_ / "image.png";
  std::vector<float> rgba = RowCodedImage();
  rgba[0] = -0.5f;  // pixel (0, 0), bottom-left: clamped to 0
  rgba[4] = 2.0f;   // pixel (1, 0): clamped to 1
  ASSERT_TRUE(WritePng(file, kWidth, kHeight, rgba));
  const Png png = ReadPng(file);
  ASSERT_EQ(png.width, kWidth);
  ASSERT_EQ(png.height, kHeight);
  EXPECT_EQ(png.Pixel(0, 0), (Rgba{255, 64, 0, 255}));  // input row 2: R 1.0, G 0.25 -> 63.75
  EXPECT_EQ(png.Pixel(1, 1), (Rgba{128, 64, 0, 255}));  // input row 1: R 0.5 -> 127.5
  EXPECT_EQ(png.Pixel(0, 2), (Rgba{0, 64, 0, 255}));
  EXPECT_EQ(png.Pixel(1, 2), (Rgba{255, 64, 0, 255}));
}

TEST_F(ReportFolderTest, WritePngRejectsWrongSize) {
  ASSERT_TRUE(fs::create_directories(dir_));
  const fs::path file = dir_ / "image.png";
  const auto written = WritePng(file, kWidth, kHeight, std::vector<float>(4, 0.0f));
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message, file.string() + ": image data has 4 values, not 24 for 2x3");
  EXPECT_FALSE(fs::exists(file));
}

TEST_F(ReportFolderTest, WritesReportJson) {
  const RunResult run = SampleRun();
  ASSERT_TRUE(WriteReport(run, dir_));
  const std::string text = ReadText(dir_ / "report.json");
  EXPECT_EQ(nlohmann::ordered_json::parse(text), ReportJson(run));
  EXPECT_EQ(text.back(), '\n');
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
}

TEST_F(ReportFolderTest, WritesThreeImagesForFailingCase) {
  RunResult run = SampleRun();
  run.cases = {FailingCase()};
  ASSERT_TRUE(WriteReport(run, dir_));
  const fs::path images = dir_ / "images";
  const Png expected = ReadPng(images / "point_a_x_1_.expected.png");
  ASSERT_EQ(expected.width, kWidth);
  ASSERT_EQ(expected.height, kHeight);
  EXPECT_EQ(expected.Pixel(1, 0), (Rgba{255, 64, 0, 255}));  // top row is input row 2
  EXPECT_EQ(expected.Pixel(1, 2), (Rgba{0, 64, 0, 255}));

  const Png actual = ReadPng(images / "point_a_x_1_.actual.png");
  ASSERT_EQ(actual.width, kWidth);
  ASSERT_EQ(actual.height, kHeight);
  EXPECT_EQ(actual.Pixel(1, 0), (Rgba{255, 128, 0, 255}));  // the differing pixel (1, 2)

  const Png heatmap = ReadPng(images / "point_a_x_1_.heatmap.png");
  ASSERT_EQ(heatmap.width, kWidth);
  ASSERT_EQ(heatmap.height, kHeight);
  EXPECT_EQ(heatmap.Pixel(1, 0), HeatmapColor(0.25f, kTolerance));  // over tolerance
  EXPECT_EQ(heatmap.Pixel(0, 0), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(heatmap.Pixel(0, 1), (Rgba{128, 128, 128, 255}));  // excluded pixel (0, 1)
}

TEST_F(ReportFolderTest, WritesNoImagesForPassingCase) {
  // The runner drops a passing case's images unless asked to keep them.
  RunResult run = SampleRun();
  run.cases = {PassingCase()};
  ASSERT_TRUE(WriteReport(run, dir_));
  EXPECT_TRUE(fs::is_directory(dir_ / "images"));
  EXPECT_TRUE(fs::is_empty(dir_ / "images"));
}

TEST_F(ReportFolderTest, WritesImagesOfPassingCaseThatKeptThem) {
  // `run --all-images`: the runner keeps every case's images, and the report writes them.
  RunResult run = SampleRun();
  run.cases = {PassingCase()};
  run.cases[0].width = kWidth;
  run.cases[0].height = kHeight;
  run.cases[0].expected = RowCodedImage();
  run.cases[0].actual = RowCodedImage();
  ASSERT_TRUE(WriteReport(run, dir_));
  const auto json = ReportJson(run);
  ASSERT_TRUE(json["cases"][0].contains("images"));
  EXPECT_TRUE(fs::exists(dir_ / json["cases"][0]["images"]["expected"].get<std::string>()));
  EXPECT_TRUE(fs::exists(dir_ / json["cases"][0]["images"]["actual"].get<std::string>()));
}

TEST_F(ReportFolderTest, UnwritablePathIsError) {
  ASSERT_TRUE(fs::create_directories(dir_));
  const fs::path file = dir_ / "regular_file";
  std::ofstream(file) << "not a folder";
  const fs::path report = file / "report";
  const auto written = WriteReport(SampleRun(), report);
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message, report.string() + ": cannot create folder: " +
                                         std::generic_category().message(ENOTDIR));
}

}  // namespace
}  // namespace shadecheck
