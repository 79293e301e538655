// A case's draw: which mesh attribute feeds the GPU's each vertex input, and how the reference's
// draw takes the case's state and the caller's options.
#include "harness/runner/case_reference.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

// The first case of cases/`file` and its reference, built for its binding's own shader.
struct BuiltCase {
  CaseSpec spec;
  CaseReference reference;
};
BuiltCase Built(const std::string& file) {
  auto bindings = LoadBindings(kProject / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCaseFile(kProject / "cases" / file, kProject / "cases", *bindings);
  EXPECT_TRUE(cases) << cases.error().message;
  BuiltCase built{cases->at(0), {}};
  const ShaderBinding& binding = bindings->at(built.spec.shader);
  auto program = testing::BindingProgram(binding);
  EXPECT_TRUE(program) << program.error().message;
  auto reference = BuildCaseReference(binding, (*program)->interface, built.spec);
  EXPECT_TRUE(reference) << reference.error().message;
  built.reference = std::move(*reference);
  return built;
}

// A binding "s.toml" feeding `VertexPosition` from the mesh's positions.
ShaderBinding PositionOnly() {
  ShaderBinding binding;
  binding.name = "s";
  binding.path = "s.toml";
  binding.attributes = {{"VertexPosition", Attribute::kPosition}};
  return binding;
}

// An interface with the vertex inputs `names`, at locations 0, 1, ...
ShaderInterface WithInputs(const std::vector<std::string>& names) {
  ShaderInterface interface;
  for (const std::string& name : names) {
    InputInfo input;
    input.name = name;
    input.type = ValueType::kVec4;
    input.type_name = "vec4";
    input.location = static_cast<int>(interface.inputs.size());
    interface.inputs.push_back(input);
  }
  return interface;
}

TEST(BindAttributes, InputBeyondTheOwnShaderIsFedNoArray) {
  OwnShader own;
  own.inputs = {"VertexPosition"};
  auto attributes =
      BindAttributes(PositionOnly(), WithInputs({"VertexPosition", "VertexTangent"}), &own);
  ASSERT_TRUE(attributes) << attributes.error().message;
  ASSERT_EQ(attributes->size(), 1U);
  EXPECT_EQ((*attributes)[0].location, 0);
  EXPECT_EQ((*attributes)[0].attribute, Attribute::kPosition);
}

TEST(BindAttributes, OwnShadersInputWithoutAnEntryIsAnErrorAtTheBinding) {
  OwnShader own;
  own.inputs = {"VertexPosition", "VertexTangent"};
  auto attributes =
      BindAttributes(PositionOnly(), WithInputs({"VertexPosition", "VertexTangent"}), &own);
  ASSERT_FALSE(attributes);
  EXPECT_EQ(attributes.error().message,
            "s.toml: vertex input 'VertexTangent' has no entry in [attributes]");
}

TEST(BindAttributes, WithoutAnOwnShaderEveryInputIsItsOwn) {
  auto attributes = BindAttributes(PositionOnly(), WithInputs({"VertexPosition", "VertexTangent"}));
  ASSERT_FALSE(attributes);
  EXPECT_EQ(attributes.error().message,
            "s.toml: vertex input 'VertexTangent' has no entry in [attributes]");
}

TEST(DrawStateOf, TakesTheCasesDepthTestAndProvokingVertexAndTheOptionsBands) {
  const BuiltCase depth = Built("depth/intersecting.toml");
  EXPECT_TRUE(depth.reference.depth_test);
  EXPECT_FALSE(depth.reference.provoking_first);
  const BuiltCase first = Built("flat/first_vertex.toml");
  EXPECT_FALSE(first.reference.depth_test);
  EXPECT_TRUE(first.reference.provoking_first);

  const reference::DrawState runs = DrawStateOf(first.reference);
  EXPECT_TRUE(runs.bands);  // run's: the verdict comes from the bands
  EXPECT_TRUE(runs.provoking_first);
  EXPECT_FALSE(runs.depth_test);
  EXPECT_EQ(runs.actual, nullptr);
  const std::vector<float> actual(4, 0.0f);
  CaseDrawOptions options;
  options.bands = false;
  options.actual = &actual;
  const reference::DrawState asked = DrawStateOf(depth.reference, options);
  EXPECT_FALSE(asked.bands);
  EXPECT_EQ(asked.actual, &actual);
  EXPECT_TRUE(asked.depth_test);
}

TEST(DrawCaseReference, DrawsWithBandsAndWithoutRegionsByDefault) {
  const BuiltCase ambient = Built("ambient/basic.toml");
  auto image = DrawCaseReference(ambient.reference, ambient.spec);
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image->bands.size(), image->rgba.size());
  EXPECT_TRUE(image->regions.empty());
  CaseDrawOptions value_alone;
  value_alone.bands = false;
  auto plain = DrawCaseReference(ambient.reference, ambient.spec, value_alone);
  ASSERT_TRUE(plain) << plain.error().message;
  EXPECT_TRUE(plain->bands.empty());
}

TEST(DrawCaseReference, AQueryOnAMaskGivesRegionsThereAndExcludesTheRest) {
  const BuiltCase ambient = Built("ambient/basic.toml");
  const std::size_t n = static_cast<std::size_t>(ambient.spec.scene.width) *
                        static_cast<std::size_t>(ambient.spec.scene.height);
  auto whole = DrawCaseReference(ambient.reference, ambient.spec);
  ASSERT_TRUE(whole) << whole.error().message;
  std::vector<std::uint8_t> mask(n, 0);
  const std::size_t centre =
      static_cast<std::size_t>(ambient.spec.scene.height / 2 * ambient.spec.scene.width +
                               ambient.spec.scene.width / 2);
  ASSERT_EQ(whole->coverage[centre], reference::Coverage::kCovered);
  mask[centre] = 1;
  CaseDrawOptions asked;
  asked.query.mask = &mask;
  asked.query.regions = true;
  auto masked = DrawCaseReference(ambient.reference, ambient.spec, asked);
  ASSERT_TRUE(masked) << masked.error().message;
  ASSERT_EQ(masked->regions.size(), n);
  EXPECT_NE(masked->regions[centre] & reference::kShadedRegion, 0);
  EXPECT_EQ(masked->rgba[centre], whole->rgba[centre]);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == centre) continue;
    EXPECT_EQ(masked->coverage[i], reference::Coverage::kUncertain) << i;
    EXPECT_EQ(masked->regions[i], 0) << i;
  }
}

}  // namespace
}  // namespace shadecheck
