// Feedback a student can act on: a failing case's output compared, GPU against GPU, with the
// images of every one-edit mutant of the suite's own shader (harness/grade/mutant_images.h),
// naming the edit whose image is the student's at every pixel of every case of the shader
// (docs/grading.md#feedback).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/cases/case_file.h"
#include "harness/grade/mutant_images.h"
#include "harness/results/case_result.h"
#include "harness/runner/runner.h"

namespace shadecheck {

/// Two images of one case drawn by one driver agree at a channel when they differ by at most
/// this share of the larger magnitude, plus kMatchAbsolute: what two orderings of the same float
/// arithmetic can differ by in a lighting formula (up to 64 roundings of 2^-24 each, amplified up
/// to 16-fold by a pow; docs/numerics.md#images-of-two-programs), far below any edit's effect.
inline constexpr double kMatchRelative = 1.0 / (1 << 14);
/// The part of the bound for values near 0: a few roundings of a sum that cancels.
inline constexpr double kMatchAbsolute = 1.0 / (1 << 22);

/// Whether RGBA pixels `a` and `b` agree within kMatchRelative and kMatchAbsolute at every
/// channel (NaN agrees with NaN alone, an infinity with the same infinity alone).
bool PixelsAgree(const float* a, const float* b);

/// What the feedback concluded on a shader's first failing case, which its later failing cases
/// take up instead of searching again: the mutants that explain every case of the shader explain
/// each of them; where none did, none can on a later case either.
struct ShaderFeedback {
  // The feedback naming the mutants that explain every pixel of every case; none: no mutant
  // does. The same for each of the shader's failing cases.
  std::optional<CaseFeedback> named;
};

/// The conclusions so far, by shader (one grade worker's, one submission's).
using FeedbackMemory = std::map<std::string, ShaderFeedback, std::less<>>;

/// What the feedback works with in one worker.
struct FeedbackInputs {
  Runner& runner;          // the submission's: it judged the case and draws its other cases
  const Suite& suite;      // the submission's suite
  MutantImages& mutants;   // the vocabulary and its images
  std::span<const CaseSpec> all_cases;  // every case of the suite, whatever the worker runs
};

/// For `result`, a failing run of `spec`: the edit of the suite's own shader whose image equals
/// the submission's (PixelsAgree) at every pixel of every case of the shader, e.g. "explained:
/// spot.frag:65: pow(spotCos, SpotExponent) behaves as pow(spotCos, SpotExponent + 1.0)
/// (SpotExponent: [model.cone] exponent) at every pixel of the shader's 70 cases", all of them
/// that do; when none does, that no single edit explains every case, and where the output is
/// wrong. Either way the same whichever of the shader's failing cases comes first. A shader
/// `memory` concluded on already is not searched again.
/// nullopt when `result` has no image.
std::optional<CaseFeedback> DescribeFailure(FeedbackInputs& inputs, const CaseSpec& spec,
                                            const CaseResult& result, FeedbackMemory& memory);

/// What the gradebook says of one shader's failing cases `failing` (their feedback): the most
/// common of their findings, with how many say it, e.g. "directional: directional.frag:27:
/// max(0.0, dot(Normal, LightDirection)) behaves as dot(Normal, LightDirection) (14 of 14
/// failing cases)"; empty when none has feedback.
std::string FeedbackSummary(std::string_view shader, const std::vector<const CaseResult*>& failing);

}  // namespace shadecheck
