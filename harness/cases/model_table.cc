#include "harness/cases/model_table.h"

#include <array>
#include <optional>
#include <string_view>

#include "harness/cases/toml_fields.h"

namespace shadecheck {
namespace {

using namespace reference;

constexpr std::string_view kModelKeys[] = {
    "space",    "mvp",   "projection", "model_view", "model",    "view",     "color",
    "color_on", "interpolation",       "lighting",   "saturate", "alpha",    "normal",
    "light",    "ambient",             "diffuse",    "specular", "attenuation", "cone", "fog"};
constexpr std::string_view kNormalKeys[] = {"matrix", "normalize"};
constexpr std::string_view kLightKeys[] = {
    "kind",    "direction",   "position",     "color", "reversed",
    "surface", "subtract_in", "normalize_in", "eye",   "eye_direction", "camera"};
constexpr std::string_view kAmbientKeys[] = {"light", "material", "strength"};
constexpr std::string_view kDiffuseKeys[] = {"form", "albedo"};
constexpr std::string_view kSpecularKeys[] = {"form",   "shininess", "strength",   "strength_on",
                                              "albedo", "gate",      "half_vector"};
constexpr std::string_view kAttenuationKeys[] = {"constant", "linear", "quadratic"};
constexpr std::string_view kConeKeys[] = {"direction", "cos_cutoff", "exponent", "cos_outer",
                                          "cos_inner"};
constexpr std::string_view kFogKeys[] = {"kind",  "enable", "color", "space",
                                         "model", "start",  "end",   "density"};

constexpr Choice<Space> kSpaces[] = {{"eye", Space::kEye}, {"world", Space::kWorld}};
constexpr Choice<ColorOn> kColorOn[] = {{"scattered", ColorOn::kScattered}, {"sum", ColorOn::kSum}};
constexpr Choice<EvaluatedPer> kStages[] = {{"fragment", EvaluatedPer::kFragment},
                                            {"vertex", EvaluatedPer::kVertex}};
constexpr Choice<bool> kColors[] = {{"none", false}, {"attribute", true}};
constexpr Choice<Interpolation> kInterpolations[] = {{"smooth", Interpolation::kSmooth},
                                                     {"flat", Interpolation::kFlat}};
constexpr Choice<Alpha> kAlphas[] = {
    {"one", Alpha::kOne}, {"color", Alpha::kColor}, {"color_times_ambient", Alpha::kTimesAmbient}};
constexpr Choice<NormalizeAt> kNormalizeAt[] = {{"vertex", NormalizeAt::kVertex},
                                                {"fragment", NormalizeAt::kFragment},
                                                {"both", NormalizeAt::kBoth},
                                                {"none", NormalizeAt::kNone}};
constexpr Choice<LightVector> kLightVectors[] = {{"directional", LightVector::kDirectional},
                                                 {"point", LightVector::kPoint}};
constexpr Choice<Surface> kSurfaces[] = {{"eye", Surface::kEye}, {"object", Surface::kObject}};
constexpr Choice<EyeVector> kEyes[] = {{"view", EyeVector::kView},
                                       {"uniform", EyeVector::kUniform},
                                       {"mirrored_half", EyeVector::kMirroredHalf}};
constexpr Choice<DiffuseForm> kDiffuseForms[] = {{"lambert", DiffuseForm::kLambert},
                                                 {"unclamped", DiffuseForm::kUnclamped},
                                                 {"abs", DiffuseForm::kAbs}};
constexpr Choice<SpecularForm> kSpecularForms[] = {{"blinn", SpecularForm::kBlinn},
                                                   {"phong", SpecularForm::kPhong}};
constexpr Choice<StrengthOn> kStrengthOn[] = {{"reflected", StrengthOn::kReflected},
                                              {"factor", StrengthOn::kFactor}};
constexpr Choice<FogSpace> kFogSpaces[] = {{"clip", FogSpace::kClip}, {"eye", FogSpace::kEye}};
constexpr Choice<FogKind> kFogKinds[] = {{"lecture", FogKind::kLecture},
                                         {"linear", FogKind::kLinear},
                                         {"exp", FogKind::kExp},
                                         {"exp2", FogKind::kExp2}};

/// The normal matrices written as GLSL of the position transform, by space.
constexpr std::string_view kModelViewNormal = "mat3(model_view)";
constexpr std::string_view kModelNormal = "mat3(model)";
constexpr std::string_view kInverseModelViewNormal = "transpose(inverse(mat3(model_view)))";
constexpr std::string_view kInverseModelNormal = "transpose(inverse(mat3(model)))";

/// Reads a [model] table and its parts, keeping where each key is written.
class ModelReader {
 public:
  ModelReader(const std::string& path, const toml::table& model,
              const std::map<std::string, std::string, std::less<>>& bound)
      : path_(path), model_(model), bound_(bound) {}

