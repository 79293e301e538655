#include "harness/cases/model_table.h"

#include <array>
#include <optional>
#include <string_view>

#include "harness/cases/toml_fields.h"

namespace shadecheck {
namespace {

using namespace reference;

constexpr std::string_view kModelKeys[] = {"mvp",           "projection",  "model_view", "color",
                                           "interpolation", "lighting",    "saturate",   "alpha",
                                           "normal",        "light",       "ambient",    "diffuse",
                                           "specular",      "attenuation", "cone",       "fog"};
constexpr std::string_view kNormalKeys[] = {"matrix", "normalize"};
constexpr std::string_view kLightKeys[] = {
    "kind",    "direction",   "position",     "color", "reversed",
    "surface", "subtract_in", "normalize_in", "eye",   "eye_direction"};
constexpr std::string_view kAmbientKeys[] = {"light", "material"};
constexpr std::string_view kDiffuseKeys[] = {"form", "albedo"};
constexpr std::string_view kSpecularKeys[] = {"form",   "shininess", "strength",   "strength_on",
                                              "albedo", "gate",      "half_vector"};
constexpr std::string_view kAttenuationKeys[] = {"constant", "linear", "quadratic"};
constexpr std::string_view kConeKeys[] = {"direction", "cos_cutoff", "exponent", "cos_outer",
                                          "cos_inner"};
constexpr std::string_view kFogKeys[] = {"kind",  "enable", "color", "space",
                                         "model", "start",  "end",   "density"};

constexpr Choice<Stage> kStages[] = {{"fragment", Stage::kFragment}, {"vertex", Stage::kVertex}};
constexpr Choice<bool> kColors[] = {{"none", false}, {"attribute", true}};
constexpr Choice<Interpolation> kInterpolations[] = {{"smooth", Interpolation::kSmooth},
                                                     {"flat", Interpolation::kFlat}};
constexpr Choice<Alpha> kAlphas[] = {
    {"one", Alpha::kOne}, {"color", Alpha::kColor}, {"color_times_ambient", Alpha::kTimesAmbient}};
constexpr Choice<NormalizeAt> kNormalizeAt[] = {{"vertex", NormalizeAt::kVertex},
                                                {"fragment", NormalizeAt::kFragment},
                                                {"both", NormalizeAt::kBoth},
                                                {"none", NormalizeAt::kNone}};
constexpr Choice<LightKind> kLightKinds[] = {{"directional", LightKind::kDirectional},
                                             {"point", LightKind::kPoint}};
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

/// The normal matrix written as the upper-left of the model-view matrix.
constexpr std::string_view kModelViewNormal = "mat3(model_view)";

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
    SHADECHECK_RETURN_IF_ERROR(Uniform(top, "mvp", &c.mvp));
    SHADECHECK_RETURN_IF_ERROR(Uniform(top, "projection", &c.projection));
    SHADECHECK_RETURN_IF_ERROR(Uniform(top, "model_view", &c.model_view));
    SHADECHECK_RETURN_IF_ERROR(ReadChoice(top, "color", kColors, &c.color_attribute));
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
        if (*matrix == kModelViewNormal) {
          c.normal_transform = NormalMatrix::kModelView;
        } else {
          SHADECHECK_RETURN_IF_ERROR(Uniform(s, "matrix", &c.normal_matrix));
        }
      }
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "normalize", kNormalizeAt, &c.normalize_normal));
    }

    auto light = Part("light", kLightKeys);
    if (!light) return std::unexpected(light.error());
    if (*light) {
      const Section& s = **light;
      if (!s.Get("kind")) return Fail(At(s.pos(), "model.light needs kind"));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "kind", kLightKinds, &c.light));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "direction", &c.light_direction));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "position", &c.light_position));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "color", &c.light_color));
      SHADECHECK_RETURN_IF_ERROR(ReadBool(s, "reversed", &c.light_reversed));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "surface", kSurfaces, &c.surface));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "subtract_in", kStages, &c.subtract_in));
      c.normalize_in = c.subtract_in;
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "normalize_in", kStages, &c.normalize_in));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "eye_direction", &c.eye_direction));
      if (!c.eye_direction.empty()) c.eye = EyeVector::kUniform;
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "eye", kEyes, &c.eye));
    }

    auto ambient = Part("ambient", kAmbientKeys);
    if (!ambient) return std::unexpected(ambient.error());
    if (*ambient) {
      const Section& s = **ambient;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "light", &c.ambient));
      if (!c.ambient.empty()) c.ambient_source = AmbientSource::kLight;
      std::string material;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "material", &material));
      if (!material.empty()) {
        if (!c.ambient.empty()) {
          return Fail(At(s.PosOf({"material"}), "model.ambient is a light's or a material's"));
        }
        c.ambient = material;
        c.ambient_source = AmbientSource::kMaterial;
      }
      if (c.ambient.empty()) return Fail(At(s.pos(), "model.ambient needs light or material"));
    }

    auto diffuse = Part("diffuse", kDiffuseKeys);
    if (!diffuse) return std::unexpected(diffuse.error());
    if (*diffuse) {
      const Section& s = **diffuse;
      c.diffuse = DiffuseForm::kLambert;
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "form", kDiffuseForms, &c.diffuse));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "albedo", &c.diffuse_albedo));
    }

    auto specular = Part("specular", kSpecularKeys);
    if (!specular) return std::unexpected(specular.error());
    if (*specular) {
      const Section& s = **specular;
      c.specular = SpecularForm::kBlinn;
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "form", kSpecularForms, &c.specular));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "shininess", &c.shininess));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "strength", &c.strength));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "strength_on", kStrengthOn, &c.strength_on));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "albedo", &c.specular_albedo));
      SHADECHECK_RETURN_IF_ERROR(ReadBool(s, "gate", &c.gate_specular));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "half_vector", &c.half_vector));
    }

    auto attenuation = Part("attenuation", kAttenuationKeys);
    if (!attenuation) return std::unexpected(attenuation.error());
    if (*attenuation) {
      const Section& s = **attenuation;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "constant", &c.constant_attenuation));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "linear", &c.linear_attenuation));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "quadratic", &c.quadratic_attenuation));
      if (c.constant_attenuation.empty()) {
        return Fail(At(s.pos(), "model.attenuation needs constant, linear and quadratic"));
      }
    }

    auto cone = Part("cone", kConeKeys);
    if (!cone) return std::unexpected(cone.error());
    if (*cone) {
      const Section& s = **cone;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "direction", &c.cone_direction));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "cos_cutoff", &c.cos_cutoff));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "exponent", &c.spot_exponent));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "cos_outer", &c.cos_outer));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "cos_inner", &c.cos_inner));
      const bool cutoff = !c.cos_cutoff.empty() || !c.spot_exponent.empty();
      const bool smooth = !c.cos_outer.empty() || !c.cos_inner.empty();
      if (cutoff && smooth) {
        return Fail(At(s.PosOf({"cos_outer", "cos_inner"}),
                       "model.cone has a cutoff (cos_cutoff, exponent) or a smoothstep edge "
                       "(cos_outer, cos_inner), not both"));
      }
      c.cone = smooth ? ConeEdge::kSmoothstep : ConeEdge::kCutoff;
    }

    auto fog = Part("fog", kFogKeys);
    if (!fog) return std::unexpected(fog.error());
    if (*fog) {
      const Section& s = **fog;
      c.fog = true;
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "enable", &c.fog_enable));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "color", &c.fog_color));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "space", kFogSpaces, &c.fog_space));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "model", &c.fog_model));
      SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "kind", kFogKinds, &c.fog_kind));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "start", &c.fog_start));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "end", &c.fog_end));
      SHADECHECK_RETURN_IF_ERROR(Uniform(s, "density", &c.fog_density));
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

Result<Composition> ReadModelTable(const std::string& path, const toml::table& model,
                                   const std::string& name,
                                   const std::map<std::string, std::string, std::less<>>& bound) {
  return ModelReader(path, model, bound).Read(name);
}

}  // namespace shadecheck
