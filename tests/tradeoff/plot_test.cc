#include "harness/tradeoff/plot.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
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

SweepRow Row(const std::string& shader, int size, int tessellation, double rmse) {
  SweepRow row;
  row.shader = shader;
  row.size = size;
  row.tessellation = tessellation;
  row.render_seconds = 0.0015;
  row.error.rmse = rmse;
  return row;
}

// Sets PATH for one test and puts the old value back.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& path) {
    if (const char* old = std::getenv("PATH")) old_ = old;
    ::setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() {
    if (old_) {
      ::setenv("PATH", old_->c_str(), 1);
    } else {
      ::unsetenv("PATH");
    }
  }
  ScopedPath(const ScopedPath&) = delete;
  ScopedPath& operator=(const ScopedPath&) = delete;

 private:
  std::optional<std::string> old_;
};

TEST(Plot, SizesAreAscending) {
  EXPECT_EQ(
      PlotSizes({Row("phong", 512, 1, 0.1), Row("phong", 128, 1, 0.1), Row("flat", 512, 2, 0.1)}),
      (std::vector<int>{128, 512}));
}

TEST(Plot, DataHasOneBlockPerSizeAndShaderInOrder) {
  const std::string data =
      PlotData({Row("point", 256, 1, 0.1), Row("phong", 256, 1, 0.2), Row("phong", 512, 4, 0.3)},
               {"phong", "point"});
  EXPECT_EQ(data,
            "# phong at 256x256: render_ms rmse tessellation\n1.5 0.2 1\n\n\n"
            "# point at 256x256: render_ms rmse tessellation\n1.5 0.1 1\n\n\n"
            "# phong at 512x512: render_ms rmse tessellation\n1.5 0.3 4\n\n\n"
            "# point at 512x512: render_ms rmse tessellation\n\n\n");
}

TEST(Plot, ScriptDrawsOnePanelPerSizeWithLogAxesAndPowersOfTen) {
  const std::string script =
      PlotScript("d.dat", {Row("flat", 128, 1, 0.2), Row("flat", 256, 1, 0.003)}, {"flat"}, {},
                 "p.png", "p.svg");
  EXPECT_THAT(script, HasSubstr("set logscale xy\n"));
  EXPECT_THAT(script, HasSubstr("set format y '10^{%L}'\nset ytics 10\n"));
  EXPECT_THAT(script, HasSubstr("set multiplot layout 1,2 "));
  EXPECT_THAT(script, HasSubstr("set title '128×128 pixels'\nset xrange ["));
  EXPECT_THAT(script, HasSubstr("set title '256×256 pixels'\n"));
  // Every panel on the same decades: 0.003 ... 0.2 lies in [1e-3, 1].
  EXPECT_THAT(script, HasSubstr("set yrange [0.001:1]\n"));
  EXPECT_THAT(script, HasSubstr("set output 'p.png'"));
  EXPECT_THAT(script, HasSubstr("set terminal svg"));
}

TEST(Plot, EachShaderIsALineWithItsPointsLabelledByTessellation) {
  const std::string script =
      PlotScript("d.dat", {Row("flat", 256, 1, 0.2), Row("point_vertex", 256, 1, 0.1)},
                 {"flat", "point_vertex"}, {}, "p.png", "p.svg");
  EXPECT_THAT(script, HasSubstr("'d.dat' index 0 using 1:2 with linespoints lt 1 lw 2 pt 7 ps 0.8 "
                                "title 'flat' noenhanced"));
  EXPECT_THAT(script, HasSubstr("'d.dat' index 1 using 1:2 with linespoints lt 2 lw 2 pt 7 ps 0.8 "
                                "title 'point_vertex' noenhanced"));
  EXPECT_THAT(script, HasSubstr("'d.dat' index 1 using 1:2:(sprintf('%d', $3)) with labels tc lt "
                                "2"));
}

