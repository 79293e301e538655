#include "harness/grade/feedback.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "harness/cases/toml_fields.h"
#include "harness/runner/case_reference.h"
#include "reference/model.h"

namespace shadecheck {
namespace {

constexpr double kPercent = 100.0;

/// A failing case is screened on its signature pixels when this many of them, at least, are
/// wrong; fewer, and its whole image is screened instead (a defect narrower than the signature's
/// spacing would otherwise pass unseen).
constexpr int kMinWrongSignaturePixels = 16;

/// Wrong pixels and right ones a Region rerun of the reference looks at, each at most, spread
/// evenly over the case's scan order.
constexpr std::size_t kRegionPixelsOfEach = 256;

/// How a finding that names no edit says where the output is wrong (FeedbackSummary reads it
/// back from there).
constexpr std::string_view kWrongOnly = "; the output is wrong only ";

bool ChannelsAgree(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  const double x = a;
  const double y = b;
  return std::abs(x - y) <= kMatchRelative * std::max(std::abs(x), std::abs(y)) + kMatchAbsolute;
}

/// A mutant's edit as its description gives it ("line 27: before → after").
struct EditText {
  std::string before;
  std::string after;
};

EditText EditOf(const Mutant& mutant) {
  std::string_view text = mutant.description;
  if (const auto colon = text.find(": "); text.starts_with("line ") && colon != text.npos) {
    text.remove_prefix(colon + 2);
  }
  const std::string_view arrow = " → ";
  const auto at = text.find(arrow);
  if (at == text.npos) return {std::string(text), ""};
  return {std::string(text.substr(0, at)), std::string(text.substr(at + arrow.size()))};
}

/// "spot.frag:65:22: before → after", the edit as report.json names it.
std::string EditName(const Mutant& mutant) {
  const EditText edit = EditOf(mutant);
  return mutant.file + ":" + std::to_string(mutant.line) + ":" + std::to_string(mutant.column) +
         ": " + edit.before + " → " + edit.after;
}

/// Each identifier a string of the binding file's [model] table names, with the key naming it:
/// "SpotExponent" -> "[model.cone] exponent": the part of the composition a uniform feeds.
std::map<std::string, std::string, std::less<>> ModelParts(const ShaderBinding& binding) {
  std::map<std::string, std::string, std::less<>> parts;
  auto table = ParseTomlFile(binding.path);
  if (!table) return parts;
  const toml::table* model = (*table)["model"].as_table();
  if (model == nullptr) return parts;
  const auto walk = [&](const auto& self, const toml::table& t, const std::string& name) -> void {
    for (const auto& [key, node] : t) {
      if (const toml::table* sub = node.as_table()) {
        self(self, *sub, name + "." + std::string(key.str()));
      } else if (const auto* text = node.as_string()) {
        parts.emplace(text->get(), "[" + name + "] " + std::string(key.str()));
      }
    }
  };
  walk(walk, *model, "model");
  return parts;
}

/// The identifiers of `text`, in order, each once.
std::vector<std::string> Identifiers(std::string_view text) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (std::isalpha(c) || c == '_') {
      std::size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      std::string word(text.substr(i, j - i));
      if (seen.insert(word).second) out.push_back(std::move(word));
      i = j;
    } else if (std::isdigit(c)) {
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
    } else {
      ++i;
    }
  }
  return out;
}

/// "spot.frag:65: before behaves as after (SpotExponent: [model.cone] exponent)".
std::string Behaves(const Mutant& mutant, const ShaderBinding& binding) {
  const EditText edit = EditOf(mutant);
  std::string parts;
  const auto model = ModelParts(binding);
  for (const std::string& word : Identifiers(edit.before)) {
    if (const auto found = model.find(word); found != model.end()) {
      parts += (parts.empty() ? " (" : "; ") + word + ": " + found->second;
    }
  }
  if (!parts.empty()) parts += ")";
  return mutant.file + ":" + std::to_string(mutant.line) + ": " + edit.before + " behaves as " +
         edit.after + parts;
}

/// The pixels (indices into the image) of `part`, in the order ImagePixels gives them.
std::vector<std::size_t> PixelsOf(int width, int height, ImagePart part) {
  std::vector<std::size_t> out;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (part == ImagePart::kWhole) {
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = i;
    return out;
  }
  const std::vector<std::uint8_t> mask = StratifiedMask(width, height, kSignatureStratum);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i] != 0) out.push_back(i);
  }
  return out;
}

