#include "reference/composition.h"

#include <algorithm>
#include <array>

namespace shadecheck::reference {
namespace {

using enum Effect;

/// The lecture's shaders (shaders/*.vert, *.frag) as compositions.
Composition Ambient() {
  Composition c;
  c.name = "ambient";
  c.mvp = "MVPMatrix";
  c.color_attribute = true;
  c.saturate = true;
  c.alpha = Alpha::kTimesAmbient;
  c.ambient_source = AmbientSource::kLight;
  c.ambient = "Ambient";
  return c;
}

Composition VertexColour(std::string_view name, Interpolation interpolation) {
  Composition c;
  c.name = std::string(name);
  c.mvp = "MVPMatrix";
  c.color_attribute = true;
  c.interpolation = interpolation;
  c.alpha = Alpha::kColor;
  return c;
}

/// What directional, point, spot and point_vertex share: the OpenGL Programming Guide's
/// scattered and reflected light on the vertex colour, saturated.
Composition GuideLight(std::string_view name) {
  Composition c;
  c.name = std::string(name);
  c.mvp = "MVPMatrix";
  c.color_attribute = true;
  c.saturate = true;
  c.alpha = Alpha::kColor;
  c.normal_matrix = "NormalMatrix";
  c.light_color = "LightColor";
  c.ambient_source = AmbientSource::kLight;
  c.ambient = "Ambient";
  c.diffuse = DiffuseForm::kLambert;
  c.specular = SpecularForm::kBlinn;
  c.shininess = "Shininess";
  c.strength = "Strength";
  return c;
}

Composition Directional() {
  Composition c = GuideLight("directional");
  c.light = LightKind::kDirectional;
  c.light_direction = "LightDirection";
  c.half_vector = "HalfVector";
  return c;
}

Composition Point(std::string_view name) {
  Composition c = GuideLight(name);
  c.model_view = "MVMatrix";
  c.light = LightKind::kPoint;
  c.light_position = "LightPosition";
  c.eye = EyeVector::kUniform;
  c.eye_direction = "EyeDirection";
  c.strength_on = StrengthOn::kFactor;
  c.gate_specular = true;
  c.constant_attenuation = "ConstantAttenuation";
  c.linear_attenuation = "LinearAttenuation";
  c.quadratic_attenuation = "QuadraticAttenuation";
  return c;
}

Composition Spot() {
  Composition c = Point("spot");
  c.cone = ConeEdge::kCutoff;
  c.cone_direction = "ConeDirection";
  c.cos_cutoff = "SpotCosCutoff";
  c.spot_exponent = "SpotExponent";
  return c;
}

Composition PointVertex() {
  Composition c = Point("point_vertex");
  c.surface = Surface::kObject;
  c.subtract_in = Stage::kVertex;
  c.normalize_in = Stage::kVertex;
  return c;
}

/// What gouraud and phong share: the OpenGL SuperBible's eye-space vectors and albedos, Phong's
/// R·V, alpha 1.
Composition SuperBible(std::string_view name) {
  Composition c;
  c.name = std::string(name);
  c.model_view = "mv_matrix";
  c.projection = "proj_matrix";
  c.normal_transform = NormalMatrix::kModelView;
  c.light = LightKind::kPoint;
  c.light_position = "light_pos";
  c.subtract_in = Stage::kVertex;
  c.eye = EyeVector::kView;
  c.diffuse = DiffuseForm::kLambert;
  c.diffuse_albedo = "diffuse_albedo";
  c.specular = SpecularForm::kPhong;
  c.shininess = "specular_power";
  c.specular_albedo = "specular_albedo";
  return c;
}

Composition Gouraud() {
  Composition c = SuperBible("gouraud");
  c.lighting = Stage::kVertex;
  c.normalize_in = Stage::kVertex;
  c.ambient_source = AmbientSource::kMaterial;
  c.ambient = "ambient";
  return c;
}

Composition Phong() {
  Composition c = SuperBible("phong");
  c.normalize_normal = NormalizeAt::kFragment;
  return c;
}

Composition Fog() {
  Composition c;
  c.name = "fog";
  c.mvp = "VP";
  c.model_view = "MV";
  c.color_attribute = true;
  c.alpha = Alpha::kColor;
  c.fog = true;
  c.fog_enable = "enable_fog";
  c.fog_color = "fog_color";
  c.fog_model = "M";
  return c;
}

/// Each lecture composition, sorted by name.
std::array<Composition, 10> LectureCompositions() {
  return {Ambient(),      Directional(), VertexColour("flat", Interpolation::kFlat),
          Fog(),          Gouraud(),     Phong(),
          Point("point"), PointVertex(), VertexColour("smooth", Interpolation::kSmooth),
          Spot()};
}

}  // namespace

std::optional<PartError> CheckComposition(const Composition& c) {
  if (c.mvp.empty() && (c.projection.empty() || c.model_view.empty())) {
    return PartError{"mvp", "gl_Position needs either mvp or both projection and model_view"};
  }
  if (c.lit() && c.light == LightKind::kNone) {
    return PartError{c.diffuse != DiffuseForm::kNone ? "diffuse" : "specular",
                     "a diffuse or specular term needs a light"};
  }
  if (c.light != LightKind::kNone && !c.lit()) {
    return PartError{"light", "a light needs a diffuse or specular term to light with"};
  }
  if (c.lit() && c.light_color.empty() && c.diffuse != DiffuseForm::kNone &&
      c.diffuse_albedo.empty()) {
    return PartError{"diffuse", "the diffuse term needs the light's colour or an albedo"};
  }
  if (c.specular != SpecularForm::kNone) {
    if (c.shininess.empty()) return PartError{"specular.shininess", "the specular needs one"};
    if (c.light_color.empty() && c.specular_albedo.empty()) {
      return PartError{"specular", "the specular term needs the light's colour or an albedo"};
    }
    if (c.gate_specular && c.diffuse == DiffuseForm::kNone) {
      return PartError{"specular.gate", "gating by the diffuse term needs a diffuse term"};
    }
  }
  if (c.lit() && c.normal_transform == NormalMatrix::kUniform && c.normal_matrix.empty()) {
    return PartError{"normal.matrix", "lighting needs the normal's transform"};
  }
  if (c.normal_transform != NormalMatrix::kUniform && c.model_view.empty()) {
    return PartError{"normal.matrix", "mat3(model_view) needs model_view"};
  }
  const bool point = c.light == LightKind::kPoint;
  if (c.light == LightKind::kDirectional && c.light_direction.empty()) {
    return PartError{"light.direction", "a directional light needs its direction"};
  }
  if (point && c.light_position.empty()) {
    return PartError{"light.position", "a point light needs its position"};
  }
  if (point && c.subtract_in == Stage::kFragment && c.normalize_in == Stage::kVertex) {
    return PartError{"light.normalize_in",
                     "the light vector cannot be normalised in the vertex stage when it is "
                     "computed in the fragment stage"};
  }
  if (c.lighting == Stage::kVertex &&
      (c.subtract_in == Stage::kFragment || c.normalize_in == Stage::kFragment) && point) {
    return PartError{"lighting",
                     "lighting in the vertex stage needs the light vector from the vertex stage "
                     "(light.subtract_in and light.normalize_in = \"vertex\")"};
  }
  if (c.lighting == Stage::kVertex &&
      (c.normalize_normal == NormalizeAt::kFragment || c.normalize_normal == NormalizeAt::kBoth)) {
    return PartError{"normal.normalize", "lighting in the vertex stage has no fragment normal"};
  }
  if ((point && c.surface == Surface::kEye) || c.eye == EyeVector::kView) {
    if (c.model_view.empty()) {
      return PartError{point && c.surface == Surface::kEye ? "light.surface" : "light.eye",
                       "the eye-space position needs model_view"};
    }
  }
  if (c.eye == EyeVector::kUniform && c.eye_direction.empty()) {
    return PartError{"light.eye", "the eye direction needs its uniform"};
  }
  if (c.eye == EyeVector::kMirroredHalf && c.half_vector.empty()) {
    return PartError{"light.eye", "mirroring the light vector needs a half-vector uniform"};
  }
  if (c.specular == SpecularForm::kBlinn && c.half_vector.empty() && c.eye == EyeVector::kNone) {
    return PartError{"specular.half_vector",
                     "a computed half vector normalize(L + V) needs an eye vector"};
  }
  if (c.specular == SpecularForm::kPhong && c.eye == EyeVector::kNone && c.half_vector.empty()) {
    return PartError{"specular.form", "Phong's R·V needs an eye vector"};
  }
  if (c.specular == SpecularForm::kPhong && c.eye == EyeVector::kView &&
      c.normalize_in == Stage::kVertex && c.lighting == Stage::kFragment) {
    return PartError{"specular.form",
                     "Phong's R·V per fragment with light.normalize_in = \"vertex\" would need the "
                     "normalised view vector as a varying, which the terms do not have"};
  }
  if (c.eye == EyeVector::kView && c.light == LightKind::kDirectional &&
      c.subtract_in != c.normalize_in) {
    return PartError{"light.eye", "a directional light's view vector is taken in one stage"};
  }
  if (c.attenuated() &&
      (c.linear_attenuation.empty() || c.quadratic_attenuation.empty() || !point)) {
    return PartError{"attenuation", point ? "the attenuation needs constant, linear and quadratic"
                                          : "only a point light is attenuated"};
  }
  if (c.cone != ConeEdge::kNone) {
    if (!point) return PartError{"cone", "a cone needs a point light"};
    if (c.diffuse == DiffuseForm::kNone) return PartError{"cone", "a cone needs a diffuse term"};
    if (c.cone_direction.empty()) return PartError{"cone.direction", "the cone needs its axis"};
    if (c.cone == ConeEdge::kCutoff && (c.cos_cutoff.empty() || c.spot_exponent.empty())) {
      return PartError{"cone", "a cutoff cone needs cos_cutoff and exponent"};
    }
    if (c.cone == ConeEdge::kSmoothstep && (c.cos_outer.empty() || c.cos_inner.empty())) {
      return PartError{"cone", "a smoothstep cone needs cos_outer and cos_inner"};
    }
  }
  if (c.ambient_source != AmbientSource::kNone && c.ambient.empty()) {
    return PartError{"ambient", "the ambient term needs its uniform"};
  }
  if (c.alpha == Alpha::kTimesAmbient &&
      (c.ambient_source == AmbientSource::kNone || !c.color_attribute || c.lit())) {
    return PartError{"alpha",
                     "alpha = \"color_times_ambient\" needs the colour attribute and an ambient "
                     "term alone"};
  }
  if (c.alpha == Alpha::kColor && !c.color_attribute) {
    return PartError{"alpha", "alpha = \"color\" needs the colour attribute"};
  }
  if (c.fog && c.fog_color.empty()) return PartError{"fog.color", "the fog needs its colour"};
  if (c.fog && c.fog_space == FogSpace::kEye &&
      (c.model_view.empty() || (c.fog_kind == FogKind::kLecture && c.fog_model.empty()))) {
    return PartError{"fog.space", c.fog_kind == FogKind::kLecture
                                      ? "eye-space fog needs model_view and fog.model"
                                      : "eye-space fog needs model_view"};
  }
  if (c.fog && c.fog_kind == FogKind::kLinear && (c.fog_start.empty() || c.fog_end.empty())) {
    return PartError{"fog.kind", "linear fog needs start and end"};
  }
  if (c.fog && (c.fog_kind == FogKind::kExp || c.fog_kind == FogKind::kExp2) &&
      c.fog_density.empty()) {
    return PartError{"fog.kind", "exponential fog needs density"};
  }
  return std::nullopt;
}

EffectSet ComposedEffects(const Composition& c) {
  EffectSet effects;
  if (c.ambient_source != AmbientSource::kNone) effects.Add(kAmbient);
  if (c.diffuse != DiffuseForm::kNone) effects.Add(kDiffuse);
  if (c.specular != SpecularForm::kNone) effects.Add(kSpecular);
  if (c.attenuated()) effects.Add(kAttenuation);
  if (c.cone != ConeEdge::kNone) effects.Add(kSpotCone);
  if (c.fog) effects.Add(kFog);
  if (c.saturate) effects.Add(kSaturation);
  effects.Add(c.interpolation == Interpolation::kFlat ? kFlat : kSmooth);
  return effects;
}

EffectSet RequiredComposedEffects(const Composition& c) {
  EffectSet required;
  if (c.saturate) required.Add(kSaturation);
  required.Add(c.interpolation == Interpolation::kFlat ? kFlat : kSmooth);
  if (c.cone != ConeEdge::kNone) required.Add(kSpotCone);
  if (c.ambient_source == AmbientSource::kMaterial ||
      (c.ambient_source == AmbientSource::kLight && c.alpha == Alpha::kTimesAmbient)) {
    required.Add(kAmbient);  // a constant, or the whole output: no scene takes it away
  }
  if (c.diffuse != DiffuseForm::kNone && c.light_color.empty()) required.Add(kDiffuse);
  if (c.specular != SpecularForm::kNone && c.light_color.empty() && c.strength.empty()) {
    required.Add(kSpecular);
  }
  if (c.fog && c.fog_enable.empty()) required.Add(kFog);
  return required;
}

std::optional<Composition> LectureComposition(std::string_view name) {
  for (Composition& c : LectureCompositions()) {
    if (c.name == name) return std::move(c);
  }
  return std::nullopt;
}

std::vector<std::string_view> LectureCompositionNames() {
  static const std::array<Composition, 10> compositions = LectureCompositions();
  std::vector<std::string_view> names;
  for (const Composition& c : compositions) names.push_back(c.name);
  std::ranges::sort(names);
  return names;
}

}  // namespace shadecheck::reference