  Result<Composition> Read(const std::string& name) {
    Composition c;
    c.name = name;
    SHADECHECK_RETURN_IF_ERROR(CheckKeys(path_, model_, kModelKeys, "[model]"));
    const Section top = SectionOf("", &model_);
    SHADECHECK_RETURN_IF_ERROR(ReadChoice(top, "space", kSpaces, &c.space));
    SHADECHECK_RETURN_IF_ERROR(Uniform(top, "mvp", &c.mvp));
    SHADECHECK_RETURN_IF_ERROR(Uniform(top, "projection", &c.projection));
    SHADECHECK_RETURN_IF_ERROR(Uniform(top, "model_view", &c.model_view));
    SHADECHECK_RETURN_IF_ERROR(Uniform(top, "model", &c.model));
    SHADECHECK_RETURN_IF_ERROR(Uniform(top, "view", &c.view));
    if (const std::optional<Field> f = top.Get("color")) {
      auto color = ToString(*f);
      if (!color) return std::unexpected(color.error());
      if (*color == "attribute" || *color == "none") {
        SHADECHECK_RETURN_IF_ERROR(ReadChoice(top, "color", kColors, &c.color_attribute));
      } else {
        SHADECHECK_RETURN_IF_ERROR(Uniform(top, "color", &c.color));
      }
    }
    SHADECHECK_RETURN_IF_ERROR(ReadChoice(top, "color_on", kColorOn, &c.color_on));
    SHADECHECK_RETURN_IF_ERROR(ReadChoice(top, "interpolation", kInterpolations, &c.interpolation));
    SHADECHECK_RETURN_IF_ERROR(ReadChoice(top, "lighting", kStages, &c.lighting));
    SHADECHECK_RETURN_IF_ERROR(ReadBool(top, "saturate", &c.saturate));
    c.alpha = c.color_attribute ? Alpha::kColor : Alpha::kOne;
    SHADECHECK_RETURN_IF_ERROR(ReadChoice(top, "alpha", kAlphas, &c.alpha));
    if (!c.mvp.empty() && !c.projection.empty()) {
      return Fail(At(top.PosOf({"projection"}), "give mvp or projection, not both"));
    }

    auto normal = Part("normal", kNormalKeys);
    if (!normal) return std::unexpected(normal.error());
    if (*normal) {
      const Section& s = **normal;
      if (std::optional<Field> f = s.Get("matrix")) {
        auto matrix = ToString(*f);
        if (!matrix) return std::unexpected(matrix.error());
        const bool world = c.space == Space::kWorld;
        const std::string_view own = world ? kModelNormal : kModelViewNormal;
        const std::string_view inverse = world ? kInverseModelNormal : kInverseModelViewNormal;
        if (*matrix == own) {
          c.normal.transform = NormalMatrix::kModelView;
        } else if (*matrix == inverse) {
          c.normal.transform = NormalMatrix::kInverseTranspose;
        } else if (*matrix == kModelViewNormal || *matrix == kModelNormal ||
                   *matrix == kInverseModelViewNormal || *matrix == kInverseModelNormal) {
          return Fail(At(f->pos, "model.normal.matrix \"" + *matrix + "\" is " +
                                     (world ? "eye" : "world") + " space's; in " +
                                     (world ? "world" : "eye") + " space write \"" +
                                     std::string(own) + "\" or \"" + std::string(inverse) +
                                     "\" (space = \"" + (world ? "eye" : "world") +
                                     "\" for the other)"));
        } else {
          SHADECHECK_RETURN_IF_ERROR(Uniform(s, "matrix", &c.normal.matrix));
        }
      }
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "normalize", kNormalizeAt, &c.normal.normalize));
    }

