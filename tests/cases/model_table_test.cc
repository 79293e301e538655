// A binding file's [model] table (harness/cases/model_table.cc): the composition it writes, and
// its errors at the key's file:line:col.
#include "harness/cases/model_table.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "harness/cases/lecture_formulas.h"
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

// `text` with `from` replaced by `to` (which must occur).
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// "loaded", or the error of `binding` without the path of `file` it starts with.
std::string ErrorWithoutPath(const Result<ShaderBinding>& binding,
                             const std::filesystem::path& file) {
  if (binding) return "loaded";
  const std::string prefix = file.string();
  const std::string& message = binding.error().message;
  return message.starts_with(prefix) ? message.substr(prefix.size()) : message;
}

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
    return ErrorWithoutPath(Load(model), folder_.root() / "s.toml");
  }

  // kBlinn with `from` replaced by `to` (which must occur).
  static std::string Blinn(const std::string& from, const std::string& to) {
    return Replaced(std::string(kBlinn), from, to);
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
  EXPECT_EQ(c.normal.transform, reference::NormalMatrix::kModelView);
  EXPECT_EQ(c.normal.normalize, reference::NormalizeAt::kFragment);
  EXPECT_EQ(c.light.kind, reference::LightVector::kPoint);
  EXPECT_EQ(c.light.subtract_in, reference::EvaluatedPer::kVertex);
  EXPECT_EQ(c.light.normalize_in, reference::EvaluatedPer::kFragment);
  EXPECT_EQ(c.light.eye, reference::EyeVector::kView);
  EXPECT_EQ(c.diffuse.form, reference::DiffuseForm::kLambert);  // the default form
  EXPECT_EQ(c.specular.form, reference::SpecularForm::kBlinn);
  EXPECT_TRUE(c.specular.half_vector.empty());  // computed: normalize(L + V)
  EXPECT_EQ(c.alpha, reference::Alpha::kOne);
}

TEST_F(ModelTableTest, TheLecturePhongDiffersFromBlinnPhongInItsSpecularFormOnly) {
  auto binding = Load(
      Blinn("shininess = \"specular_power\"", "form = \"phong\"\nshininess = \"specular_power\""));
  ASSERT_TRUE(binding) << binding.error().message;
  Composition phong = *LectureComposition("phong");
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
  EXPECT_EQ(binding->model->fog->kind, reference::FogKind::kLinear);
  EXPECT_EQ(binding->model->fog->end, "specular_power");
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

// The tutorials' world-space Phong (examples/tutorial-phong), as a binding file writes it.
constexpr std::string_view kWorldHead = R"(vertex = "s.vert"
fragment = "s.frag"
[attributes]
aPos = "position"
aNormal = "normal"
[uniforms]
model = "model"
view = "view"
projection = "projection"
lightPos = "light.position_world"
viewPos = "camera.position"
lightColor = "light.color"
objectColor = [1.0, 0.5, 0.31]
)";

// Its [model] table (lines 14 to 35 of the file).
constexpr std::string_view kWorld = R"toml([model]
space = "world"
model = "model"
view = "view"
projection = "projection"
color = "objectColor"
color_on = "sum"
[model.normal]
matrix = "transpose(inverse(mat3(model)))"
normalize = "fragment"
[model.light]
kind = "point"
position = "lightPos"
color = "lightColor"
eye = "view"
camera = "viewPos"
[model.ambient]
strength = 0.1
[model.specular]
form = "phong"
shininess = 32
strength = 0.5
strength_on = "factor"
)toml";

class WorldModelTableTest : public ::testing::Test {
 protected:
  WorldModelTableTest() {
    folder_.Write("s.vert", "");
    folder_.Write("s.frag", "");
  }

  // The binding of kWorldHead + kWorld with `from` replaced by `to` (which must occur).
  Result<ShaderBinding> Load(const std::string& from = "", const std::string& to = "") {
    const std::string text = std::string(kWorldHead) + std::string(kWorld);
    return LoadBinding(folder_.Write("s.toml", from.empty() ? text : Replaced(text, from, to)));
  }

  // Load's error without the file's path.
  std::string ErrorOf(const std::string& from, const std::string& to) {
    return ErrorWithoutPath(Load(from, to), folder_.root() / "s.toml");
  }

