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

/// A variant is named only when it matches more pixels than the reference by this share, so
/// that a term the case barely exercises is not blamed.
constexpr double kMinImprovement = 0.05;

constexpr std::array kVariants = {
    FeedbackVariant{reference::kNoSpecularVariant, "without the specular term"},
    FeedbackVariant{reference::kNoAmbientVariant, "without the ambient term"},
    FeedbackVariant{reference::kUnclampedDiffuseVariant, "without max(0, N·L) on the diffuse term"},
    FeedbackVariant{reference::kPhongSpecularVariant, "with R·V instead of N·H (Phong specular)"},
    FeedbackVariant{reference::kNoAttenuationVariant, "without attenuation"},
    FeedbackVariant{reference::kReversedLightVariant, "with the light vector reversed"},
    FeedbackVariant{reference::kUnnormalizedNormalVariant, "with the normal left unnormalised"},
    // The lecture-defect options (docs/lecture-defects.md): a corrected shader matches these.
    FeedbackVariant{"renormalize_normal", "with the interpolated normal renormalised"},
    FeedbackVariant{"gate_specular", "with no specular where the diffuse term is 0"},
};

std::string Percent(double fraction) {
  return std::to_string(static_cast<int>(std::floor(fraction * kPercent))) + "%";
}

}  // namespace

std::span<const FeedbackVariant> FeedbackVariants() { return kVariants; }

double MatchedFraction(const CompareResult& c) {
  if (c.compared <= 0) return 0.0;
  return static_cast<double>(c.compared - c.over_tolerance) / static_cast<double>(c.compared);
}

std::optional<std::string> DescribeFailure(Runner& runner, const Suite& suite, const CaseSpec& spec,
                                           const CaseResult& result, const VariantCheck& check) {
  if (!result.comparison) return std::nullopt;
  const double base = MatchedFraction(*result.comparison);
  // Each variant that beats the reference by kMinImprovement, best first (ties: in kVariants'
  // order, which stable_sort keeps).
  std::vector<std::pair<const FeedbackVariant*, double>> better;
  Suite altered = suite;
  for (const FeedbackVariant& variant : kVariants) {
    CaseSpec variant_spec = spec;
    variant_spec.expect_xfail = false;
    variant_spec.expect_pixels = PixelExpectation::kAny;
    variant_spec.reference_options[std::string(variant.option)] = "true";
    altered.cases = {variant_spec};
    const RunResult run = runner.Run(altered, nullptr);
    // A model without the option rejects it: the term does not exist in this shader.
    if (run.cases.empty() || !run.cases[0].comparison) continue;
    const double fraction = MatchedFraction(*run.cases[0].comparison);
    if (fraction > base + kMinImprovement) better.emplace_back(&variant, fraction);
  }
  std::stable_sort(better.begin(), better.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::optional<std::string> refuted;  // the best variant's first case it does not explain
  for (const auto& [variant, fraction] : better) {
    const std::optional<std::string> counter = check(*variant);
    if (!counter) {
      return "closest: the reference " + std::string(variant->description) + " matches " +
             Percent(fraction) + " of pixels (the reference itself: " + Percent(base) + ")";
    }
    if (!refuted) {
      refuted = "the reference " + std::string(variant->description) + " matches " +
                Percent(fraction) + " of this case's pixels but not case " + *counter;
    }
  }
  return Percent(base) + " of pixels match the reference; no single altered term (" +
         std::to_string(kVariants.size()) + " tried) " +
         (refuted ? "explains every case (" + *refuted + ")" : std::string("matches better"));
}

}  // namespace shadecheck
