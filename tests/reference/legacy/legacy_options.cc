#include "tests/reference/legacy/legacy_options.h"

#include <cstddef>

namespace shadecheck::reference::legacy {

ModelOptions OptionsOf(const CorrectionSet& corrections) {
  ModelOptions options;
  for (const Correction correction : corrections.Items()) {
    options.emplace(CorrectionOption(correction), CorrectionValue(correction));
  }
  return options;
}

UniformReader::UniformReader(std::string_view model, const ValueMap& uniforms,
                             const ModelOptions& options)
    : reference::UniformReader(model, uniforms), model_(model), options_(options) {}

int UniformReader::Choice(std::string_view name, std::initializer_list<std::string_view> choices) {
  known_options_.emplace(name);
  const auto given = options_.find(name);
  if (given == options_.end()) return 0;
  int index = 0;
  for (const std::string_view choice : choices) {
    if (given->second == choice) return index;
    ++index;
  }
  if (!option_error_) {
    std::string takes;
    std::size_t i = 0;
    for (const std::string_view choice : choices) {
      if (i > 0) takes += i + 1 == choices.size() ? " or " : ", ";
      takes += "\"" + std::string(choice) + "\"";
      ++i;
    }
    option_error_ = Error{"option '" + std::string(name) + "' of reference model '" + model_ +
                          "' takes " + takes + ", not \"" + given->second + "\""};
  }
  return 0;
}

bool UniformReader::Flag(std::string_view name) { return Choice(name, {"false", "true"}) == 1; }

EffectSet UniformReader::Effects() {
  known_options_.emplace(kEffectsOption);
  const auto given = options_.find(kEffectsOption);
  if (given == options_.end()) return EffectSet::All();
  EffectSet effects;
  std::string_view rest = given->second;
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view name = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    if (name.empty()) continue;
    if (const std::optional<Effect> effect = EffectNamed(name)) {
      effects.Add(*effect);
    } else if (!option_error_) {
      option_error_ =
          Error{"reference model '" + model_ + "' has no effect '" + std::string(name) + "'"};
    }
  }
  return effects;
}

std::optional<Error> UniformReader::error() const {
  if (option_error_) return option_error_;
  for (const auto& [name, value] : options_) {
    if (known_options_.contains(name)) continue;
    std::string known;
    for (const std::string& option : known_options_) {
      if (option == kEffectsOption) continue;  // reserved for MakeModel
      if (!known.empty()) known += ", ";
      known += option;
    }
    if (known.empty()) known = "none";
    return Error{"reference model '" + model_ + "' has no option '" + name +
                 "' (options: " + known + ")"};
  }
  return reference::UniformReader::error();
}

}  // namespace shadecheck::reference::legacy
