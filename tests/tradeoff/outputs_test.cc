#include "harness/tradeoff/outputs.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace shadecheck::tradeoff {
namespace {

using ::testing::HasSubstr;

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

TEST(Outputs, CsvHasAHeaderAndOneLinePerRow) {
  EXPECT_EQ(SweepCsv({Row("phong", 128, 4, 0.01)}),
            "shader,size,tessellation,triangles,render_ms,max_abs,rmse,psnr_db,fraction_over\n"
            "phong,128,4,32,1.5,0.02,0.01,40,0.25\n");
}

TEST(Outputs, PlotShowsTheSizeWithTheMostTessellations) {
  EXPECT_EQ(
      PlotSize({Row("phong", 128, 1, 0.1), Row("phong", 512, 1, 0.1), Row("phong", 512, 2, 0.1)}),
      512);
  EXPECT_EQ(
      PlotSize({Row("phong", 128, 1, 0.1), Row("phong", 128, 2, 0.1), Row("phong", 256, 1, 0.1)}),
      256);
}

TEST(Outputs, PlotDataHasOneBlockPerShaderInOrder) {
  const std::string data =
      PlotData({Row("point", 256, 1, 0.1), Row("phong", 256, 1, 0.2), Row("phong", 512, 1, 0.3)},
               {"phong", "point"});
  EXPECT_EQ(data,
            "# phong at 256x256: render_ms rmse tessellation\n1.5 0.2 1\n\n\n"
            "# point at 256x256: render_ms rmse tessellation\n1.5 0.1 1\n\n\n");
}

TEST(Outputs, ScriptDrawsLogAxesAndOneLinePerShader) {
  const std::string script = PlotScript("d.dat", {"flat", "phong"}, 256, "p.png", "p.svg");
  EXPECT_THAT(script, HasSubstr("set logscale xy\n"));
  EXPECT_THAT(script,
              HasSubstr("'d.dat' index 0 using 1:2 with linespoints lw 2 pt 7 title 'flat'"));
  EXPECT_THAT(script,
              HasSubstr("'d.dat' index 1 using 1:2 with linespoints lw 2 pt 7 title 'phong'"));
  EXPECT_THAT(script, HasSubstr("set output 'p.png'"));
  EXPECT_THAT(script, HasSubstr("set terminal svg"));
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
