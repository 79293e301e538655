#include "harness/grade/feedback.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace shadecheck {
namespace {

constexpr double kPercent = 100.0;

/// A variant is a candidate only when its band holds the output at this share, at least, of the
/// pixels where the reference's does not: it explains (nearly) every wrong pixel, not merely more
/// of them (the one-in-a-hundred allowance is for pixels on an undecided edge of a term).
constexpr double kMinExplainedShare = 0.99;

// The reference's altered terms are gone (feedback from mutants of the shader replaces them).
constexpr std::array<FeedbackVariant, 0> kVariants{};

/// How WhereItDiffers's finding starts in a sentence (FeedbackSummary reads it back from there).
constexpr std::string_view kWrongOnly = "; the output is wrong only ";

std::string Percent(double fraction) {
  return std::to_string(static_cast<int>(std::floor(fraction * kPercent))) + "%";
}

/// The pixels a failing case's reruns look at: some of its wrong pixels and some of its right
/// ones, each spread evenly over the scan order.
struct Checked {
  std::vector<std::size_t> wrong;
  std::vector<std::size_t> right;
  std::int64_t wrong_total = 0;  // in the case
  std::int64_t right_total = 0;
  std::int64_t covered = 0;           // the case's compared pixels a triangle covers
  std::int64_t background_wrong = 0;  // the others that are wrong, whatever term is altered
  std::vector<std::uint8_t> mask;  // the image's pixels, `wrong` and `right` set
};

/// Up to kCheckedPixelsOfEach of `pixels`, evenly spread.
std::vector<std::size_t> Spread(const std::vector<std::size_t>& pixels) {
  const std::size_t n = pixels.size();
  const auto most = static_cast<std::size_t>(kCheckedPixelsOfEach);
  if (n <= most) return pixels;
  std::vector<std::size_t> out;
  out.reserve(most);
  for (std::size_t i = 0; i < most; ++i) out.push_back(pixels[i * n / most]);
  return out;
}

Checked CheckedPixels(const CompareResult& comparison) {
  std::vector<std::size_t> wrong;
  std::vector<std::size_t> right;
  const std::vector<float>& error = comparison.error_map;
  for (std::size_t i = 0; i < error.size(); ++i) {
    if (std::isnan(error[i])) continue;  // excluded
    (error[i] > 0.0f ? wrong : right).push_back(i);
  }
  Checked out;
  out.wrong_total = static_cast<std::int64_t>(wrong.size());
  out.right_total = static_cast<std::int64_t>(right.size());
  out.covered = comparison.covered;
  out.background_wrong = comparison.over_tolerance - comparison.covered_over_tolerance;
  out.wrong = Spread(wrong);
  out.right = Spread(right);
  out.mask.assign(error.size(), 0);
  for (const std::size_t i : out.wrong) out.mask[i] = 1;
  for (const std::size_t i : out.right) out.mask[i] = 1;
  return out;
}

/// How an altered formula fares on the checked pixels.
struct Fit {
  std::int64_t unexplained = 0;  // wrong pixels still outside the altered band
  std::int64_t broken = 0;       // right pixels now outside it
  double still_wrong = 0.0;      // the case's pixels outside it, estimated from those
  double matched = 0.0;          // the estimated share of the case's covered pixels inside it

