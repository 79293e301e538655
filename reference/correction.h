// The corrections of the lecture's defects (docs/lecture-defects.md): each a typed edit of one
// part of a composition, switching the reference from a shader's literal semantics to the intended
// lighting. Files write them as `option = value` (a case's [reference], a binding's [corrections];
// docs/models.md#corrections); the harness reads them once, on load.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "reference/composition.h"

namespace shadecheck::reference {

/// One correction, in the order Corrected makes them.
enum class Correction : std::uint8_t {
  kRenormalizeNormal,       // renormalize_normal = "true": normal.normalize "vertex" -> "both"
  kNormalizeFragmentOnly,   // renormalize_normal = "fragment_only": it becomes "fragment"
  kGateSpecular,            // gate_specular = "true": specular.gate
  kFogSpaceEye,             // fog_space = "eye": fog.space "clip" -> "eye"
  kInverseTransposeNormal,  // normal_transform = "inverse_transpose": the scene's normal matrix
  kLightVectorFromEye,      // light_vector_from = "eye_position": light.surface "object" -> "eye"
};

/// The options the corrections are written with, each taking one part's corrections.
inline constexpr std::string_view kCorrectionOptions[] = {
    "renormalize_normal", "gate_specular", "fog_space", "normal_transform", "light_vector_from"};

/// The option `correction` is written with ("renormalize_normal").
std::string_view CorrectionOption(Correction correction);

/// The value it is written with ("fragment_only").
std::string_view CorrectionValue(Correction correction);

/// The values `option` takes, the one that leaves the part as written first ("false", "true",
/// "fragment_only"); empty for a name that is no option.
std::vector<std::string_view> CorrectionChoices(std::string_view option);

/// The correction `option = value` writes; nothing for any other pair, the first of
/// CorrectionChoices among them (it corrects nothing).
std::optional<Correction> CorrectionNamed(std::string_view option, std::string_view value);

/// Why `option` corrects nothing in `composition` ("reference model 'ambient' has no part
/// renormalize_normal corrects (...)"), or nothing when the composition has the part it edits.
std::optional<std::string> CorrectionMismatch(const Composition& composition,
                                              std::string_view option);

/// A set of corrections, at most one of each option (its values are alternatives).
class CorrectionSet {
 public:
  CorrectionSet() = default;
  /// The corrections, a later one in place of an earlier one of its option.
  CorrectionSet(std::initializer_list<Correction> corrections);

  bool Has(Correction correction) const { return (bits_ & Bit(correction)) != 0; }
  bool empty() const { return bits_ == 0; }
  /// Adds `correction` in place of its option's other value.
  CorrectionSet& Set(Correction correction);
  /// Drops `option`'s correction, if any.
  CorrectionSet& Clear(std::string_view option);
  /// The corrections, in Correction order.
  std::vector<Correction> Items() const;
  bool operator==(const CorrectionSet&) const = default;

 private:
  static constexpr std::uint32_t Bit(Correction correction) {
    return 1u << static_cast<std::uint32_t>(correction);
  }
  std::uint32_t bits_ = 0;
};

/// `composition` with `corrections` made, in Correction order; fails with the CorrectionMismatch
/// of the first whose part it lacks.
Result<Composition> Corrected(Composition composition, const CorrectionSet& corrections);

}  // namespace shadecheck::reference
