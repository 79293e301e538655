#include "harness/tradeoff/sweep.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "harness/compile/compiler.h"

namespace shadecheck::tradeoff {
namespace {

namespace fs = std::filesystem;

const fs::path kShaders = fs::path(SHADECHECK_SOURCE_DIR) / "shaders";

// The binding and compiled interface of one of the project's shaders.
struct Loaded {
  ShaderBinding binding;
  CompiledProgram program;
};

Loaded Load(const std::string& shader) {
  auto binding = LoadBinding(kShaders / (shader + ".toml"));
  EXPECT_TRUE(binding) << binding.error().message;
  const auto vertex = ReadStage((kShaders / binding->vertex_file).string());
  const auto fragment = ReadStage((kShaders / binding->fragment_file).string());
  EXPECT_TRUE(vertex && fragment);
  static const Compiler compiler;
  auto program = compiler.Compile(*vertex, *fragment);
  EXPECT_TRUE(program) << program.error().message;
  return {*binding, *program};
}

// The reference's tessellated image of `shader` against the ideal, at 64 x 64.
double ReferenceRmse(const Loaded& loaded, int tessellation) {
  auto draw = PrepareDraw(loaded.binding, loaded.program.interface, 64, tessellation);
  EXPECT_TRUE(draw) << draw.error().message;
  auto ideal = RenderIdeal(draw->spec.scene, draw->lighting);
  EXPECT_TRUE(ideal) << ideal.error().message;
  auto error = ReferenceError(*draw, *ideal);
  EXPECT_TRUE(error) << error.error().message;
  return error->rmse;
}

class Convergence : public ::testing::TestWithParam<std::string> {};

TEST_P(Convergence, TessellatedReferenceApproachesTheIdeal) {
  const Loaded loaded = Load(GetParam());
  const double coarsest = ReferenceRmse(loaded, 1);
  EXPECT_GT(coarsest, 1e-3);  // one quad is visibly wrong
  double previous = coarsest;
  for (const int n : {4, 16, 64}) {
    const double rmse = ReferenceRmse(loaded, n);
    EXPECT_LT(rmse, previous) << n << " x " << n;
    previous = rmse;
  }
  // Even flat shading, whose error falls only as the cell size, gains ten times from 1 to 64².
  EXPECT_LT(previous, coarsest / 10.0);
}

INSTANTIATE_TEST_SUITE_P(ShadingModels, Convergence,
                         ::testing::Values("flat", "gouraud", "point", "phong"));

TEST(Sweep, FlatColoursAreThePointFormulaAtEachVertex) {
  const Loaded loaded = Load("flat");
  auto draw = PrepareDraw(loaded.binding, loaded.program.interface, 32, 2);
  ASSERT_TRUE(draw) << draw.error().message;
  ASSERT_EQ(draw->reference.meshes.front().vertices.size(), 9u);
  // The centre vertex lies on the eye axis at the origin; the point formula there, in float.
  const glm::dvec4 centre = Shade(draw->lighting, {0.0, 0.0, -3.0}, {0.0, 0.0, 1.0});
  EXPECT_FLOAT_EQ(draw->reference.meshes.front().vertices[4].color.r, static_cast<float>(centre.r));
  EXPECT_NE(draw->reference.meshes.front().vertices[0].color.r,
            draw->reference.meshes.front().vertices[4].color.r);
}

TEST(Sweep, RejectsAShaderItDoesNotCompare) {
  const Loaded loaded = Load("fog");
  const auto draw = PrepareDraw(loaded.binding, loaded.program.interface, 32, 2);
  ASSERT_FALSE(draw);
  EXPECT_EQ(draw.error().message, "tradeoff: shader 'fog' is not a shading model it compares");
}

TEST(Sweep, DefaultGridCoversEveryTessellationAtEverySize) {
  const auto points = DefaultSweepPoints(false);
  EXPECT_EQ(points.size(), 9u * 4u);
  EXPECT_EQ(points.front().size, 128);
  EXPECT_EQ(points.back().size, 1024);
  EXPECT_EQ(points.back().tessellation, 256);
  EXPECT_EQ(DefaultSweepPoints(true).size(), 3u);
}

}  // namespace
}  // namespace shadecheck::tradeoff
