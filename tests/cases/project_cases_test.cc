// The project's own cases/: the suite's size and its 256 x 256 sweeps (docs/performance.md).
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"

namespace shadecheck {
namespace {

const std::filesystem::path kProject = SHADECHECK_SOURCE_DIR;
constexpr std::size_t kMinimumSuite = 300;       // issue 7: at least 300 cases
constexpr int kSweepImageSize = 256;             // the sweeps' image size
constexpr int kMinimumSweepCasesPerShader = 18;  // every shader's sweep file expands to this many

TEST(ProjectCases, EveryShaderHasAFullSizeSweepAndTheSuiteHasAtLeast300Cases) {
  auto bindings = LoadBindings(kProject / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCases(kProject / "cases", *bindings);
  ASSERT_TRUE(cases) << cases.error().message;
  EXPECT_GE(cases->size(), kMinimumSuite);
  std::map<std::string, int> sweep_cases;
  for (const CaseSpec& spec : *cases) {
    if (std::filesystem::path(spec.path).filename() != "sweep.toml") continue;
    EXPECT_EQ(spec.id.rfind(spec.shader + "/sweep[", 0), 0u) << spec.id;
    EXPECT_EQ(spec.id.back(), ']') << spec.id;
    EXPECT_EQ(spec.scene.width, kSweepImageSize) << spec.id;
    EXPECT_EQ(spec.scene.height, kSweepImageSize) << spec.id;
    EXPECT_FALSE(spec.expect_xfail) << spec.id;
    ++sweep_cases[spec.shader];
  }
  for (const auto& [name, binding] : *bindings) {
    EXPECT_GE(sweep_cases[name], kMinimumSweepCasesPerShader) << name;
  }
}

}  // namespace
}  // namespace shadecheck