  bool Perfect() const { return unexplained == 0 && broken == 0; }
};

/// The case rerun on `checked`'s pixels with `variant`'s alteration; nullopt when the case's
/// formula has no part to alter so.
std::optional<Fit> RunAltered(Runner& runner, Suite& altered, const CaseSpec& spec,
                              const FeedbackVariant& /*variant*/, const Checked& checked) {
  CaseSpec variant_spec = spec;
  variant_spec.expect_xfail = false;
  variant_spec.expect_pixels = PixelExpectation::kAny;
  altered.cases = {variant_spec};
  runner.set_pixel_mask(checked.mask);
  const RunResult run = runner.Run(altered, nullptr);
  // A model without the option rejects it: the term does not exist in this shader.
  if (run.cases.empty() || !run.cases[0].comparison) return std::nullopt;
  const std::vector<float>& error = run.cases[0].comparison->error_map;
  if (error.size() != checked.mask.size()) return std::nullopt;
  Fit fit;
  for (const std::size_t i : checked.wrong) fit.unexplained += error[i] > 0.0f ? 1 : 0;
  for (const std::size_t i : checked.right) fit.broken += error[i] > 0.0f ? 1 : 0;
  // Each sample's share stands for its kind's share of the case.
  const auto estimate = [](std::int64_t of, std::size_t n, std::int64_t total) {
    return n == 0 ? 0.0
                  : static_cast<double>(of) / static_cast<double>(n) * static_cast<double>(total);
  };
  fit.still_wrong = estimate(fit.unexplained, checked.wrong.size(), checked.wrong_total) +
                    estimate(fit.broken, checked.right.size(), checked.right_total);
  // An altered term changes no background pixel (no fragment is shaded there): those still
  // wrong are the background's wrong ones and the rest are covered.
  const double covered = static_cast<double>(checked.covered);
  const double covered_wrong =
      std::clamp(fit.still_wrong - static_cast<double>(checked.background_wrong), 0.0, covered);
  fit.matched = covered > 0.0 ? 1.0 - covered_wrong / covered : 0.0;
  return fit;
}

/// Whether `fit` explains (nearly) every wrong pixel: the case's pixels it leaves or puts outside
/// are at most 1 - kMinExplainedShare of its wrong pixels; and more of the case is matched than
/// by the reference.
bool Explains(const Fit& fit, const Checked& checked, double base) {
  return !checked.wrong.empty() && fit.matched > base &&
         fit.still_wrong <= (1.0 - kMinExplainedShare) * static_cast<double>(checked.wrong_total);
}

/// "(512 checked, 256 of them wrong; the reference itself: 40% of the case's)".
std::string CheckedNote(const Checked& checked, double base) {
  return "(" + std::to_string(checked.wrong.size() + checked.right.size()) + " checked, " +
         std::to_string(checked.wrong.size()) +
         " of them wrong; the reference itself: " + Percent(base) + " of the case's)";
}

const FeedbackVariant* VariantOf(std::string_view option) {
  for (const FeedbackVariant& variant : kVariants) {
    if (variant.option == option) return &variant;
  }
  return nullptr;
}

/// The feedback naming `variant`, which matches `fit.matched` of the checked pixels, and the
/// options `alike` of the alterations no case of the shader tells from it.
Feedback Named(const FeedbackVariant& variant, const Fit& fit, const Checked& checked, double base,
               const std::vector<std::string>& alike = {}) {
  std::string also;
  for (const std::string& option : alike) {
    if (const FeedbackVariant* other = VariantOf(option)) {
      also += (also.empty() ? "; so does the reference " : ", and the reference ") +
              std::string(other->description);
    }
  }
  if (!also.empty()) also += " (no case of the shader tells them apart)";
  return {"closest: the reference " + std::string(variant.description) + " matches " +
              Percent(fit.matched) + " of covered pixels " + CheckedNote(checked, base) + also,
          std::string(variant.option)};
}

/// A region describes the wrong pixels when (nearly) all of them lie in it, or (nearly) none, and
/// the right ones do not follow: this share of the wrong ones at least (at most its complement),
/// and at most kRegionOfRight of the right ones (at least its complement).
constexpr double kRegionOfWrong = 0.99;
constexpr double kRegionOfRight = 0.9;

/// How the feedback names a region and its complement, in the lecture's terms.
struct RegionName {
  reference::Region region;
  std::string_view inside;
  std::string_view outside;
};

constexpr std::array kRegionNames = {
    RegionName{reference::kFacingAway, "where N·L <= 0 (the side facing away from the light)",
               "where N·L > 0 (the lit side)"},
    RegionName{reference::kInHighlight, "inside the specular highlight",
               "outside the specular highlight"},
    RegionName{reference::kOutsideCone, "outside the spot cone", "inside the spot cone"},
    RegionName{reference::kSaturated, "where the colour saturates (min(…, 1.0) clamps it)",
               "where no channel saturates"},
};

/// Where the wrong pixels lie, when that says more than "everywhere": "; wrong only in alpha" or
/// "; wrong only where N·L <= 0 (...)", from the channels `comparison` finds outside and the
/// Region bits of the checked pixels (one rerun of the case on them: of the regions that hold
/// the wrong ones, the one holding the fewest right ones); empty when neither tells.
std::string WhereItDiffers(Runner& runner, Suite& altered, const CaseSpec& spec,
                           const Checked& checked, const CompareResult& comparison) {
  std::vector<std::string> found;
  std::string channels;
  int wrong_channels = 0;
  for (int c = 0; c < kChannels; ++c) {
    if (comparison.outside_by_channel[static_cast<std::size_t>(c)] == 0) continue;
    channels += (channels.empty() ? "" : ", ") + std::string(ChannelName(c));
    ++wrong_channels;
  }
  const bool rgb_only = wrong_channels == 3 && comparison.outside_by_channel[3] == 0;
  if (wrong_channels > 0 && wrong_channels < kChannels && !rgb_only) {
    found.push_back(channels == "a" ? "in alpha" : "in " + channels);
  }
  if (!checked.wrong.empty()) {
    CaseSpec plain = spec;
    plain.expect_xfail = false;
    plain.expect_pixels = PixelExpectation::kAny;
    altered.cases = {plain};
    runner.set_pixel_mask(checked.mask);
    runner.set_regions(true);
    const RunResult run = runner.Run(altered, nullptr);
    runner.set_regions(false);
    if (!run.cases.empty() && run.cases[0].regions.size() == checked.mask.size()) {
      const std::vector<std::uint8_t>& regions = run.cases[0].regions;
      // Over the shaded pixels (the background lies in no term's region).
      const auto share = [&](const std::vector<std::size_t>& pixels, reference::Region region) {
        std::size_t in = 0;
        std::size_t shaded = 0;
        for (const std::size_t i : pixels) {
          if ((regions[i] & reference::kShadedRegion) == 0) continue;
          ++shaded;
          in += (regions[i] & region) != 0 ? 1 : 0;
        }
        return shaded == 0 ? -1.0 : static_cast<double>(in) / static_cast<double>(shaded);
      };
      // The region that holds the wrong pixels and the fewest right ones says most.
      std::string_view best;
      double best_right = 1.0;
      for (const RegionName& name : kRegionNames) {
        const double wrong = share(checked.wrong, name.region);
        const double right = share(checked.right, name.region);
        if (wrong < 0.0 || right < 0.0) break;  // no shaded pixel of one kind to tell by
        if (wrong >= kRegionOfWrong && right <= kRegionOfRight && right < best_right) {
          best = name.inside;
          best_right = right;
        } else if (wrong <= 1.0 - kRegionOfWrong && right >= 1.0 - kRegionOfRight &&
                   1.0 - right < best_right) {
          best = name.outside;
          best_right = 1.0 - right;
        }
      }
      if (!best.empty()) found.emplace_back(best);
    }
  }
  std::string out;
  for (const std::string& where : found) out += (out.empty() ? "" : " and ") + where;
  return out.empty() ? "" : std::string(kWrongOnly) + out;
}

/// Clears the runner's pixel mask and regions when it goes, so that the next case is judged whole.
class MaskReset {
 public:
  explicit MaskReset(Runner& runner) : runner_(runner) {}
  ~MaskReset() {
    runner_.set_pixel_mask({});
    runner_.set_regions(false);
  }
  MaskReset(const MaskReset&) = delete;
  MaskReset& operator=(const MaskReset&) = delete;