  TempFolder folder_;
};

TEST_F(WorldModelTableTest, TheTutorialsPhongIsWrittenAsItIsWritten) {
  auto binding = Load();
  ASSERT_TRUE(binding) << binding.error().message;
  const Composition& c = *binding->model;
  EXPECT_EQ(c.space, reference::Space::kWorld);
  EXPECT_EQ(c.model, "model");
  EXPECT_EQ(c.view, "view");
  EXPECT_EQ(c.projection, "projection");
  EXPECT_EQ(c.color, "objectColor");
  EXPECT_FALSE(c.color_attribute);
  EXPECT_EQ(c.color_on, reference::ColorOn::kSum);
  EXPECT_EQ(c.normal.transform, reference::NormalMatrix::kInverseTranspose);
  EXPECT_EQ(c.light.camera, "viewPos");
  EXPECT_EQ(c.ambient.source, reference::AmbientSource::kLightColor);
  // The literals as the floats the GPU holds: 0.1 is not a float, 32 and 0.5 are.
  EXPECT_EQ(c.ambient.strength.constant, static_cast<double>(0.1f));
  EXPECT_NE(c.ambient.strength.constant, 0.1);
  EXPECT_TRUE(c.ambient.strength.uniform.empty());
  EXPECT_EQ(c.specular.shininess.constant, 32.0);
  EXPECT_EQ(c.specular.strength.constant, 0.5);
  // The binding's own value of the uniform that no quantity fits.
  EXPECT_EQ(binding->uniforms.at("objectColor"), kBindingValue);
  EXPECT_EQ(binding->values.at("objectColor"),
            Value::Vec3(glm::dvec3(1.0, 0.5, 0.31)));
}

TEST_F(WorldModelTableTest, EachMissingOrMisplacedPartIsAnErrorAtItsLine) {
  EXPECT_EQ(ErrorOf("camera = \"viewPos\"\n", ""),
            ":24:1: model.light.camera: the view vector in world space needs the camera's position");
  EXPECT_EQ(ErrorOf("view = \"view\"\nprojection = \"projection\"\ncolor", "color"),
            ":15:9: model.space: world space needs model, view and projection");
  EXPECT_EQ(ErrorOf("space = \"world\"\n", "space = \"world\"\nmodel_view = \"model\"\n"),
            ":16:14: model.model_view: world space takes model, view and projection, not mvp or "
            "model_view");
  EXPECT_EQ(ErrorOf("\"transpose(inverse(mat3(model)))\"", "\"mat3(model_view)\""),
            ":22:10: model.normal.matrix \"mat3(model_view)\" is eye space's; in world space write "
            "\"mat3(model)\" or \"transpose(inverse(mat3(model)))\" (space = \"eye\" for the other)");
  EXPECT_EQ(ErrorOf("space = \"world\"\n", ""),
            ":21:10: model.normal.matrix \"transpose(inverse(mat3(model)))\" is world space's; in "
            "eye space write \"mat3(model_view)\" or \"transpose(inverse(mat3(model_view)))\" "
            "(space = \"world\" for the other)");
  EXPECT_EQ(ErrorOf("shininess = 32", "shininess = 1e39"),
            ":34:13: model.specular.shininess must be a finite 32-bit float (at most 3.40282e+38 in "
            "magnitude), got 1e+39");
  EXPECT_EQ(ErrorOf("shininess = 32", "shininess = \"Shininess\""),
            ":34:13: model.specular.shininess names uniform 'Shininess', which [uniforms] does not "
            "bind");
  EXPECT_EQ(ErrorOf("strength = 0.1\n", ""),
            ":30:1: model.ambient needs light, material or strength");
  EXPECT_EQ(ErrorOf("objectColor = [1.0, 0.5, 0.31]", "objectColor = true"),
            ":13:15: uniforms.objectColor must be a number or an array of numbers, not a boolean "
            "(a uniform is bound to a scene quantity's name, \"initializer\" or a value)");
  EXPECT_EQ(ErrorOf("objectColor = [1.0, 0.5, 0.31]", "objectColor = \"value\""),
            ":13:15: uniforms.objectColor: \"value\" is no quantity; write the value itself (a "
            "number or an array of numbers)");
}

}  // namespace
}  // namespace shadecheck