    auto light = Part("light", kLightKeys);
    if (!light) return std::unexpected(light.error());
    if (*light) {
      const Section& s = **light;
      if (!s.Get("kind")) return Fail(At(s.pos(), "model.light needs kind"));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "kind", kLightVectors, &c.light.kind));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "direction", &c.light.direction));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "position", &c.light.position));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "color", &c.light.color));
      SHADECHECK_RETURN_IF_ERROR(ReadBool(s, "reversed", &c.light.reversed));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "surface", kSurfaces, &c.light.surface));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "subtract_in", kStages, &c.light.subtract_in));
      c.light.normalize_in = c.light.subtract_in;
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "normalize_in", kStages, &c.light.normalize_in));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "eye_direction", &c.light.eye_direction));
      if (!c.light.eye_direction.empty()) c.light.eye = EyeVector::kUniform;
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "eye", kEyes, &c.light.eye));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "camera", &c.light.camera));
    }

    auto ambient = Part("ambient", kAmbientKeys);
    if (!ambient) return std::unexpected(ambient.error());
    if (*ambient) {
      const Section& s = **ambient;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "light", &c.ambient.uniform));
      if (!c.ambient.uniform.empty()) c.ambient.source = AmbientSource::kLight;
      std::string material;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "material", &material));
      if (!material.empty()) {
        if (!c.ambient.uniform.empty()) {
          return Fail(At(s.PosOf({"material"}), "model.ambient is a light's or a material's"));
        }
        c.ambient.uniform = material;
        c.ambient.source = AmbientSource::kMaterial;
      }
      SHADECHECK_RETURN_IF_ERROR(Float(s, "strength", &c.ambient.strength));
      if (c.ambient.uniform.empty()) {
        if (!c.ambient.strength.given()) {
          return Fail(At(s.pos(), "model.ambient needs light, material or strength"));
        }
        c.ambient.source = AmbientSource::kLightColor;  // strength * the light's colour
      }
    }

    auto diffuse = Part("diffuse", kDiffuseKeys);
    if (!diffuse) return std::unexpected(diffuse.error());
    if (*diffuse) {
      const Section& s = **diffuse;
      c.diffuse.form = DiffuseForm::kLambert;
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "form", kDiffuseForms, &c.diffuse.form));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "albedo", &c.diffuse.albedo));
    }

    auto specular = Part("specular", kSpecularKeys);
    if (!specular) return std::unexpected(specular.error());
    if (*specular) {
      const Section& s = **specular;
      c.specular.form = SpecularForm::kBlinn;
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "form", kSpecularForms, &c.specular.form));
      SHADECHECK_RETURN_IF_ERROR(Float(s, "shininess", &c.specular.shininess));
      SHADECHECK_RETURN_IF_ERROR(Float(s, "strength", &c.specular.strength));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "strength_on", kStrengthOn, &c.specular.strength_on));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "albedo", &c.specular.albedo));
      SHADECHECK_RETURN_IF_ERROR(ReadBool(s, "gate", &c.specular.gate));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "half_vector", &c.specular.half_vector));
    }

    auto attenuation = Part("attenuation", kAttenuationKeys);
    if (!attenuation) return std::unexpected(attenuation.error());
    if (*attenuation) {
      const Section& s = **attenuation;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "constant", &c.attenuation.constant));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "linear", &c.attenuation.linear));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "quadratic", &c.attenuation.quadratic));
      if (c.attenuation.constant.empty()) {
        return Fail(At(s.pos(), "model.attenuation needs constant, linear and quadratic"));
      }
    }

    auto cone = Part("cone", kConeKeys);
    if (!cone) return std::unexpected(cone.error());
    if (*cone) {
      const Section& s = **cone;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "direction", &c.cone.direction));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "cos_cutoff", &c.cone.cos_cutoff));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "exponent", &c.cone.exponent));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "cos_outer", &c.cone.cos_outer));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "cos_inner", &c.cone.cos_inner));
      const bool cutoff = !c.cone.cos_cutoff.empty() || !c.cone.exponent.empty();
      const bool smooth = !c.cone.cos_outer.empty() || !c.cone.cos_inner.empty();
      if (cutoff && smooth) {
        return Fail(At(s.PosOf({"cos_outer", "cos_inner"}),
                       "model.cone has a cutoff (cos_cutoff, exponent) or a smoothstep edge "
                       "(cos_outer, cos_inner), not both"));
      }
      c.cone.edge = smooth ? ConeEdge::kSmoothstep : ConeEdge::kCutoff;
    }

    auto fog = Part("fog", kFogKeys);
    if (!fog) return std::unexpected(fog.error());
    if (*fog) {
      const Section& s = **fog;
      c.fog.emplace();
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "enable", &c.fog->enable));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "color", &c.fog->color));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "space", kFogSpaces, &c.fog->space));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "model", &c.fog->model));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "kind", kFogKinds, &c.fog->kind));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "start", &c.fog->start));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "end", &c.fog->end));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "density", &c.fog->density));
    }

    if (const std::optional<PartError> bad = CheckComposition(c)) {
      return Fail(At(PosOfPart(bad->part), "model." + bad->part + ": " + bad->message));
    }
    return c;
  }

 private:
  Section SectionOf(const std::string& name, const toml::table* table) const {
    return Section(name.empty() ? "model" : "model." + name, table, PosIn(path_, table->source()),
                   nullptr);
  }

  /// The sub-table `key` of [model] (nothing when absent), its keys checked.
  template <std::size_t N>
  Result<std::optional<Section>> Part(std::string_view key,
                                      const std::string_view (&allowed)[N]) const {
    const toml::node* node = model_.get(key);
    if (node == nullptr) return std::optional<Section>();
    const toml::table* table = node->as_table();
    if (table == nullptr) {
      return Fail(At(
          PosIn(path_, node->source()),
          "model." + std::string(key) + " must be a table, not " + std::string(Describe(*node))));
    }
    SHADECHECK_RETURN_IF_ERROR(
        CheckKeys(path_, *table, allowed, "[model." + std::string(key) + "]"));
    return std::optional<Section>(SectionOf(std::string(key), table));
  }

  /// `key` of `s` as the name of a uniform [uniforms] binds.
  Result<void> Uniform(const Section& s, std::string_view key, std::string* out) const {
    const std::optional<Field> f = s.Get(key);
    if (!f) return {};
    auto name = ToString(*f);
    if (!name) return std::unexpected(name.error());
    if (!bound_.contains(*name)) {
      return Fail(
          At(f->pos, f->name + " names uniform '" + *name + "', which [uniforms] does not bind"));
    }
    *out = *name;
    return {};
  }

  /// `key` of `s` as a float: a uniform's name as Uniform reads it, or a number the shader writes
  /// (taken as the float the GPU holds).
  Result<void> Float(const Section& s, std::string_view key, FloatOperand* out) const {
    const std::optional<Field> f = s.Get(key);
    if (!f) return {};
    if (f->node->is_number()) {
      auto x = ToFloat(*f);
      if (!x) return std::unexpected(x.error());
      out->constant = static_cast<double>(static_cast<float>(*x));  // ToFloat: within range
      return {};
    }
    return Uniform(s, key, &out->uniform);
  }

  /// Where part `part` ("specular.gate") is written: the key, else its table, else [model].
  SourcePos PosOfPart(std::string_view part) const {
    const std::size_t dot = part.find('.');
    const toml::node* table = model_.get(part.substr(0, dot));
    if (table == nullptr) return PosIn(path_, model_.source());
    if (dot != std::string_view::npos && table->is_table()) {
      if (const toml::node* key = table->as_table()->get(part.substr(dot + 1))) {
        return PosIn(path_, key->source());
      }
    }
    return PosIn(path_, table->source());
  }

  const std::string& path_;
  const toml::table& model_;
  const std::map<std::string, std::string, std::less<>>& bound_;
};

}  // namespace

