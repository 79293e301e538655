// The retired per-shader models' options (tests/reference/legacy/): the lecture defects'
// corrections and the effects to simulate, which they took as strings where the compositions take
// a typed reference::Correction (reference/correction.h) and an EffectSet.
#pragma once

#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "core/result.h"
#include "core/value.h"
#include "reference/correction.h"
#include "reference/effects.h"
#include "reference/uniform_reader.h"

namespace shadecheck::reference::legacy {

/// Named switches ({"renormalize_normal", "true"}) and the effects (kEffectsOption).
using ModelOptions = std::map<std::string, std::string, std::less<>>;

/// The option through which MakeLegacyModel hands a model its effects (comma-separated names).
inline constexpr std::string_view kEffectsOption = "effects";

/// The option = value of each correction (CorrectionOption and CorrectionValue).
ModelOptions OptionsOf(const CorrectionSet& corrections);

/// A UniformReader that also reads a model's options, keeping the first failure.
class UniformReader : public reference::UniformReader {
 public:
  /// Reads from `uniforms`, which must outlive the reader, and a copy of `options`.
  UniformReader(std::string_view model, const ValueMap& uniforms, const ModelOptions& options = {});

  /// The index in `choices` of option `name`'s value; the first choice is the default, taken when
  /// the option is not given. Another value records the error "option 'N' of reference model 'M'
  /// takes "a" or "b", not "v"" (the first such) and reads as 0.
  int Choice(std::string_view name, std::initializer_list<std::string_view> choices);
  /// The option `name` taking "false" (the default) or "true".
  bool Flag(std::string_view name);

  /// The effects to simulate (option kEffectsOption, every effect when absent); a name that is
  /// not an effect records an error.
  EffectSet Effects();

  /// The first failure: an option's bad value, else an option given but never read by Choice or
  /// Flag ("reference model 'M' has no option 'N' (options: a, b)"), else a uniform's failed read.
  std::optional<Error> error() const;

 private:
  std::string model_;
  ModelOptions options_;
  std::set<std::string, std::less<>> known_options_;  // the names Choice and Flag were asked for
  std::optional<Error> option_error_;
};

}  // namespace shadecheck::reference::legacy