 private:
  Runner& runner_;
};

}  // namespace

std::span<const FeedbackVariant> FeedbackVariants() { return kVariants; }

double MatchedFraction(const CompareResult& c) {
  if (c.covered <= 0) return 0.0;
  return static_cast<double>(c.covered - c.covered_over_tolerance) / static_cast<double>(c.covered);
}

std::string FeedbackSummary(std::string_view shader,
                            const std::vector<const CaseResult*>& failing) {
  std::map<std::string, int> said;
  std::vector<std::string> order;  // first seen first, for ties
  for (const CaseResult* result : failing) {
    if (result->feedback.empty()) continue;
    std::string finding;
    if (const FeedbackVariant* variant = VariantOf(result->feedback_alteration)) {
      finding = "the reference " + std::string(variant->description);
    } else {
      finding = "no single altered term explains it";
      if (const auto where = result->feedback.find(kWrongOnly); where != std::string::npos) {
        finding += ", wrong only " + result->feedback.substr(where + kWrongOnly.size());
      }
    }
    if (said[finding]++ == 0) order.push_back(finding);
  }
  if (order.empty()) return "";
  const std::string* best = &order.front();
  for (const std::string& finding : order) {
    if (said[finding] > said[*best]) best = &finding;
  }
  return std::string(shader) + ": " + *best + " (" + std::to_string(said[*best]) + " of " +
         std::to_string(failing.size()) + " failing cases)";
}

