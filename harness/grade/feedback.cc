#include "harness/grade/feedback.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>
#include <cmath>

#include "reference/lighting_variant.h"

namespace shadecheck {
namespace {

constexpr double kPercent = 100.0;

/// A variant is a candidate only when its band holds the output at this share, at least, of the
/// pixels where the reference's does not: it explains (nearly) every wrong pixel, not merely more
/// of them (the one-in-a-hundred allowance is for pixels on an undecided edge of a term).
constexpr double kMinExplainedShare = 0.99;

constexpr std::array kVariants = {
    FeedbackVariant{reference::kNoSpecularVariant, "without the specular term"},
    FeedbackVariant{reference::kNoAmbientVariant, "without the ambient term"},
    FeedbackVariant{reference::kUnclampedDiffuseVariant, "without max(0, N·L) on the diffuse term"},
    FeedbackVariant{reference::kPhongSpecularVariant, "with R·V instead of N·H (Phong specular)"},
    FeedbackVariant{reference::kNoAttenuationVariant, "without attenuation"},
    FeedbackVariant{reference::kReversedLightVariant, "with the light vector reversed"},
    FeedbackVariant{reference::kUnnormalizedNormalVariant, "with the normal left unnormalised"},
    FeedbackVariant{reference::kUnnormalizedLightVariant,
                    "with the light vector left unnormalised"},
    FeedbackVariant{reference::kUnnormalizedHalfVariant, "with the half vector left unnormalised"},
    FeedbackVariant{reference::kReversedViewVariant, "with the view vector reversed"},
    FeedbackVariant{reference::kBlinnSpecularVariant,
                    "with N·H instead of R·V (Blinn-Phong specular)"},
    FeedbackVariant{
        reference::kUngatedSpecularVariant,
        "with specular where the diffuse term is 0 (its `if (diffuse == 0.0)` dropped)"},
    FeedbackVariant{reference::kNoStrengthVariant, "without the Strength factor on the specular"},
    FeedbackVariant{reference::kSwappedAlbedosVariant,
                    "with diffuse_albedo and specular_albedo swapped"},
    FeedbackVariant{reference::kNoSaturationVariant, "without min(…, 1.0) (no saturation)"},
    FeedbackVariant{reference::kAlphaOneVariant, "with alpha 1.0 instead of the colour's"},
    FeedbackVariant{reference::kReversedConeComparisonVariant,
                    "with spotCos > SpotCosCutoff instead of < (lit outside the cone)"},
    FeedbackVariant{reference::kReversedConeAxisVariant,
                    "with the cone reversed (dot(lightDirection, ConeDirection))"},
    FeedbackVariant{reference::kNoSpotExponentVariant,
                    "without pow(spotCos, SpotExponent) (no fall-off in the cone)"},
    FeedbackVariant{reference::kSwappedFogVariant,
                    "with extinction and in-scattering swapped in the fog's blend"},
    FeedbackVariant{reference::kNoInscatteringVariant,
                    "without the fog colour's in-scattering term"},
    FeedbackVariant{reference::kSmoothColourVariant,
                    "with the colour interpolated smoothly instead of flat"},
    FeedbackVariant{reference::kFlatColourVariant, "with the colour flat instead of interpolated"},
    FeedbackVariant{reference::kHalvedExponentVariant, "with half the specular exponent"},
    FeedbackVariant{reference::kDoubledExponentVariant, "with twice the specular exponent"},
    FeedbackVariant{
        reference::kSquaredLinearAttenuationVariant,
        "with LinearAttenuation * lightDistance * lightDistance (the linear term squared)"},
    // The lecture-defect options (docs/lecture-defects.md): a corrected shader matches these.
    FeedbackVariant{"renormalize_normal", "with the interpolated normal renormalised"},
    FeedbackVariant{"gate_specular", "with no specular where the diffuse term is 0"},
};

std::string Percent(double fraction) {
  return std::to_string(static_cast<int>(std::floor(fraction * kPercent))) + "%";
}

/// The feedback naming `variant`, which matches `fraction` of the pixels, the reference `base`.
Feedback Named(const FeedbackVariant& variant, double fraction, double base) {
  return {"closest: the reference " + std::string(variant.description) + " matches " +
              Percent(fraction) + " of pixels (the reference itself: " + Percent(base) + ")",
          std::string(variant.option)};
}

}  // namespace

std::span<const FeedbackVariant> FeedbackVariants() { return kVariants; }

double MatchedFraction(const CompareResult& c) {
  if (c.compared <= 0) return 0.0;
  return static_cast<double>(c.compared - c.over_tolerance) / static_cast<double>(c.compared);
}

std::optional<Feedback> DescribeFailure(Runner& runner, const Suite& suite, const CaseSpec& spec,
                                        const CaseResult& result, const VariantCheck& check) {
  if (!result.comparison) return std::nullopt;
  const double base = MatchedFraction(*result.comparison);
  // Each variant that explains kMinExplainedShare of the wrong pixels, best first (ties: in
  // kVariants' order, which stable_sort keeps).
  std::vector<std::pair<const FeedbackVariant*, double>> better;
  Suite altered = suite;
  int tried = 0;  // the variants the shader's formula has the part for
  for (const FeedbackVariant& variant : kVariants) {
    CaseSpec variant_spec = spec;
    variant_spec.expect_xfail = false;
    variant_spec.expect_pixels = PixelExpectation::kAny;
    variant_spec.reference_options[std::string(variant.option)] = "true";
    altered.cases = {variant_spec};
    const RunResult run = runner.Run(altered, nullptr);
    // A model without the option rejects it: the term does not exist in this shader.
    if (run.cases.empty() || !run.cases[0].comparison) continue;
    ++tried;
    const CompareResult& altered_comparison = *run.cases[0].comparison;
    const double fraction = MatchedFraction(altered_comparison);
    const double wrong = static_cast<double>(result.comparison->over_tolerance);
    const double still_wrong = static_cast<double>(altered_comparison.over_tolerance);
    if (fraction > base && wrong > 0 && still_wrong <= (1.0 - kMinExplainedShare) * wrong) {
      better.emplace_back(&variant, fraction);
      // No later variant can match more than every pixel, and ties go to the earlier one: the
      // first that matches all and explains every case is the full search's answer.
      if (still_wrong == 0 && !check(variant)) return Named(variant, fraction, base);
    }
  }
  std::stable_sort(better.begin(), better.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::optional<std::string> refuted;  // the best variant's first case it does not explain
  for (const auto& [variant, fraction] : better) {
    const std::optional<std::string> counter = check(*variant);
    if (!counter) return Named(*variant, fraction, base);
    if (!refuted) {
      refuted = "the reference " + std::string(variant->description) + " matches " +
                Percent(fraction) + " of this case's pixels but not case " + *counter;
    }
  }
  return Feedback{Percent(base) + " of pixels match the reference; no single altered term (" +
                      std::to_string(tried) + " tried) " +
                      (refuted ? "explains every case (" + *refuted + ")"
                               : std::string("explains the wrong pixels")),
                  ""};
}

}  // namespace shadecheck
