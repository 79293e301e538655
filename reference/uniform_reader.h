// Reads a shader model's uniforms by name and GLSL type, keeping the first failure.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "core/result.h"
#include "core/value.h"

namespace shadecheck::reference {

/// Looks up uniforms for the model `model`; a missing or mistyped uniform records the
/// error "reference model 'M' needs uniform 'N' (type)" (the first such) and reads as zero.
class UniformReader {
 public:
  /// Reads from `uniforms`, which must outlive the reader; `model` names the model in errors.
  UniformReader(std::string_view model, const ValueMap& uniforms);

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

  /// The first uniform's failed read.
  std::optional<Error> error() const { return uniform_error_; }

 private:
  /// The uniform `name` if it exists with type `type`, else a zero Value of that type.
  Value Read(std::string_view name, ValueType type);

  std::string model_;
  const ValueMap& uniforms_;
  std::optional<Error> uniform_error_;
};

}  // namespace shadecheck::reference