std::vector<std::uint8_t> StratifiedMask(int width, int height, int stratum) {
  std::vector<std::uint8_t> mask(
      static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(height, 0)),
      0);
  if (stratum <= 1) {
    std::fill(mask.begin(), mask.end(), 1);
    return mask;
  }
  for (int by = 0; by < height; by += stratum) {
    for (int bx = 0; bx < width; bx += stratum) {
      // A fixed scramble of the block's position picks its pixel.
      const auto hash = static_cast<std::uint32_t>(bx / stratum) * 73856093u ^
                        static_cast<std::uint32_t>(by / stratum) * 19349663u;
      const int x =
          std::min(bx + static_cast<int>(hash % static_cast<std::uint32_t>(stratum)), width - 1);
      const int y = std::min(by + static_cast<int>((hash / static_cast<std::uint32_t>(stratum)) %
                                                   static_cast<std::uint32_t>(stratum)),
                             height - 1);
      mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x)] = 1;
    }
  }
  return mask;
}

std::optional<Feedback> DescribeFailure(Runner& runner, const Suite& suite, const CaseSpec& spec,
                                        const CaseResult& result, const VariantCheck& check,
                                        FeedbackMemory& memory) {
  if (!result.comparison) return std::nullopt;
  const MaskReset reset(runner);
  const double base = MatchedFraction(*result.comparison);
  const Checked checked = CheckedPixels(*result.comparison);
  Suite altered = suite;
  if (const auto known = memory.find(spec.shader); known != memory.end()) {
    const ShaderFeedback& shader = known->second;
    if (shader.named.empty()) {
      return Feedback{
          Percent(base) + " of covered pixels match the reference; no single altered term (" +
              std::to_string(shader.tried) + " tried) explains the shader's output (case " +
              shader.found_on + " showed it)" +
              WhereItDiffers(runner, altered, spec, checked, *result.comparison),
          ""};
    }
    // Explains every case of the shader (check): it holds here unless the check's pixels
    // missed where this case differs; then search afresh.
    if (const FeedbackVariant* variant = VariantOf(shader.named)) {
      const std::optional<Fit> fit = RunAltered(runner, altered, spec, *variant, checked);
      if (fit && Explains(*fit, checked, base)) {
        return Named(*variant, *fit, checked, base, shader.alike);
      }
    }
  }
  // Each variant that explains kMinExplainedShare of the wrong pixels, best first (ties: in
  // kVariants' order, which stable_sort keeps).
  std::vector<std::pair<const FeedbackVariant*, Fit>> better;
  int tried = 0;  // the variants the shader's formula has the part for
  const auto conclude = [&](const FeedbackVariant* named, std::vector<std::string> alike = {}) {
    memory[spec.shader] = {named != nullptr ? std::string(named->option) : std::string(), spec.id,
                           tried, std::move(alike)};
  };
  // No variant can match more than every pixel, and ties go to the earlier one: the first that
  // matches all and explains every case is named, with any later one that does too (the cases
  // cannot tell them apart: a reversed light vector and a reversed cone in symmetric scenes).
  const FeedbackVariant* perfect = nullptr;
  Fit perfect_fit;
  std::vector<std::string> alike;
  for (const FeedbackVariant& variant : kVariants) {
    const std::optional<Fit> fit = RunAltered(runner, altered, spec, variant, checked);
    if (!fit) continue;
    ++tried;
    if (!Explains(*fit, checked, base)) continue;
    better.emplace_back(&variant, *fit);
    if (!fit->Perfect() || check(variant)) continue;
    if (perfect == nullptr) {
      perfect = &variant;
      perfect_fit = *fit;
    } else {
      alike.emplace_back(variant.option);
    }
  }
  if (perfect != nullptr) {
    conclude(perfect, alike);
    return Named(*perfect, perfect_fit, checked, base, alike);
  }
  std::stable_sort(better.begin(), better.end(), [](const auto& a, const auto& b) {
    return a.second.matched > b.second.matched;
  });
  std::optional<std::string> refuted;  // the best variant's first case it does not explain
  for (const auto& [variant, fit] : better) {
    const std::optional<std::string> counter = check(*variant);
    if (!counter) {
      conclude(variant);
      return Named(*variant, fit, checked, base);
    }
    if (!refuted) {
      refuted = "the reference " + std::string(variant->description) + " matches " +
                Percent(fit.matched) + " of this case's covered pixels checked but not case " +
                *counter;
    }
  }
  if (!checked.wrong.empty()) conclude(nullptr);  // else its failure is not its pixels'
  return Feedback{Percent(base) +
                      " of covered pixels match the reference; no single altered term (" +
                      std::to_string(tried) + " tried) " +
                      (refuted ? "explains every case (" + *refuted + ")"
                               : std::string("explains the wrong pixels")) +
                      WhereItDiffers(runner, altered, spec, checked, *result.comparison),
                  ""};
}

}  // namespace shadecheck
