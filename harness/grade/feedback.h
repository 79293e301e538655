// Feedback a student can act on: a failing case evaluated against the reference with one lighting
// term altered at a time (reference/lighting_variant.h), naming the variant that matches best.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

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

/// The share of covered pixels (compared, not the background) inside their band, 0 when none was
/// compared.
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

/// What the feedback concluded on a shader's first failing case, which its later failing cases
/// take up instead of searching again: a variant that explains every case of the shader
/// explains each of them, and where none did on the first, none can on a later one.
struct ShaderFeedback {
  std::string named;     // the option of the alteration named; empty: none explains every case
  std::string found_on;  // the case whose search concluded
  int tried = 0;         // the alterations the shader's formula has the part for
  // The options of other alterations that explain every case as well as `named`: the shader's
  // cases cannot tell them apart, and the feedback names them too.
  std::vector<std::string> alike;
};

/// The conclusions so far, by shader (one grade worker's, one submission's).
using FeedbackMemory = std::map<std::string, ShaderFeedback, std::less<>>;

/// Wrong pixels (outside the reference's band) and right ones a rerun checks, each at most, spread
/// evenly over the case's scan order: a variant is judged on these, never on the whole image.
inline constexpr int kCheckedPixelsOfEach = 256;

/// For `result`, a failing run of `spec` (alone in `suite`, which `runner` ran it from): reruns it
/// against each variant the case's model knows, on up to kCheckedPixelsOfEach of its wrong and of
/// its right pixels, and describes the best match that `check` accepts, e.g. "closest: the
/// reference without attenuation matches 100% of covered pixels (512 checked, 256 of them wrong;
/// the reference itself: 40% of the case's)", the shares estimated over the case's covered
/// pixels (MatchedFraction), naming its option (and any other alteration that matches
/// every pixel and explains every case as well, which the cases cannot tell apart from it); when
/// the best one matches this
/// case but `check` finds a case it does not, says so and names none. A shader `memory`
/// concluded on already is not searched again: its alteration is checked on this case's pixels
/// alone (and searched for afresh if it does not hold there). nullopt when `result` has no
/// comparison. The runner's pixel mask is cleared on return.
std::optional<Feedback> DescribeFailure(Runner& runner, const Suite& suite, const CaseSpec& spec,
                                        const CaseResult& result, const VariantCheck& check,
                                        FeedbackMemory& memory);

/// What the gradebook says of one shader's failing cases `failing` (their feedback): the most
/// common of their alterations or of their "no single altered term" findings, with how many say
/// it, e.g. "directional: the reference without max(0, N·L) on the diffuse term (14 of 14
/// failing cases)"; empty when none has feedback.
std::string FeedbackSummary(std::string_view shader, const std::vector<const CaseResult*>& failing);

/// width x height flags with one pixel set in each `stratum` x `stratum` block, at a position a
/// fixed scramble of the block's varies (at the suite's sizes every row and every column of the
/// image holds one): the pixels a check of a whole case looks at. Every pixel for stratum <= 1.
std::vector<std::uint8_t> StratifiedMask(int width, int height, int stratum);

}  // namespace shadecheck
