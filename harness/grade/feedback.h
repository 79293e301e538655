// Feedback a student can act on: a failing case evaluated against the reference with one lighting
// term altered at a time (reference/lighting_variant.h), naming the variant that matches best.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "harness/cases/case_file.h"
#include "harness/results/case_result.h"
#include "harness/runner/runner.h"

namespace shadecheck {

/// One altered term: the model option switching it and how the feedback names it.
struct FeedbackVariant {
  std::string_view option;       // a reference model option, "variant_no_attenuation"
  std::string_view description;  // completes "the reference ...": "without attenuation"
};

/// The variants, in the order they are tried (the first of equally good ones is named).
std::span<const FeedbackVariant> FeedbackVariants();

/// The share of compared pixels inside their band, 0 when nothing was compared.
double MatchedFraction(const CompareResult& comparison);

/// Whether the shader's output lies in `variant`'s band on every case of the shader: nullopt if
/// so, else the id of a case where it does not. A variant named for one case must explain them
/// all, so that one the case's scene cannot tell apart from the mistake (a reversed light vector
/// and a reversed cone in a symmetric scene) is not claimed.
using VariantCheck = std::function<std::optional<std::string>(const FeedbackVariant& variant)>;

/// What the feedback says about a failing case: its sentence, and the option of the alteration
/// it names (empty when it names none).
struct Feedback {
  std::string sentence;
  std::string alteration;
};

/// For `result`, a failing run of `spec` (alone in `suite`, which `runner` ran it from): reruns it
/// against each variant the case's model knows and describes the best match that `check` accepts,
/// e.g. "closest: the reference without attenuation matches 98% of pixels (the reference itself:
/// 40%)", naming its option; when the best one matches this case but `check` finds a case it
/// does not, says so and names none. nullopt when `result` has no comparison.
std::optional<Feedback> DescribeFailure(Runner& runner, const Suite& suite, const CaseSpec& spec,
                                        const CaseResult& result, const VariantCheck& check);

}  // namespace shadecheck
