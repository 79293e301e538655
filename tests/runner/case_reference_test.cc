// The GPU's side of a case's draw: which mesh attribute feeds each vertex input.
#include "harness/runner/case_reference.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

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

}  // namespace
}  // namespace shadecheck
