// One part of a formula altered at a time: what a shader may have done instead of the intended
// formula. Each option edits one part of a composition (ApplyModelOptions,
// reference/composed_model.h); the grader's feedback (harness/grade/feedback.h) evaluates the
// reference with each and names the one that explains a failing shader's output.
#pragma once

#include <string_view>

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

}  // namespace shadecheck::reference