TEST(Plot, EachIdealIsMarkedAtItsRayCastTimeInItsSizesPanel) {
  const std::string script = PlotScript(
      "d.dat", {Row("phong", 128, 1, 0.2), Row("phong", 256, 1, 0.1)}, {"phong"},
      {{"SuperBible formula", 128, 0.004}, {"SuperBible formula", 256, 0.016}}, "p.png", "p.svg");
  // A vertical line across the y range [0.1, 1] at each ray-cast time.
  EXPECT_THAT(script, HasSubstr("$ideal0 << EOD\n4 0.1\n4 1\nEOD\n"));
  EXPECT_THAT(script, HasSubstr("$ideal1 << EOD\n16 0.1\n16 1\nEOD\n"));
  const std::size_t second = script.find("set title '256×256 pixels'");
  ASSERT_NE(second, std::string::npos);
  const std::string first_panel = script.substr(0, second);
  const std::string second_panel = script.substr(second, script.find("unset multiplot") - second);
  EXPECT_THAT(first_panel, HasSubstr("$ideal0 using 1:2 with lines dashtype 2 lw 1.5 lc rgb "
                                     "'#404040' title 'ideal, SuperBible formula: 4 ms'"));
  EXPECT_THAT(first_panel, Not(HasSubstr("$ideal1 using")));
  EXPECT_THAT(second_panel, HasSubstr("$ideal1 using 1:2 with lines dashtype 2 lw 1.5 lc rgb "
                                      "'#404040' title 'ideal, SuperBible formula: 16 ms'"));
  EXPECT_THAT(second_panel, Not(HasSubstr("$ideal0 using")));
}

TEST(Plot, GnuplotIsFoundOnPathOrNotAtAll) {
  const TempFolder folder;
  const fs::path fake = folder.root() / "gnuplot";
  std::ofstream(fake) << "#!/bin/sh\n";
  fs::permissions(fake, fs::perms::owner_all);
  {
    const ScopedPath path("/nonexistent:" + folder.root().string());
    EXPECT_EQ(FindGnuplot(), fake);
  }
  const ScopedPath path((folder.root() / "empty").string());
  EXPECT_EQ(FindGnuplot(), std::nullopt);
}

TEST(Plot, GnuplotDrawsThePngAndSvg) {
#ifndef SHADECHECK_HAVE_GNUPLOT
  GTEST_SKIP() << "gnuplot was not found when CMake configured (apt-get install gnuplot-nox)";
#endif
  const auto gnuplot = FindGnuplot();
  if (!gnuplot) GTEST_SKIP() << "no gnuplot on PATH (apt-get install gnuplot-nox)";
  const TempFolder folder;
  const std::vector<SweepRow> rows = {Row("point_vertex", 128, 1, 0.2),
                                      Row("point_vertex", 128, 4, 0.02),
                                      Row("point_vertex", 256, 1, 0.2)};
  std::ofstream(folder.root() / "d.dat") << PlotData(rows, {"point_vertex"});
  std::ofstream(folder.root() / "d.gp") << PlotScript(
      "d.dat", rows, {"point_vertex"}, {{"point-light formula", 128, 0.003}}, "p.png", "p.svg");
  const auto drawn = RunGnuplot(*gnuplot, folder.root(), "d.gp");
  ASSERT_TRUE(drawn) << drawn.error().message;
  EXPECT_GT(fs::file_size(folder.root() / "p.png"), 0u);
  EXPECT_GT(fs::file_size(folder.root() / "p.svg"), 0u);
  EXPECT_FALSE(fs::exists(folder.root() / "gnuplot.log"));
}

TEST(Plot, AFailingGnuplotIsAnErrorNamingTheScript) {
  const TempFolder folder;
  const fs::path fake = folder.root() / "gnuplot";
  std::ofstream(fake) << "#!/bin/sh\necho \"line 3: undefined variable\" >&2\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  const auto drawn = RunGnuplot(fake, folder.root(), "d.gp");
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message, (folder.root() / "d.gp").string() +
                                       ": gnuplot failed (exit 1): line 3: undefined variable\n");
}

}  // namespace
}  // namespace shadecheck::tradeoff
