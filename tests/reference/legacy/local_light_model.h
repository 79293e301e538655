// What the lecture's point-light shaders share: point.frag and spot.frag run the same body per
// fragment (spot adds its cone), point_vertex computes the same light vectors per vertex and runs
// the same body on their interpolated values.
#pragma once

#include <memory>
#include <string_view>

#include <glm/glm.hpp>

#include "core/result.h"
#include "core/value.h"
#include "reference/interval.h"
#include "reference/lighting.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

using reference::AsInterval;  // lighting.h's, beside the legacy structs' own

/// The point-light body's light colours and material.
template <typename T>
struct PointLightMaterial {
  glm::vec<3, T> ambient;
  glm::vec<3, T> light_color;
  T shininess;
  T strength;
};

/// A point light as the shaders receive it, eye space.
template <typename T>
struct PointLight {
  glm::vec<3, T> position;
  glm::vec<3, T> eye_direction;  // toward the eye
  T constant_attenuation;
  T linear_attenuation;
  T quadratic_attenuation;
};

/// The light as seen from one surface point.
template <typename T>
struct LightVectors {
  glm::vec<3, T> direction;    // toward the light, unit
  glm::vec<3, T> half_vector;  // between the light and eye directions, unit
  T attenuation;
  // With `normalized_here`, `direction` = DivideByOwnLength(to_light) and `half_vector` =
  // Normalize(half_source), computed in this stage (DotWithUnit may use the correlation);
  // without (interpolated vectors), the two sources are unused.
  bool normalized_here = false;
  glm::vec<3, T> to_light{};
  glm::vec<3, T> half_source{};
};

/// point.frag's (and point_vertex.vert's) light vectors at `surface`: LightPosition - surface
/// divided by its length, the attenuation at that length, normalize(direction + EyeDirection).
/// Of `effects`, without diffuse nothing is computed; without specular no half vector, without
/// attenuation none (1, which ConstantAttenuation 1 and the others 0 give the GPU).
template <typename T>
LightVectors<T> PointLightVectors(const PointLight<T>& light, const glm::vec<3, T>& surface,
                                  EffectSet effects = EffectSet::All()) {
  LightVectors<T> out{
      .direction = glm::vec<3, T>(T(0)), .half_vector = glm::vec<3, T>(T(0)), .attenuation = T(1)};
  if (!effects.Has(Effect::kDiffuse)) return out;
  const glm::vec<3, T> to_light = light.position - surface;
  const T distance = Length(to_light);
  out.direction = DivideByOwnLength(to_light, distance);
  out.normalized_here = true;
  out.to_light = to_light;
  if (effects.Has(Effect::kAttenuation)) {
    out.attenuation = DistanceAttenuation(light.constant_attenuation, light.linear_attenuation,
                                          light.quadratic_attenuation, distance);
  }
  if (effects.Has(Effect::kSpecular)) {
    out.half_source = out.direction + light.eye_direction;
    out.half_vector = Normalize(out.half_source);
  }
  return out;
}

/// The point-light body from its light vectors on, in the shaders' order of operations: Lambert
/// diffuse, Blinn-Phong specular times Strength but none where the diffuse is 0, both
/// attenuated, saturated at 1; the normal is used as given, alpha passes through. Only the terms
/// of `effects` are evaluated (an absent attenuation is not multiplied in); `log` counts and
/// forces the specular gate (GateSpecular).
template <typename T>
glm::vec<4, T> ShadePointLight(const PointLightMaterial<T>& material, const LightVectors<T>& light,
                               const glm::vec<4, T>& color, const glm::vec<3, T>& normal,
                               EffectSet effects = EffectSet::All(), SelectLog* log = nullptr) {
  const bool attenuated = effects.Has(Effect::kAttenuation);
  glm::vec<3, T> scattered(T(0));
  bool started = false;
  if (effects.Has(Effect::kAmbient)) {
    AddTerm(scattered, started, AmbientTerm(material.ambient));
  }
  T diffuse = T(0);
  if (effects.Has(Effect::kDiffuse)) {
    diffuse = light.normalized_here
                  ? LambertDiffuseOfUnit(normal, light.to_light, light.direction)
                  : LambertDiffuse(normal, light.direction);
    const glm::vec<3, T> lit = material.light_color * diffuse;
    AddTerm(scattered, started, attenuated ? lit * light.attenuation : lit);
  }
  glm::vec<3, T> rgb = Modulate(glm::vec<3, T>(color), scattered);
  if (effects.Has(Effect::kSpecular)) {
    const T shaded = light.normalized_here
                         ? BlinnPhongSpecularOfUnit(normal, light.half_source, light.half_vector,
                                                    material.shininess)
                         : BlinnPhongSpecular(normal, light.half_vector, material.shininess);
    const T specular = GateSpecular(diffuse, shaded * material.strength, log);
    const glm::vec<3, T> reflected = material.light_color * specular;
    rgb = rgb + (attenuated ? reflected * light.attenuation : reflected);
  }
  if (effects.Has(Effect::kSaturation)) rgb = Saturate(rgb);
  return glm::vec<4, T>(rgb, color.w);
}

/// The material as interval points.
inline PointLightMaterial<Interval> AsInterval(const PointLightMaterial<double>& material) {
  return {
      .ambient = AsInterval(material.ambient),
      .light_color = AsInterval(material.light_color),
      .shininess = AsInterval(material.shininess),
      .strength = AsInterval(material.strength),
  };
}

/// The light as interval points.
inline PointLight<Interval> AsInterval(const PointLight<double>& light) {
  return {
      .position = AsInterval(light.position),
      .eye_direction = AsInterval(light.eye_direction),
      .constant_attenuation = AsInterval(light.constant_attenuation),
      .linear_attenuation = AsInterval(light.linear_attenuation),
      .quadratic_attenuation = AsInterval(light.quadratic_attenuation),
  };
}

/// Reads Ambient, LightColor (vec3), Shininess and Strength (float).
PointLightMaterial<double> ReadPointLightMaterial(UniformReader& in);

/// Reads LightPosition, EyeDirection (vec3), ConstantAttenuation, LinearAttenuation and
/// QuadraticAttenuation (float).
PointLight<double> ReadPointLight(UniformReader& in);

/// Varyings of the point and spot models: Color r, g, b, a, the eye-space Normal x, y, z, then
/// the eye-space Position x, y, z, w, all smooth.
inline constexpr int kLocalLightVaryingCount = 11;

/// The point model (`spot` false) or the spot model (`spot` true), named `name`; see
/// MakePointModel and MakeSpotModel.
Result<std::unique_ptr<ShaderModel>> MakeLocalLightModel(std::string_view name, bool spot,
                                                         const ValueMap& uniforms,
                                                         const ModelOptions& options);

}  // namespace shadecheck::reference::legacy
