#include "reference/composition.h"

namespace shadecheck::reference {

using enum Effect;

std::optional<PartError> CheckComposition(const Composition& c) {
  if (c.space == Space::kWorld) {
    if (!c.mvp.empty() || !c.model_view.empty()) {
      return PartError{c.mvp.empty() ? "model_view" : "mvp",
                       "world space takes model, view and projection, not mvp or model_view"};
    }
    if (c.model.empty() || c.view.empty() || c.projection.empty()) {
      return PartError{"space", "world space needs model, view and projection"};
    }
    if (c.light.eye == EyeVector::kView && c.light.camera.empty()) {
      return PartError{"light.camera", "the view vector in world space needs the camera's position"};
    }
    if (c.fog && c.fog->space == FogSpace::kEye) {
      return PartError{"fog.space", "eye-space fog needs space = \"eye\""};
    }
  } else {
    if (!c.model.empty() || !c.view.empty()) {
      return PartError{c.model.empty() ? "view" : "model",
                       "model and view are world space's (space = \"world\")"};
    }
    if (c.mvp.empty() && (c.projection.empty() || c.model_view.empty())) {
      return PartError{"mvp", "gl_Position needs either mvp or both projection and model_view"};
    }
    if (!c.light.camera.empty()) {
      return PartError{"light.camera", "the camera's position is world space's (space = \"world\")"};
    }
  }
  if (c.lit() && c.light.kind == LightVector::kNone) {
    return PartError{c.diffuse.form != DiffuseForm::kNone ? "diffuse" : "specular",
                     "a diffuse or specular term needs a light"};
  }
  if (c.light.kind != LightVector::kNone && !c.lit()) {
    return PartError{"light", "a light needs a diffuse or specular term to light with"};
  }
  if (c.lit() && c.light.color.empty() && c.diffuse.form != DiffuseForm::kNone &&
      c.diffuse.albedo.empty()) {
    return PartError{"diffuse", "the diffuse term needs the light's colour or an albedo"};
  }
  if (c.specular.form != SpecularForm::kNone) {
    if (!c.specular.shininess.given()) {
      return PartError{"specular.shininess", "the specular needs one"};
    }
    if (c.light.color.empty() && c.specular.albedo.empty()) {
      return PartError{"specular", "the specular term needs the light's colour or an albedo"};
    }
    if (c.specular.gate && c.diffuse.form == DiffuseForm::kNone) {
      return PartError{"specular.gate", "gating by the diffuse term needs a diffuse term"};
    }
  }
  if (c.lit() && c.normal.transform == NormalMatrix::kUniform && c.normal.matrix.empty()) {
    return PartError{"normal.matrix", "lighting needs the normal's transform"};
  }
  if (c.normal.transform != NormalMatrix::kUniform && c.model_view.empty() &&
      c.space == Space::kEye) {
    return PartError{"normal.matrix", "mat3(model_view) needs model_view"};
  }
  const bool point = c.light.kind == LightVector::kPoint;
  if (c.light.kind == LightVector::kDirectional && c.light.direction.empty()) {
    return PartError{"light.direction", "a directional light needs its direction"};
  }
  if (point && c.light.position.empty()) {
    return PartError{"light.position", "a point light needs its position"};
  }
  if (point && c.light.subtract_in == EvaluatedPer::kFragment &&
      c.light.normalize_in == EvaluatedPer::kVertex) {
    return PartError{"light.normalize_in",
                     "the light vector cannot be normalised in the vertex stage when it is "
                     "computed in the fragment stage"};
  }
  if (c.lighting == EvaluatedPer::kVertex &&
      (c.light.subtract_in == EvaluatedPer::kFragment ||
       c.light.normalize_in == EvaluatedPer::kFragment) &&
      point) {
    return PartError{"lighting",
                     "lighting in the vertex stage needs the light vector from the vertex stage "
                     "(light.subtract_in and light.normalize_in = \"vertex\")"};
  }
  if (c.lighting == EvaluatedPer::kVertex &&
      (c.normal.normalize == NormalizeAt::kFragment || c.normal.normalize == NormalizeAt::kBoth)) {
    return PartError{"normal.normalize", "lighting in the vertex stage has no fragment normal"};
  }
  if ((point && c.light.surface == Surface::kEye) || c.light.eye == EyeVector::kView) {
    if (c.model_view.empty() && c.space == Space::kEye) {
      return PartError{point && c.light.surface == Surface::kEye ? "light.surface" : "light.eye",
                       "the eye-space position needs model_view"};
    }
  }
  if (c.light.eye == EyeVector::kUniform && c.light.eye_direction.empty()) {
    return PartError{"light.eye", "the eye direction needs its uniform"};
  }
  if (c.light.eye == EyeVector::kMirroredHalf && c.specular.half_vector.empty()) {
    return PartError{"light.eye", "mirroring the light vector needs a half-vector uniform"};
  }
  if (c.specular.form == SpecularForm::kBlinn && c.specular.half_vector.empty() && c.light.eye == EyeVector::kNone) {
    return PartError{"specular.half_vector",
                     "a computed half vector normalize(L + V) needs an eye vector"};
  }
  if (c.specular.form == SpecularForm::kPhong && c.light.eye == EyeVector::kNone && c.specular.half_vector.empty()) {
    return PartError{"specular.form", "Phong's R·V needs an eye vector"};
  }
  if (c.specular.form == SpecularForm::kPhong && c.light.eye == EyeVector::kView &&
      c.light.normalize_in == EvaluatedPer::kVertex && c.lighting == EvaluatedPer::kFragment) {
    return PartError{"specular.form",
                     "Phong's R·V per fragment with light.normalize_in = \"vertex\" would need the "
                     "normalised view vector as a varying, which the terms do not have"};
  }
  if (c.light.eye == EyeVector::kView && c.light.kind == LightVector::kDirectional &&
      c.light.subtract_in != c.light.normalize_in) {
    return PartError{"light.eye", "a directional light's view vector is taken in one stage"};
  }
  if (c.attenuated() &&
      (c.attenuation.linear.empty() || c.attenuation.quadratic.empty() || !point)) {
    return PartError{"attenuation", point ? "the attenuation needs constant, linear and quadratic"
                                          : "only a point light is attenuated"};
  }
  if (c.cone.edge != ConeEdge::kNone) {
    if (!point) return PartError{"cone", "a cone needs a point light"};
    if (c.diffuse.form == DiffuseForm::kNone) return PartError{"cone", "a cone needs a diffuse term"};
    if (c.cone.direction.empty()) return PartError{"cone.direction", "the cone needs its axis"};
    if (c.cone.edge == ConeEdge::kCutoff && (c.cone.cos_cutoff.empty() || c.cone.exponent.empty())) {
      return PartError{"cone", "a cutoff cone needs cos_cutoff and exponent"};
    }
    if (c.cone.edge == ConeEdge::kSmoothstep && (c.cone.cos_outer.empty() || c.cone.cos_inner.empty())) {
      return PartError{"cone", "a smoothstep cone needs cos_outer and cos_inner"};
    }
  }
  if (c.ambient.source != AmbientSource::kNone && c.ambient.source != AmbientSource::kLightColor &&
      c.ambient.uniform.empty()) {
    return PartError{"ambient", "the ambient term needs its uniform"};
  }
  if (c.ambient.source == AmbientSource::kLightColor && c.light.color.empty()) {
    return PartError{"ambient.strength", "an ambient of the light's colour needs light.color"};
  }
  if (!c.color.empty() && c.color_attribute) {
    return PartError{"color", "the surface colour is the attribute or a uniform, not both"};
  }
  if (c.color_on == ColorOn::kSum && !c.color_attribute && c.color.empty()) {
    return PartError{"color_on", "color_on needs a surface colour (color)"};
  }
  if (c.alpha == Alpha::kTimesAmbient &&
      (c.ambient.source == AmbientSource::kNone || !c.color_attribute || c.lit())) {
    return PartError{"alpha",
                     "alpha = \"color_times_ambient\" needs the colour attribute and an ambient "
                     "term alone"};
  }
  if (c.alpha == Alpha::kColor && !c.color_attribute) {
    return PartError{"alpha", "alpha = \"color\" needs the colour attribute"};
  }
  if (c.fog && c.fog->color.empty()) return PartError{"fog.color", "the fog needs its colour"};
  if (c.fog && c.fog->space == FogSpace::kEye &&
      (c.model_view.empty() || (c.fog->kind == FogKind::kLecture && c.fog->model.empty()))) {
    return PartError{"fog.space", c.fog->kind == FogKind::kLecture
                                      ? "eye-space fog needs model_view and fog.model"
                                      : "eye-space fog needs model_view"};
  }
  if (c.fog && c.fog->kind == FogKind::kLinear && (c.fog->start.empty() || c.fog->end.empty())) {
    return PartError{"fog.kind", "linear fog needs start and end"};
  }
  if (c.fog && (c.fog->kind == FogKind::kExp || c.fog->kind == FogKind::kExp2) &&
      c.fog->density.empty()) {
    return PartError{"fog.kind", "exponential fog needs density"};
  }
  return std::nullopt;
}

EffectSet ComposedEffects(const Composition& c) {
  EffectSet effects;
  if (c.ambient.source != AmbientSource::kNone) effects.Add(kAmbient);
  if (c.diffuse.form != DiffuseForm::kNone) effects.Add(kDiffuse);
  if (c.specular.form != SpecularForm::kNone) effects.Add(kSpecular);
  if (c.attenuated()) effects.Add(kAttenuation);
  if (c.cone.edge != ConeEdge::kNone) effects.Add(kSpotCone);
  if (c.fog) effects.Add(kFog);
  if (c.saturate) effects.Add(kSaturation);
  effects.Add(c.interpolation == Interpolation::kFlat ? kFlat : kSmooth);
  return effects;
}

EffectSet RequiredComposedEffects(const Composition& c) {
  EffectSet required;
  if (c.saturate) required.Add(kSaturation);
  required.Add(c.interpolation == Interpolation::kFlat ? kFlat : kSmooth);
  if (c.cone.edge != ConeEdge::kNone) required.Add(kSpotCone);
  // A constant, or the whole output: no scene takes it away. The light colour's ambient goes only
  // with the light, which no effect of the scene's stands for: it is simulated, as 0 without one.
  if (c.ambient.source == AmbientSource::kMaterial ||
      c.ambient.source == AmbientSource::kLightColor ||
      (c.ambient.source == AmbientSource::kLight && c.alpha == Alpha::kTimesAmbient)) {
    required.Add(kAmbient);
  }
  if (c.diffuse.form != DiffuseForm::kNone && c.light.color.empty()) required.Add(kDiffuse);
  if (c.specular.form != SpecularForm::kNone && c.light.color.empty() &&
      c.specular.strength.uniform.empty()) {
    required.Add(kSpecular);
  }
  if (c.fog && c.fog->enable.empty()) required.Add(kFog);
  return required;
}

}  // namespace shadecheck::reference