/// Whether `student` and `mutant` (images cut alike) agree at every pixel (PixelsAgree).
bool AgreeEverywhere(const std::vector<float>& student, const std::vector<float>& mutant) {
  if (student.size() != mutant.size()) return false;
  for (std::size_t k = 0; k + 4 <= student.size(); k += 4) {
    if (!PixelsAgree(&student[k], &mutant[k])) return false;
  }
  return true;
}

/// Up to kRegionPixelsOfEach of `pixels`, evenly spread.
std::vector<std::size_t> Spread(const std::vector<std::size_t>& pixels) {
  const std::size_t n = pixels.size();
  if (n <= kRegionPixelsOfEach) return pixels;
  std::vector<std::size_t> out;
  out.reserve(kRegionPixelsOfEach);
  for (std::size_t i = 0; i < kRegionPixelsOfEach; ++i) {
    out.push_back(pixels[i * n / kRegionPixelsOfEach]);
  }
  return out;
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

/// Where the pixels `wrong` lie against the pixels `right`, when that says more than
/// "everywhere": "in alpha" from `by_channel` (the wrong pixels' count per channel), and "where
/// N·L <= 0 (...)" from the Region bits of a draw of the reference on a few of them, `actual`
/// the submission's image (of the regions that hold the wrong ones, the one holding the fewest
/// right ones); empty when neither tells (a golden case has no formula to tell regions by).
std::string WhereItDiffers(FeedbackInputs& in, const CaseSpec& spec,
                           const std::vector<float>& actual,
                           const std::vector<std::size_t>& wrong_pixels,
                           const std::vector<std::size_t>& right_pixels,
                           const std::array<std::int64_t, kChannels>& by_channel) {
  std::vector<std::string> found;
  std::string channels;
  int wrong_channels = 0;
  for (int c = 0; c < kChannels; ++c) {
    if (by_channel[static_cast<std::size_t>(c)] == 0) continue;
    channels += (channels.empty() ? "" : ", ") + std::string(ChannelName(c));
    ++wrong_channels;
  }
  const bool rgb_only = wrong_channels == 3 && by_channel[3] == 0;
  if (wrong_channels > 0 && wrong_channels < kChannels && !rgb_only) {
    found.push_back(channels == "a" ? "in alpha" : "in " + channels);
  }
  const std::vector<std::size_t> wrong = Spread(wrong_pixels);
  const std::vector<std::size_t> right = Spread(right_pixels);
  if (!wrong.empty() && !spec.golden) {
    const std::size_t n = static_cast<std::size_t>(spec.scene.width) *
                          static_cast<std::size_t>(spec.scene.height);
    std::vector<std::uint8_t> mask(n, 0);
    for (const std::size_t i : wrong) mask[i] = 1;
    for (const std::size_t i : right) mask[i] = 1;
    CaseDrawOptions asked;
    asked.actual = &actual;  // as the case was judged: the pixels the cheap check clears
    asked.query.mask = &mask;
    asked.query.regions = true;
    const std::vector<std::uint8_t> regions = [&]() -> std::vector<std::uint8_t> {
      const auto case_reference = in.runner.Reference(in.suite, spec);
      if (!case_reference) return {};
      auto drawn = DrawCaseReference(*case_reference, spec, asked);
      return drawn ? std::move(drawn->regions) : std::vector<std::uint8_t>{};
    }();
    if (regions.size() == n) {
      // Over the shaded pixels (the background lies in no term's region).
      const auto share = [&](const std::vector<std::size_t>& pixels, reference::Region region) {
        std::size_t inside = 0;
        std::size_t shaded = 0;
        for (const std::size_t i : pixels) {
          if ((regions[i] & reference::kShadedRegion) == 0) continue;
          ++shaded;
          inside += (regions[i] & region) != 0 ? 1 : 0;
        }
        return shaded == 0 ? -1.0 : static_cast<double>(inside) / static_cast<double>(shaded);
      };
      std::string_view best;
      double best_right = 1.0;
      for (const RegionName& name : kRegionNames) {
        const double w = share(wrong, name.region);
        const double r = share(right, name.region);
        if (w < 0.0 || r < 0.0) break;  // no shaded pixel of one kind to tell by
        if (w >= kRegionOfWrong && r <= kRegionOfRight && r < best_right) {
          best = name.inside;
          best_right = r;
        } else if (w <= 1.0 - kRegionOfWrong && r >= 1.0 - kRegionOfRight &&
                   1.0 - r < best_right) {
          best = name.outside;
          best_right = 1.0 - r;
        }
      }
      if (!best.empty()) found.emplace_back(best);
    }
  }
  std::string out;
  for (const std::string& where : found) out += (out.empty() ? "" : " and ") + where;
  return out;
}

/// The submission's wrong pixels of `result` and its right ones, from its comparison.
std::pair<std::vector<std::size_t>, std::vector<std::size_t>> WrongAndRight(
    const CompareResult& comparison) {
  std::vector<std::size_t> wrong;
  std::vector<std::size_t> right;
  for (std::size_t i = 0; i < comparison.error_map.size(); ++i) {
    const float e = comparison.error_map[i];
    if (std::isnan(e)) continue;  // excluded
    (e > 0.0f ? wrong : right).push_back(i);
  }
  return {std::move(wrong), std::move(right)};
}

/// The search of one shader's vocabulary on its first failing case.
class Search {
 public:
  Search(FeedbackInputs& in, const CaseSpec& spec, const CaseResult& result)
      : in_(in), spec_(spec), result_(result) {
    for (const CaseSpec& other : in.all_cases) {
      if (other.shader == spec.shader) cases_.push_back(&other);
    }
  }

  /// The submission's image of `spec` cut to `part`; nullopt if it cannot be drawn.
  std::optional<std::vector<float>> Student(const CaseSpec& spec, ImagePart part) {
    auto found = student_.find(spec.id);
    if (found == student_.end()) {
      std::optional<std::vector<float>> whole;
      if (spec.id == spec_.id && !result_.actual.empty()) {
        whole = result_.actual;
      } else if (auto drawn = in_.runner.Draw(in_.suite, spec)) {
        whole = std::move(*drawn);
      }
      found = student_.emplace(spec.id, std::move(whole)).first;
    }
    if (!found->second) return std::nullopt;
    return ImagePixels(*found->second, spec.scene.width, spec.scene.height, part);
  }

  /// Whether mutant `index` agrees with the submission at every pixel of every case of the
  /// shader (the failing case first, each case's signature before its whole image).
  bool ExplainsEveryCase(std::size_t index) {
    std::vector<const CaseSpec*> order = {&spec_};
    for (const CaseSpec* c : cases_) {
      if (c->id != spec_.id) order.push_back(c);
    }
    // Per case its signature, then its whole image: a mutant that differs is mostly refuted on
    // the pixels already cached; one drawn for its signature gives its whole image at no cost.
    for (const CaseSpec* c : order) {
      for (const ImagePart part : {ImagePart::kSignature, ImagePart::kWhole}) {
        const auto student = Student(*c, part);
        auto mutant = in_.mutants.Image(*c, index, part);
        // A case neither draws says nothing; one only the submission draws refutes.
        if (!student && (!mutant || !*mutant)) break;
        if (!student || !mutant || !*mutant) return false;
        if (!AgreeEverywhere(*student, **mutant)) return false;
      }
    }
    return true;
  }

  int cases() const { return static_cast<int>(cases_.size()); }

 private:
  FeedbackInputs& in_;
  const CaseSpec& spec_;
  const CaseResult& result_;
  std::vector<const CaseSpec*> cases_;
  std::map<std::string, std::optional<std::vector<float>>, std::less<>> student_;
};

std::string Owner(const Suite& suite, const CaseSpec& spec) {
  return std::string(OwnShadersOwner(suite)) + " " + spec.shader + " shader";
}

/// The sentence naming `named`, mutants of `spec`'s shader that explain its every case.
CaseFeedback Named(FeedbackInputs& in, const CaseSpec& spec, std::span<const Mutant> mutants,
                   const std::vector<std::size_t>& named, int cases) {
  const ShaderBinding& binding = in.suite.bindings.at(spec.shader);
  CaseFeedback out;
  out.sentence = "explained: " + Behaves(mutants[named.front()], binding) +
                 " at every pixel of the shader's " + std::to_string(cases) + " cases";
  if (named.size() > 1) {
    out.sentence += "; so does";
    for (std::size_t k = 1; k < named.size(); ++k) {
      out.sentence += (k > 1 ? ", and " : " ") + Behaves(mutants[named[k]], binding);
    }
    out.sentence += " (no case of the shader tells them apart)";
  }
  for (const std::size_t i : named) out.edits.push_back(EditName(mutants[i]));
  return out;
}

}  // namespace

