// `shadecheck dump` probes the bands `run` judges by: for cases whose effects shape the image,
// each probe's value is the runner's at that pixel, its band there is narrow, and every pixel
// it skipped on its way from the grid point has a band too wide or undecided (Runner::Explain).
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/runner/runner.h"
#include "tests/support/cli_runner.h"
#include "tests/support/gl_session.h"
#include "tests/support/project_suite.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

// dump's limit on a probe's band (kMaxProbeBand in harness/cli/dump_command.cc).
constexpr float kMaxProbeBand = 1.0f / 1024.0f;
// Probes per case: dump lays them on a kGrid x kGrid grid.
constexpr int kGrid = 2;
constexpr int kProbes = kGrid * kGrid;

// Whether dump may take the pixel `explanation` describes as a probe.
bool Narrow(const PixelExplanation& explanation) {
  if (!explanation.band || explanation.coverage == reference::Coverage::kUncertain) return false;
  const reference::PixelBand& band = *explanation.band;
  if (band.undefined || band.ambiguous || band.may_be_nan) return false;
  for (std::size_t c = 0; c < 4; ++c) {
    if (band.hi[c] - band.lo[c] > kMaxProbeBand) return false;
  }
  return true;
}

// Runs `dump` on case `id` of `suite` (its cases read from `cases`, empty: the project's; stderr
// through `scratch`) and expects its probes to be where and what `run`'s bands make them.
void ExpectProbesFromRunsBands(const TempFolder& scratch, const Suite& suite, const std::string& id,
                               const std::string& cases = "") {
  std::string args = "dump " + testing::Quote(id) + " --probes " + std::to_string(kProbes);
  if (!cases.empty()) args += " --cases " + testing::Quote(cases);
  const testing::Outcome o = testing::RunShadecheck(scratch.root(), args);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto dumped = nlohmann::json::parse(o.out);
  ASSERT_EQ(dumped["unsupported"], "");

  const auto spec = std::find_if(suite.cases.begin(), suite.cases.end(),
                                 [&id](const CaseSpec& c) { return c.id == id; });
  ASSERT_NE(spec, suite.cases.end());
  const int width = spec->scene.width;
  const int height = spec->scene.height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  Runner runner(testing::TheCompiler(), testing::TheRenderer());
  const auto explain = [&](std::size_t i) {
    return runner.Explain(suite, *spec, static_cast<int>(i % width), static_cast<int>(i / width));
  };

  const auto& probes = dumped["probes"];
  ASSERT_EQ(probes.size(), static_cast<std::size_t>(kProbes));
  for (int g = 0; g < kProbes; ++g) {
    // dump's grid point g of kGrid x kGrid, then the pixels after it in row order.
    const int x0 = (2 * (g % kGrid) + 1) * width / (2 * kGrid);
    const int y0 = (2 * (g / kGrid) + 1) * height / (2 * kGrid);
    const std::size_t start = static_cast<std::size_t>(y0) * width + x0;
    const std::size_t at =
        static_cast<std::size_t>(probes[g]["y"].get<int>()) * width + probes[g]["x"].get<int>();
    for (std::size_t i = start; i != at; i = (i + 1) % pixels) {
      const auto skipped = explain(i);
      ASSERT_TRUE(skipped) << skipped.error().message;
      ASSERT_FALSE(Narrow(*skipped)) << "probe " << g << " skipped pixel " << i % width << ", "
                                     << i / width << ", whose band in run is narrow";
    }
    const auto probed = explain(at);
    ASSERT_TRUE(probed) << probed.error().message;
    EXPECT_TRUE(Narrow(*probed)) << "probe " << g << " at " << at % width << ", " << at / width;
    for (std::size_t c = 0; c < 4; ++c) {
      EXPECT_EQ(probes[g]["rgba"][c].get<double>(), probed->expected[static_cast<int>(c)])
          << "probe " << g << " channel " << c;
    }
  }
}

class DumpBands : public ::testing::TestWithParam<std::string> {};

// A fog case, a spot case inside the cone, and a defect case whose [reference] options make the
// reference take the first provoking vertex (the old dump drew it with the last).
TEST_P(DumpBands, ProbesOfAProjectCaseAreRunsNarrowPixelsWithRunsValues) {
  const TempFolder scratch;
  ExpectProbesFromRunsBands(scratch, testing::ProjectSuite(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Cases, DumpBands,
                         ::testing::Values("fog/near", "spot/inside",
                                           "flat/defects/flat_first_vertex"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return testing::TestNamePart(param.param);
                         });

// Strength 0 declares no specular; with it simulated anyway (the old dump's effects), pow(0, 0)
// of the light straight behind the quad leaves the bands undefined and the probes move away.
TEST(DumpBands, ProbesFollowTheCasesEffects) {
  const TempFolder scratch;
  scratch.Write("cases/behind.toml", R"(shader = "directional"
description = "Shininess 0 and strength 0 under a light behind the quad: no specular declared."
ambient = [0.2, 0.2, 0.25, 1.0]

[quad]
tessellation = [4, 4]
normals = "cap"
amplitude = 0.5

[[light]]
elevation = -89
azimuth = 90

[material]
shininess = 0
strength = 0
)");
  const std::filesystem::path project = SHADECHECK_SOURCE_DIR;
  auto bindings = LoadBindings(project / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCases(scratch.root() / "cases", *bindings);
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 1u);
  Suite suite;
  suite.bindings = std::move(*bindings);
  suite.source_folders = {project / "shaders"};
  suite.cases = std::move(*cases);
  const std::string id = suite.cases.front().id;
  ExpectProbesFromRunsBands(scratch, suite, id, (scratch.root() / "cases").string());
}

}  // namespace
}  // namespace shadecheck
