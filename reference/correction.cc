#include "reference/correction.h"

#include <array>
#include <cstddef>

namespace shadecheck::reference {
namespace {

/// One option: the value leaving its part as written, the part it needs, and whether a
/// composition has that part.
struct OptionInfo {
  std::string_view name;
  std::string_view as_written;
  std::string_view needs;  // for CorrectionMismatch
  bool (*corrects)(const Composition&);
};

/// One correction: its option's row in kOptions, its value, and its edit.
struct CorrectionInfo {
  std::size_t option;
  std::string_view value;
  void (*apply)(Composition&);
};

constexpr std::array<OptionInfo, 5> kOptions = {{
    {kCorrectionOptions[0], "false", "lit per fragment, the normal not yet normalised there",
     [](const Composition& c) {
       return c.lit() && c.lighting == EvaluatedPer::kFragment &&
              (c.normal.normalize == NormalizeAt::kVertex ||
               c.normal.normalize == NormalizeAt::kNone);
     }},
    {kCorrectionOptions[1], "false", "a specular and a diffuse term, ungated",
     [](const Composition& c) {
       return c.specular.form != SpecularForm::kNone && c.diffuse.form != DiffuseForm::kNone &&
              !c.specular.gate;
     }},
    {kCorrectionOptions[2], "clip", "a fog", [](const Composition& c) { return c.fog.has_value(); }},
    {kCorrectionOptions[3], "model_view", "normal.matrix = \"mat3(model_view)\"",
     [](const Composition& c) { return c.lit() && c.normal.transform != NormalMatrix::kUniform; }},
    {kCorrectionOptions[4], "object_position", "a point light with light.surface = \"object\"",
     [](const Composition& c) {
       return c.light.kind == LightVector::kPoint && c.light.surface == Surface::kObject;
     }},
}};

/// Each Correction's row, in Correction order.
constexpr std::array<CorrectionInfo, 6> kCorrections = {{
    {0, "true",
     [](Composition& c) {
       c.normal.normalize =
           c.normal.normalize == NormalizeAt::kVertex ? NormalizeAt::kBoth : NormalizeAt::kFragment;
     }},
    {0, "fragment_only", [](Composition& c) { c.normal.normalize = NormalizeAt::kFragment; }},
    {1, "true", [](Composition& c) { c.specular.gate = true; }},
    {2, "eye", [](Composition& c) { c.fog->space = FogSpace::kEye; }},
    {3, "inverse_transpose",
     [](Composition& c) { c.normal.transform = NormalMatrix::kInverseTranspose; }},
    {4, "eye_position", [](Composition& c) { c.light.surface = Surface::kEye; }},
}};

const CorrectionInfo& InfoOf(Correction correction) {
  return kCorrections[static_cast<std::size_t>(correction)];
}

const OptionInfo* OptionNamed(std::string_view option) {
  for (const OptionInfo& info : kOptions) {
    if (info.name == option) return &info;
  }
  return nullptr;
}

}  // namespace

std::string_view CorrectionOption(Correction correction) {
  return kOptions[InfoOf(correction).option].name;
}

std::string_view CorrectionValue(Correction correction) { return InfoOf(correction).value; }

std::vector<std::string_view> CorrectionChoices(std::string_view option) {
  std::vector<std::string_view> choices;
  const OptionInfo* info = OptionNamed(option);
  if (info == nullptr) return choices;
  choices.push_back(info->as_written);
  for (const CorrectionInfo& correction : kCorrections) {
    if (kOptions[correction.option].name == option) choices.push_back(correction.value);
  }
  return choices;
}

std::optional<Correction> CorrectionNamed(std::string_view option, std::string_view value) {
  for (std::size_t i = 0; i < kCorrections.size(); ++i) {
    if (kOptions[kCorrections[i].option].name == option && kCorrections[i].value == value) {
      return static_cast<Correction>(i);
    }
  }
  return std::nullopt;
}

std::optional<std::string> CorrectionMismatch(const Composition& composition,
                                              std::string_view option) {
  const OptionInfo* info = OptionNamed(option);
  if (info == nullptr) return "'" + std::string(option) + "' is no correction";
  if (info->corrects(composition)) return std::nullopt;
  return "reference model '" + composition.name + "' has no part " + std::string(option) +
         " corrects (" + std::string(info->needs) + ")";
}

CorrectionSet::CorrectionSet(std::initializer_list<Correction> corrections) {
  for (const Correction correction : corrections) Set(correction);
}

CorrectionSet& CorrectionSet::Set(Correction correction) {
  Clear(CorrectionOption(correction));
  bits_ |= Bit(correction);
  return *this;
}

CorrectionSet& CorrectionSet::Clear(std::string_view option) {
  for (std::size_t i = 0; i < kCorrections.size(); ++i) {
    if (kOptions[kCorrections[i].option].name == option) bits_ &= ~Bit(static_cast<Correction>(i));
  }
  return *this;
}

std::vector<Correction> CorrectionSet::Items() const {
  std::vector<Correction> items;
  for (std::size_t i = 0; i < kCorrections.size(); ++i) {
    if (Has(static_cast<Correction>(i))) items.push_back(static_cast<Correction>(i));
  }
  return items;
}

Result<Composition> Corrected(Composition composition, const CorrectionSet& corrections) {
  for (const Correction correction : corrections.Items()) {
    if (std::optional<std::string> mismatch =
            CorrectionMismatch(composition, CorrectionOption(correction))) {
      return Fail(*std::move(mismatch));
    }
  }
  for (const Correction correction : corrections.Items()) InfoOf(correction).apply(composition);
  return composition;
}

}  // namespace shadecheck::reference