const std::vector<ModelKeyValues>& ModelKeyVocabulary() {
  static const std::vector<ModelKeyValues> vocabulary = [] {
    const auto words = [](const auto& choices) {
      std::vector<std::string_view> out;
      for (const auto& choice : choices) out.push_back(choice.name);
      return out;
    };
    const std::vector<std::string_view> matrices = {kModelViewNormal, kInverseModelViewNormal,
                                                    kModelNormal, kInverseModelNormal};
    return std::vector<ModelKeyValues>{
        {"", "space", words(kSpaces)},
        {"", "color_on", words(kColorOn)},
        {"", "interpolation", words(kInterpolations)},
        {"", "lighting", words(kStages)},
        {"", "saturate", {}, true},
        {"", "alpha", words(kAlphas)},
        {"normal", "matrix", matrices},
        {"normal", "normalize", words(kNormalizeAt)},
        {"light", "kind", words(kLightVectors)},
        {"light", "reversed", {}, true},
        {"light", "surface", words(kSurfaces)},
        {"light", "subtract_in", words(kStages)},
        {"light", "normalize_in", words(kStages)},
        {"light", "eye", words(kEyes)},
        {"ambient", "strength", {}},
        {"diffuse", "form", words(kDiffuseForms)},
        {"specular", "form", words(kSpecularForms)},
        {"specular", "shininess", {}},
        {"specular", "strength", {}},
        {"specular", "strength_on", words(kStrengthOn)},
        {"specular", "gate", {}, true},
        {"fog", "space", words(kFogSpaces)},
        {"fog", "kind", words(kFogKinds)},
    };
  }();
  return vocabulary;
}

Result<Composition> ReadModelTable(const std::string& path, const toml::table& model,
                                   const std::string& name,
                                   const std::map<std::string, std::string, std::less<>>& bound) {
  return ModelReader(path, model, bound).Read(name);
}

}  // namespace shadecheck