bool PixelsAgree(const float* a, const float* b) {
  for (int c = 0; c < kChannels; ++c) {
    if (!ChannelsAgree(a[c], b[c])) return false;
  }
  return true;
}

std::optional<CaseFeedback> DescribeFailure(FeedbackInputs& in, const CaseSpec& spec,
                                            const CaseResult& result, FeedbackMemory& memory) {
  if (!result.comparison && !spec.golden) return std::nullopt;
  if (result.actual.empty()) return std::nullopt;
  auto mutants = in.mutants.MutantsOf(spec.shader);
  if (!mutants) return CaseFeedback{"no feedback: " + mutants.error().message, {}};
  const int width = spec.scene.width;
  const int height = spec.scene.height;
  static const std::vector<float> kNoErrors;
  const std::vector<float>& error_map = result.comparison ? result.comparison->error_map : kNoErrors;
  Search search(in, spec, result);
  const auto known = memory.find(spec.shader);
  if (known != memory.end() && known->second.named) return *known->second.named;
  // Said alike on every failing case, whichever the worker searched first, so that a shard, a
  // resumed run or another number of workers gives the same report.
  const auto unexplained = [&] {
    const auto [wrong, right] =
        result.comparison ? WrongAndRight(*result.comparison)
                          : std::pair<std::vector<std::size_t>, std::vector<std::size_t>>();
    std::array<std::int64_t, kChannels> by_channel{};
    if (result.comparison) by_channel = result.comparison->outside_by_channel;
    const std::string where = WhereItDiffers(in, spec, result.actual, wrong, right, by_channel);
    return CaseFeedback{"no single edit of " + Owner(in.suite, spec) + " (" +
                            std::to_string(mutants->size()) + " tried) explains every case" +
                            (where.empty() ? std::string() : std::string(kWrongOnly) + where),
                        {}};
  };
  if (known != memory.end()) return unexplained();

  // Screen every mutant on the failing case: its signature pixels, or the whole image when too
  // few of the wrong pixels fall among them. A mutant that explains every case agrees here,
  // whichever failing case this is, so the edits named do not depend on it.
  ImagePart part = ImagePart::kSignature;
  {
    std::int64_t wrong_there = 0;
    for (const std::size_t i : PixelsOf(width, height, ImagePart::kSignature)) {
      wrong_there += i < error_map.size() && error_map[i] > 0.0f ? 1 : 0;
    }
    if (wrong_there < kMinWrongSignaturePixels) part = ImagePart::kWhole;
  }
  const auto student = search.Student(spec, part);
  if (!student) return std::nullopt;
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < mutants->size(); ++i) {
    auto image = in.mutants.Image(spec, i, part);
    if (!image) return CaseFeedback{"no feedback: " + image.error().message, {}};
    if (!*image) continue;  // does not compile, or errs on the case
    if (AgreeEverywhere(*student, **image)) candidates.push_back(i);
  }
  std::vector<std::size_t> named;
  for (const std::size_t i : candidates) {
    if (search.ExplainsEveryCase(i)) named.push_back(i);
  }
  ShaderFeedback& found = memory[spec.shader];
  if (named.empty()) return unexplained();
  found.named = Named(in, spec, *mutants, named, search.cases());
  return *found.named;
}

std::string FeedbackSummary(std::string_view shader,
                            const std::vector<const CaseResult*>& failing) {
  std::map<std::string, int> said;
  std::vector<std::string> order;  // first seen first, for ties
  for (const CaseResult* result : failing) {
    const CaseFeedback& feedback = result->grade.feedback;
    if (feedback.sentence.empty()) continue;
    std::string finding;
    if (!feedback.edits.empty()) {
      const std::string& sentence = feedback.sentence;
      const std::string_view start = "explained: ";
      const auto end = sentence.find(" at every pixel of");
      finding = sentence.starts_with(start) && end != std::string::npos
                    ? sentence.substr(start.size(), end - start.size())
                    : feedback.edits.front();
    } else {
      finding = "no single edit explains it";
      if (const auto where = feedback.sentence.find(kWrongOnly); where != std::string::npos) {
        finding += ", wrong only " + feedback.sentence.substr(where + kWrongOnly.size());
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

}  // namespace shadecheck
