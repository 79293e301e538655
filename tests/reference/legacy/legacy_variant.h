// The retired per-shader models' altered terms (tests/reference/legacy/): the switches their
// formulas took for the feedback's variants before the compositions made each an edit of a part.
#pragma once

#include <glm/glm.hpp>

#include "reference/lighting.h"
#include "reference/lighting_variant.h"

namespace shadecheck::reference::legacy {

/// The altered terms.
struct LightingVariant {
  bool no_ambient = false;           // no ambient term
  bool no_specular = false;          // no specular term
  bool unclamped_diffuse = false;    // N·L instead of max(0, N·L)
  bool phong_specular = false;       // max(R·V, 0)^s instead of max(N·H, 0)^s
  bool no_attenuation = false;       // attenuation 1 (local lights)
  bool reversed_light = false;       // the light vector points away from the light
  bool unnormalized_normal = false;  // the vertex stage does not normalise the normal
};

/// The diffuse factor under `variant`: Lambert's, or the unclamped cosine.
template <typename T>
T VariantDiffuse(const LightingVariant& variant, const glm::vec<3, T>& normal,
                 const glm::vec<3, T>& to_light) {
  return variant.unclamped_diffuse ? Dot(normal, to_light) : LambertDiffuse(normal, to_light);
}

/// VariantDiffuse with `to_light` = Normalize(source) of the same `source` (DotWithUnit).
template <typename T>
T VariantDiffuseOfUnit(const LightingVariant& variant, const glm::vec<3, T>& normal,
                       const glm::vec<3, T>& source, const glm::vec<3, T>& to_light) {
  return variant.unclamped_diffuse ? DotWithUnit(normal, source, to_light)
                                   : LambertDiffuseOfUnit(normal, source, to_light);
}

/// The specular factor under `variant`: Blinn-Phong's on `half_vector`, Phong's on the reflected
/// light and `to_eye`, or none.
template <typename T>
T VariantSpecular(const LightingVariant& variant, const glm::vec<3, T>& normal,
                  const glm::vec<3, T>& to_light, const glm::vec<3, T>& half_vector,
                  const glm::vec<3, T>& to_eye, const T& shininess) {
  if (variant.no_specular) return T(0);
  if (variant.phong_specular) return PhongSpecular(Reflect(-to_light, normal), to_eye, shininess);
  return BlinnPhongSpecular(normal, half_vector, shininess);
}

/// VariantSpecular with `half_vector` = Normalize(half_source) of the same `half_source`.
template <typename T>
T VariantSpecularOfUnit(const LightingVariant& variant, const glm::vec<3, T>& normal,
                        const glm::vec<3, T>& to_light, const glm::vec<3, T>& half_source,
                        const glm::vec<3, T>& half_vector, const glm::vec<3, T>& to_eye,
                        const T& shininess) {
  if (variant.no_specular || variant.phong_specular) {
    return VariantSpecular(variant, normal, to_light, half_vector, to_eye, shininess);
  }
  return BlinnPhongSpecularOfUnit(normal, half_source, half_vector, shininess);
}

}  // namespace shadecheck::reference::legacy
