#include "reference/uniform_reader.h"

#include <cstddef>

namespace shadecheck::reference {

UniformReader::UniformReader(std::string_view model, const ValueMap& uniforms,
                             const ModelOptions& options)
    : model_(model), uniforms_(uniforms), options_(options) {}

Value UniformReader::Read(std::string_view name, ValueType type) {
  const auto found = uniforms_.find(name);
  if (found != uniforms_.end() && found->second.type == type) return found->second;
  if (!uniform_error_) {
    uniform_error_ = Error{"reference model '" + model_ + "' needs uniform '" + std::string(name) +
                           "' (" + std::string(TypeName(type)) + ")"};
  }
  return Value{type, {}};
}

double UniformReader::Float(std::string_view name) { return Read(name, ValueType::kFloat).v[0]; }

int UniformReader::Int(std::string_view name) {
  return static_cast<int>(Read(name, ValueType::kInt).v[0]);
}

glm::dvec3 UniformReader::Vec3(std::string_view name) {
  return Read(name, ValueType::kVec3).AsVec3();
}

glm::dvec4 UniformReader::Vec4(std::string_view name) {
  return Read(name, ValueType::kVec4).AsVec4();
}

glm::dmat3 UniformReader::Mat3(std::string_view name) {
  return Read(name, ValueType::kMat3).AsMat3();
}

glm::dmat4 UniformReader::Mat4(std::string_view name) {
  return Read(name, ValueType::kMat4).AsMat4();
}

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
  return uniform_error_;
}

}  // namespace shadecheck::reference
