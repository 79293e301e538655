#include "harness/mutate/case_variations.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::Not;

const fs::path kTutorial = fs::path(SHADECHECK_SOURCE_DIR) / "examples" / "tutorial-phong";

// The tutorials' world-space Phong and the identity-view copy of its cases (this folder's data).
class CaseVariationsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto bindings = LoadBindings(kTutorial / "shaders");
    ASSERT_TRUE(bindings) << bindings.error().message;
    bindings_ = std::move(*bindings);
    auto cases = LoadCases(
        fs::path(SHADECHECK_SOURCE_DIR) / "tests" / "mutate" / "identity_view_cases", bindings_);
    ASSERT_TRUE(cases) << cases.error().message;
    cases_ = std::move(*cases);
    ASSERT_FALSE(cases_.empty());
  }

  const ShaderBinding& Binding() const { return bindings_.at("tutorial_phong"); }

  // The variation of the first case whose description starts with `what`; fails if none.
  CaseVariation Variation(const std::string& what) const {
    for (CaseVariation& v : CaseVariations(Binding(), cases_.front())) {
      if (v.what.starts_with(what)) return v;
    }
    ADD_FAILURE() << "no variation '" << what << "'";
    return {};
  }

  static std::vector<std::string> Names(const ValueMap& uniforms) {
    std::vector<std::string> out;
    for (const auto& [name, value] : uniforms) out.push_back(name);
    return out;
  }

  std::map<std::string, ShaderBinding, std::less<>> bindings_;
  std::vector<CaseSpec> cases_;
};

TEST_F(CaseVariationsTest, TurningTheCameraChangesTheViewAlone) {
  EXPECT_THAT(Names(Variation("the camera turned").uniforms), ElementsAre("view"));
}

TEST_F(CaseVariationsTest, MovingTheCameraChangesTheViewAndTheCamerasPosition) {
  const CaseVariation moved = Variation("the camera moved");
  EXPECT_THAT(Names(moved.uniforms), ElementsAre("view", "viewPos"));
  EXPECT_NE(moved.uniforms.at("viewPos"), Value::Vec3(glm::dvec3(0.0)));
}

TEST_F(CaseVariationsTest, AWorldLightMovesWithoutTheView) {
  EXPECT_THAT(Names(Variation("the light moved").uniforms), ElementsAre("lightPos"));
}

TEST_F(CaseVariationsTest, AValueOfTheBindingsOwnIsVariedAsAnOverride) {
  const CaseVariation varied = Variation("[uniforms] objectColor");
  ASSERT_TRUE(varied.spec.overrides.contains("objectColor"));
  EXPECT_EQ(varied.spec.overrides.at("objectColor").value, varied.uniforms.at("objectColor"));
  EXPECT_NE(varied.uniforms.at("objectColor"), Binding().values.at("objectColor").RoundedToFloat());
}

TEST_F(CaseVariationsTest, OnlyWhatTheBindingReadsIsVaried) {
  // No uniform of the tutorial's takes the ambient, the material or the fog, and no input the
  // vertex colour: none of those is varied.
  for (const CaseVariation& v : CaseVariations(Binding(), cases_.front())) {
    EXPECT_THAT(v.what, Not(::testing::HasSubstr("ambient"))) << v.what;
    EXPECT_THAT(v.what, Not(::testing::HasSubstr("[material]"))) << v.what;
    EXPECT_THAT(v.what, Not(::testing::HasSubstr("fog"))) << v.what;
    EXPECT_THAT(v.what, Not(::testing::HasSubstr("vertex colours"))) << v.what;
    EXPECT_FALSE(v.uniforms.empty() && v.inputs.empty()) << v.what;
  }
}

TEST_F(CaseVariationsTest, TheNormalsVariationNamesTheInputThatTakesThem) {
  const CaseVariation bent = Variation("the normals bent otherwise");
  EXPECT_THAT(bent.inputs, ElementsAre("aNormal"));
  EXPECT_THAT(bent.uniforms, IsEmpty());
}

TEST_F(CaseVariationsTest, AnOverriddenUniformKeepsTheCasesValueWhateverTheScene) {
  CaseSpec spec = cases_.front();
  spec.overrides["viewPos"] = UniformOverride{Value::Vec3(glm::dvec3(1.0, 2.0, 3.0)), {}};
  for (const CaseVariation& v : CaseVariations(Binding(), spec)) {
    if (v.what.starts_with("[uniforms] viewPos")) continue;
    EXPECT_FALSE(v.uniforms.contains("viewPos")) << v.what;
  }
  EXPECT_EQ(CaseUniformValue(Binding(), spec, "viewPos"), Value::Vec3(glm::dvec3(1.0, 2.0, 3.0)));
}

TEST_F(CaseVariationsTest, EveryCaseOfTheCopyHasTheIdentityViewAndTheCameraAtTheOrigin) {
  for (const CaseSpec& spec : cases_) {
    const auto view = CaseUniformValue(Binding(), spec, "view");
    ASSERT_TRUE(view) << spec.id;
    EXPECT_EQ(HintSpelling(*view), "the identity") << spec.id;
    EXPECT_EQ(CaseUniformValue(Binding(), spec, "viewPos"), Value::Vec3(glm::dvec3(0.0)))
        << spec.id;
  }
}

TEST(HintSpelling, ANonIdentityValueIsSpeltAsGlslWritesIt) {
  EXPECT_EQ(HintSpelling(Value::Vec3(glm::dvec3(0.0, 0.5, 1.0))), "vec3(0.0, 0.5, 1.0)");
  EXPECT_EQ(HintSpelling(Value::Mat3(glm::dmat3(1.0))), "the identity");
  EXPECT_NE(HintSpelling(Value::Mat4(glm::dmat4(2.0))), "the identity");
}

}  // namespace
}  // namespace shadecheck
