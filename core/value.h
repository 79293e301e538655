// A typed GLSL value held in double: uniforms, scene quantities and overrides all use it.
#pragma once

#include <array>
#include <map>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace shadecheck {

/// The GLSL types a lecture shader's uniforms and scene quantities take.
enum class ValueType { kFloat, kInt, kVec2, kVec3, kVec4, kMat3, kMat4 };

/// Number of scalar components of `type` (mat3: 9, mat4: 16).
int ComponentCount(ValueType type);
/// GLSL spelling of `type` ("vec3").
std::string_view TypeName(ValueType type);

/// A value of one GLSL type; matrices are column-major, as in GLSL and GLM.
struct Value {
  ValueType type = ValueType::kFloat;
  std::array<double, 16> v{};

  static Value Float(double x);
  static Value Int(int x);
  static Value Vec2(const glm::dvec2& x);
  static Value Vec3(const glm::dvec3& x);
  static Value Vec4(const glm::dvec4& x);
  static Value Mat3(const glm::dmat3& x);
  static Value Mat4(const glm::dmat4& x);

  glm::dvec3 AsVec3() const { return {v[0], v[1], v[2]}; }
  glm::dvec4 AsVec4() const { return {v[0], v[1], v[2], v[3]}; }
  glm::dmat3 AsMat3() const;
  glm::dmat4 AsMat4() const;

  /// The value as the GPU receives it: every component rounded to float (ints stay exact).
  Value RoundedToFloat() const;

  /// Same type and components (all 16, the unused ones zero).
  bool operator==(const Value&) const = default;
};

/// The value as GLSL writes it, each component the shortest float that reads back the same:
/// "vec3(0.9, 0.9, 0.1)", "128.0", "1".
std::string GlslSpelling(const Value& value);

/// Uniform (or scene quantity) values by name.
using ValueMap = std::map<std::string, Value, std::less<>>;

}  // namespace shadecheck
