// `shadecheck tradeoff --quick` end to end: real glslang, OSMesa and gnuplot (or none).
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/tradeoff/plot.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

// rmse per "shader/tessellation" from tradeoff.csv.
std::map<std::string, double> Rmse(const std::string& csv) {
  std::map<std::string, double> out;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    if (f.size() == 9) out[f[0] + "/" + f[2]] = std::stod(f[6]);
  }
  return out;
}

TEST(TradeoffCli, QuickRunWritesTheTablesAndThePlot) {
#ifndef SHADECHECK_HAVE_GNUPLOT
  GTEST_SKIP() << "gnuplot was not found when CMake configured (apt-get install gnuplot-nox)";
#endif
  if (!tradeoff::FindGnuplot()) GTEST_SKIP() << "no gnuplot on PATH (apt-get install gnuplot-nox)";
  const TempFolder scratch;
  const fs::path out = scratch.root() / "out";
  const auto run =
      testing::RunShadecheck(scratch.root(), "tradeoff --quick --out " + testing::Quote(out));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out,
              HasSubstr("LP_NUM_THREADS=1, median of 10 renders per point (5 rounds of 2)"));
  EXPECT_THAT(run.err, Not(HasSubstr("warning")));

  const std::string csv = testing::Slurp(out / "tradeoff.csv");
  const auto rmse = Rmse(csv);
  EXPECT_EQ(rmse.size(), 5u * 3u);  // five shading models at three tessellations
  for (const std::string shader : {"gouraud", "point", "phong"}) {
    EXPECT_LT(rmse.at(shader + "/16"), rmse.at(shader + "/1")) << shader;
  }
  // Per-fragment Phong beats per-vertex Gouraud at the same mesh.
  EXPECT_LT(rmse.at("phong/16"), rmse.at("gouraud/16"));

  EXPECT_THAT(testing::Slurp(out / "tradeoff.md"), HasSubstr("| phong | 128² | 16×16 | 512 |"));
  const std::string png = testing::Slurp(out / "tradeoff.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_THAT(testing::Slurp(out / "tradeoff.svg"), HasSubstr("<svg"));
  const std::string index = testing::Slurp(out / "index.md");
  EXPECT_THAT(index, HasSubstr("![RMSE against render time](tradeoff.png)"));
  EXPECT_THAT(index, HasSubstr("| 8-bit framebuffer |"));
  EXPECT_THAT(testing::Slurp(out / "harness_cost.csv"),
              HasSubstr("\"float, every pixel, interval\","));
  EXPECT_THAT(testing::Slurp(out / "ideal.csv"), HasSubstr("\r\npoint-light formula,128,"));
}

TEST(TradeoffCli, WithoutGnuplotTheTablesAreWrittenWithAWarning) {
  const TempFolder scratch;
  const fs::path out = scratch.root() / "out";
  // No gnuplot on this PATH; the command needs no other program.
  const auto run = testing::RunShadecheck(
      scratch.root(), "tradeoff --quick --no-harness-cost --out " + testing::Quote(out),
      "PATH=" + testing::Quote((scratch.root() / "no-programs").string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("warning: gnuplot not found on PATH: the tables will be written "
                                 "without the plot; install it with `apt-get install "
                                 "gnuplot-nox`\n"));
  EXPECT_THAT(run.err, HasSubstr("draw it later with `gnuplot tradeoff.gp` in " + out.string()));
  EXPECT_EQ(Rmse(testing::Slurp(out / "tradeoff.csv")).size(), 5u * 3u);
  EXPECT_TRUE(fs::exists(out / "tradeoff.gp"));
  EXPECT_FALSE(fs::exists(out / "tradeoff.png"));
  EXPECT_THAT(testing::Slurp(out / "index.md"), HasSubstr("No plot: gnuplot was not found."));
}

}  // namespace
}  // namespace shadecheck
