// A binding file's [model] table (harness/cases/model_table.cc): the composition it writes, and
// its errors at the key's file:line:col.
#include "harness/cases/model_table.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "reference/composition.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using reference::Composition;

// The head of a binding file with Blinn-Phong's uniforms bound (examples/blinn-phong's).
constexpr std::string_view kHead = R"(vertex = "s.vert"
fragment = "s.frag"
[attributes]
position = "position"
normal = "normal"
[uniforms]
mv_matrix = "model_view"
proj_matrix = "projection"
light_pos = "light.position_eye"
diffuse_albedo = "initializer"
specular_albedo = "initializer"
specular_power = "initializer"
)";

// Blinn-Phong per fragment (lines 13 to 29 of the file).
constexpr std::string_view kBlinn = R"toml([model]
model_view = "mv_matrix"
projection = "proj_matrix"
[model.normal]
matrix = "mat3(model_view)"
normalize = "fragment"
[model.light]
kind = "point"
position = "light_pos"
subtract_in = "vertex"
normalize_in = "fragment"
eye = "view"
[model.diffuse]
albedo = "diffuse_albedo"
[model.specular]
shininess = "specular_power"
albedo = "specular_albedo"
)toml";

class ModelTableTest : public ::testing::Test {
 protected:
  ModelTableTest() {
    folder_.Write("s.vert", "");
    folder_.Write("s.frag", "");
  }

  // The binding of kHead + `model`, or its error without the file's path.
  Result<ShaderBinding> Load(std::string_view model) {
    return LoadBinding(folder_.Write("s.toml", std::string(kHead) + std::string(model)));
  }

  std::string ErrorOf(std::string_view model) {
    auto binding = Load(model);
    if (binding) return "loaded";
    const std::string prefix = (folder_.root() / "s.toml").string();
    const std::string& message = binding.error().message;
    return message.starts_with(prefix) ? message.substr(prefix.size()) : message;
  }

  // kBlinn with `from` replaced by `to` (which must occur).
  static std::string Blinn(const std::string& from, const std::string& to) {
    std::string text(kBlinn);
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }

  TempFolder folder_;
};

TEST_F(ModelTableTest, ReadsEveryPartOfBlinnPhong) {
  auto binding = Load(kBlinn);
  ASSERT_TRUE(binding) << binding.error().message;
  ASSERT_TRUE(binding->model);
  const Composition& c = *binding->model;
  EXPECT_EQ(c.name, "s");
  EXPECT_EQ(c.model_view, "mv_matrix");
  EXPECT_EQ(c.projection, "proj_matrix");
  EXPECT_EQ(c.normal_transform, reference::NormalMatrix::kModelView);
  EXPECT_EQ(c.normalize_normal, reference::NormalizeAt::kFragment);
  EXPECT_EQ(c.light, reference::LightKind::kPoint);
  EXPECT_EQ(c.subtract_in, reference::Stage::kVertex);
  EXPECT_EQ(c.normalize_in, reference::Stage::kFragment);
  EXPECT_EQ(c.eye, reference::EyeVector::kView);
  EXPECT_EQ(c.diffuse, reference::DiffuseForm::kLambert);  // the default form
  EXPECT_EQ(c.specular, reference::SpecularForm::kBlinn);
  EXPECT_TRUE(c.half_vector.empty());  // computed: normalize(L + V)
  EXPECT_EQ(c.alpha, reference::Alpha::kOne);
}

TEST_F(ModelTableTest, TheLecturePhongDiffersFromBlinnPhongInItsSpecularFormOnly) {
  auto binding = Load(
      Blinn("shininess = \"specular_power\"", "form = \"phong\"\nshininess = \"specular_power\""));
  ASSERT_TRUE(binding) << binding.error().message;
  Composition phong = *reference::LectureComposition("phong");
  phong.name = "s";
  EXPECT_TRUE(*binding->model == phong);
}

TEST_F(ModelTableTest, UnknownKeysAndValuesAreErrorsAtTheirPlace) {
  EXPECT_EQ(ErrorOf(Blinn("eye = \"view\"", "eyes = \"view\"")),
            ":24:1: unknown key 'eyes' in [model.light]");
  EXPECT_EQ(ErrorOf(Blinn("normalize = \"fragment\"", "normalize = \"pixel\"")),
            ":18:13: model.normal.normalize must be \"vertex\", \"fragment\", \"both\" or "
            "\"none\", not \"pixel\"");
  EXPECT_EQ(ErrorOf(std::string(kBlinn) + "shading = \"phong\"\n"),
            ":30:1: unknown key 'shading' in [model.specular]");
  EXPECT_EQ(ErrorOf("[model]\nmvp = \"mv_matrix\"\nlight = 3\n"),
            ":15:9: model.light must be a table, not an integer");
  EXPECT_EQ(ErrorOf(std::string(kBlinn) + "[model.x]\n"), ":30:8: unknown key 'x' in [model]");
}

TEST_F(ModelTableTest, AUniformTheBindingDoesNotBindIsAnErrorAtItsName) {
  EXPECT_EQ(ErrorOf(Blinn("position = \"light_pos\"", "position = \"lightPos\"")),
            ":21:12: model.light.position names uniform 'lightPos', which [uniforms] does not "
            "bind");
}

TEST_F(ModelTableTest, ACombinationTheTermsCannotExpressIsRefusedNamingThePart) {
  // No albedo and no light colour: nothing colours the specular.
  EXPECT_EQ(ErrorOf(Blinn("albedo = \"specular_albedo\"\n", "")),
            ":27:1: model.specular: the specular term needs the light's colour or an albedo");
  // Normalising in the vertex stage a vector the fragment stage subtracts.
  EXPECT_EQ(ErrorOf(Blinn("subtract_in = \"vertex\"\nnormalize_in = \"fragment\"",
                          "subtract_in = \"fragment\"\nnormalize_in = \"vertex\"")),
            ":23:16: model.light.normalize_in: the light vector cannot be normalised in the "
            "vertex stage when it is computed in the fragment stage");
  // A gl_Position the parts do not give.
  EXPECT_EQ(ErrorOf(Blinn("projection = \"proj_matrix\"\n", "")),
            ":13:1: model.mvp: gl_Position needs either mvp or both projection and model_view");
  // A cone with both edges.
  EXPECT_EQ(ErrorOf(std::string(kBlinn) +
                    "[model.cone]\ndirection = \"light_pos\"\ncos_cutoff = \"specular_power\"\n"
                    "cos_outer = \"specular_power\"\n"),
            ":33:13: model.cone has a cutoff (cos_cutoff, exponent) or a smoothstep edge "
            "(cos_outer, cos_inner), not both");
}

TEST_F(ModelTableTest, AClassicFogNeedsItsDistances) {
  const std::string fog =
      "[model]\nmvp = \"mv_matrix\"\n[model.fog]\nkind = \"linear\"\ncolor = \"diffuse_albedo\"\n"
      "start = \"specular_power\"\n";
  EXPECT_EQ(ErrorOf(fog), ":16:8: model.fog.kind: linear fog needs start and end");
  auto binding = Load(fog + "end = \"specular_power\"\n");
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_EQ(binding->model->fog_kind, reference::FogKind::kLinear);
  EXPECT_EQ(binding->model->fog_end, "specular_power");
}

}  // namespace
}  // namespace shadecheck
