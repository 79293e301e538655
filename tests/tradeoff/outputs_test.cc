#include "harness/tradeoff/outputs.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck::tradeoff {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

SweepRow Row(const std::string& shader, int size, int tessellation, double rmse) {
  SweepRow row;
  row.shader = shader;
  row.size = size;
  row.tessellation = tessellation;
  row.triangles = 2 * tessellation * tessellation;
  row.render_seconds = 0.0015;
  row.error.rmse = rmse;
  row.error.max_abs = 2 * rmse;
  row.error.psnr = 40.0;
  row.error.fraction_over = 0.25;
  return row;
}

TEST(Outputs, CsvHasAHeaderAndOneRecordPerRow) {
  EXPECT_EQ(SweepCsv({Row("phong", 128, 4, 0.01)}),
            "shader,size,tessellation,triangles,render_ms,max_abs,rmse,psnr_db,fraction_over\r\n"
            "phong,128,4,32,1.5,0.02,0.01,40,0.25\r\n");
}

TEST(Outputs, CostCsvQuotesCommasAndDoublesQuotes) {
  const VariantCost cost{"float, \"every\" pixel", 2.0, 10.0, 4, 0, {}, 8, 1, {}};
  EXPECT_EQ(CostCsv({cost}),
            "variant,suite_s,mutate_s,cases,cases_wrong,scored,missed\r\n"
            "\"float, \"\"every\"\" pixel\",2,10,4,0,8,1\r\n");
}

TEST(Outputs, ConclusionsAreAtTheSizeWithTheMostTessellations) {
  EXPECT_EQ(ConclusionSize(
                {Row("phong", 128, 1, 0.1), Row("phong", 512, 1, 0.1), Row("phong", 512, 2, 0.1)}),
            512);
  EXPECT_EQ(ConclusionSize(
                {Row("phong", 128, 1, 0.1), Row("phong", 128, 2, 0.1), Row("phong", 256, 1, 0.1)}),
            256);
}

TEST(Outputs, IdealCsvGivesEachFormulasRayCastTime) {
  EXPECT_EQ(IdealCsv({{"point-light formula", 128, 0.0025}, {"SuperBible formula", 128, 0.002}}),
            "formula,size,ray_cast_ms\r\npoint-light formula,128,2.5\r\n"
            "SuperBible formula,128,2\r\n");
}

TEST(Outputs, WithoutGnuplotTheTablesAreWrittenAndAStalePlotRemoved) {
  const TempFolder folder;
  const fs::path dir = folder.root() / "out";
  fs::create_directories(dir);
  std::ofstream(dir / "tradeoff.png") << "an older run's plot";
  SweepResult sweep;
  sweep.rows = {Row("phong", 128, 1, 0.04), Row("phong", 128, 4, 0.004)};
  sweep.ideals = {{"SuperBible formula", 128, 0.002}};
  const RunNotes notes{"build/shadecheck tradeoff --quick", 1, 5, 2, "llvmpipe", "4.5"};
  const auto plot = WriteOutputs(dir, sweep, {"phong"}, {}, notes, std::nullopt);
  ASSERT_TRUE(plot) << plot.error().message;
  EXPECT_EQ(*plot, Plot::kNoGnuplot);
  for (const char* name : {"tradeoff.csv", "tradeoff.md", "ideal.csv", "harness_cost.csv",
                           "tradeoff.dat", "tradeoff.gp", "index.md"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "tradeoff.png"));
  const std::string index = Slurp(dir / "index.md");
  EXPECT_THAT(index, HasSubstr("No plot: gnuplot was not found. Install it (`apt-get install "
                               "gnuplot-nox`) and run `gnuplot tradeoff.gp` in this folder"));
  EXPECT_THAT(index, HasSubstr("Times are the CPU time of one render, the median of 10 per "
                               "point (5 rounds over the whole grid, 2 timed renders per point "
                               "in each after 3 untimed)"));
  EXPECT_THAT(index, Not(HasSubstr("![")));
}

TEST(Outputs, ConclusionsNameTheCoarsestMeshThatMatchesPhong) {
  std::vector<SweepRow> rows = {Row("phong", 256, 1, 0.04),    Row("gouraud", 256, 1, 0.2),
                                Row("gouraud", 256, 4, 0.05),  Row("gouraud", 256, 8, 0.03),
                                Row("gouraud", 256, 16, 0.01), Row("flat", 256, 16, 0.1)};
  rows[3].render_seconds = 0.003;  // gouraud 8x8: twice phong's 1.5 ms
  EXPECT_EQ(Conclusions(rows),
            "- Phong with 1×1 quads at 256²: RMSE 0.04 in 1.5 ms.\n"
            "  - gouraud needs 8×8 quads (RMSE 0.03), at 2.00× Phong's time.\n"
            "  - flat does not reach it with up to 16×16 quads.\n");
}

TEST(Outputs, CostTableGivesTimesRelativeToTheFirst) {
  VariantCost full{"float", 2.0, 10.0, 4, 0, {}, 8, 0, {}};
  VariantCost probes{"probes", 1.0, 5.0, 4, 1, {"a/b"}, 8, 3, {}};
  const std::string table = CostTable({full, probes});
  EXPECT_THAT(table, HasSubstr("| probes | 1 | 0.50 | 5 | 0.50 | 1 of 4 | 3 of 8 |"));
  EXPECT_THAT(table, HasSubstr("\nCases wrong with probes: `a/b`\n"));
}

}  // namespace
}  // namespace shadecheck::tradeoff
