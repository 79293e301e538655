// Reads a shader model's uniforms by name and GLSL type, and its options, keeping the first
// failure.
#pragma once

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "core/result.h"
#include "core/value.h"
#include "reference/effects.h"
#include "reference/model.h"

namespace shadecheck::reference {

/// Looks up uniforms and options for the model `model`; a missing or mistyped uniform records the
/// error "reference model 'M' needs uniform 'N' (type)" (the first such) and reads as zero.
class UniformReader {
 public:
  /// Reads from `uniforms`, which must outlive the reader, and a copy of `options`; `model` names
  /// the model in errors.
  UniformReader(std::string_view model, const ValueMap& uniforms, const ModelOptions& options = {});

  /// The float uniform `name`.
  double Float(std::string_view name);
  /// The int uniform `name`.
  int Int(std::string_view name);
  /// The vec3 uniform `name`.
  glm::dvec3 Vec3(std::string_view name);
  /// The vec4 uniform `name`.
  glm::dvec4 Vec4(std::string_view name);
  /// The mat3 uniform `name`, column-major.
  glm::dmat3 Mat3(std::string_view name);
  /// The mat4 uniform `name`, column-major.
  glm::dmat4 Mat4(std::string_view name);

  /// The index in `choices` of option `name`'s value; the first choice is the default, taken when
  /// the option is not given. Another value records the error "option 'N' of reference model 'M'
  /// takes "a" or "b", not "v"" (the first such) and reads as 0.
  int Choice(std::string_view name, std::initializer_list<std::string_view> choices);
  /// The option `name` taking "false" (the default) or "true".
  bool Flag(std::string_view name);

  /// The effects to simulate, as MakeModel passes them (option kEffectsOption, every effect
  /// when absent); a name that is not an effect records an error.
  EffectSet Effects();

  /// The first failure: an option's bad value, else an option given but never read by Choice or
  /// Flag ("reference model 'M' has no option 'N' (options: a, b)"), else a uniform's failed read.
  std::optional<Error> error() const;

 private:
  /// The uniform `name` if it exists with type `type`, else a zero Value of that type.
  Value Read(std::string_view name, ValueType type);

  std::string model_;
  const ValueMap& uniforms_;
  ModelOptions options_;
  std::set<std::string, std::less<>> known_options_;  // the names Choice and Flag were asked for
  std::optional<Error> option_error_;
  std::optional<Error> uniform_error_;
};

}  // namespace shadecheck::reference
