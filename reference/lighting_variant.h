// One lighting term altered at a time: what a shader may have done instead of the intended
// formula. The grader's feedback (harness/grade/feedback.h) evaluates the reference with each and
// names the one matching a failing shader's output best. All off: the shader's formula.
#pragma once

#include <string_view>

#include <glm/glm.hpp>

#include "reference/lighting.h"

namespace shadecheck::reference {

/// The model options switching one term each ("true" / "false"); a model reads those it has.
inline constexpr std::string_view kNoAmbientVariant = "variant_no_ambient";
inline constexpr std::string_view kNoSpecularVariant = "variant_no_specular";
inline constexpr std::string_view kUnclampedDiffuseVariant = "variant_unclamped_diffuse";
inline constexpr std::string_view kPhongSpecularVariant = "variant_phong_specular";
inline constexpr std::string_view kNoAttenuationVariant = "variant_no_attenuation";
inline constexpr std::string_view kReversedLightVariant = "variant_reversed_light";
inline constexpr std::string_view kUnnormalizedNormalVariant = "variant_unnormalized_normal";
inline constexpr std::string_view kNoSaturationVariant = "variant_no_saturation";
inline constexpr std::string_view kAlphaOneVariant = "variant_alpha_one";
inline constexpr std::string_view kNoStrengthVariant = "variant_no_strength";
inline constexpr std::string_view kUngatedSpecularVariant = "variant_ungated_specular";
inline constexpr std::string_view kBlinnSpecularVariant = "variant_blinn_specular";
inline constexpr std::string_view kSwappedAlbedosVariant = "variant_swapped_albedos";
inline constexpr std::string_view kUnnormalizedLightVariant = "variant_unnormalized_light";
inline constexpr std::string_view kUnnormalizedHalfVariant = "variant_unnormalized_half";
inline constexpr std::string_view kReversedViewVariant = "variant_reversed_view";
inline constexpr std::string_view kReversedConeComparisonVariant =
    "variant_reversed_cone_comparison";
inline constexpr std::string_view kReversedConeAxisVariant = "variant_reversed_cone_axis";
inline constexpr std::string_view kNoSpotExponentVariant = "variant_no_spot_exponent";
inline constexpr std::string_view kSwappedFogVariant = "variant_swapped_fog";
inline constexpr std::string_view kNoInscatteringVariant = "variant_no_inscattering";
inline constexpr std::string_view kSmoothColourVariant = "variant_smooth_colour";
inline constexpr std::string_view kFlatColourVariant = "variant_flat_colour";
inline constexpr std::string_view kHalvedExponentVariant = "variant_halved_exponent";
inline constexpr std::string_view kDoubledExponentVariant = "variant_doubled_exponent";
inline constexpr std::string_view kSquaredLinearAttenuationVariant =
    "variant_squared_linear_attenuation";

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

}  // namespace shadecheck::reference
