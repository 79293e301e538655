#include "core/value.h"

#include <charconv>

namespace shadecheck {

int ComponentCount(ValueType type) {
  switch (type) {
    case ValueType::kFloat:
    case ValueType::kInt:
      return 1;
    case ValueType::kVec2:
      return 2;
    case ValueType::kVec3:
      return 3;
    case ValueType::kVec4:
      return 4;
    case ValueType::kMat3:
      return 9;
    case ValueType::kMat4:
      return 16;
  }
  return 0;
}

std::string_view TypeName(ValueType type) {
  switch (type) {
    case ValueType::kFloat:
      return "float";
    case ValueType::kInt:
      return "int";
    case ValueType::kVec2:
      return "vec2";
    case ValueType::kVec3:
      return "vec3";
    case ValueType::kVec4:
      return "vec4";
    case ValueType::kMat3:
      return "mat3";
    case ValueType::kMat4:
      return "mat4";
  }
  return "?";
}

Value Value::Float(double x) { return Value{ValueType::kFloat, {x}}; }
Value Value::Int(int x) { return Value{ValueType::kInt, {static_cast<double>(x)}}; }
Value Value::Vec2(const glm::dvec2& x) { return Value{ValueType::kVec2, {x.x, x.y}}; }
Value Value::Vec3(const glm::dvec3& x) { return Value{ValueType::kVec3, {x.x, x.y, x.z}}; }
Value Value::Vec4(const glm::dvec4& x) { return Value{ValueType::kVec4, {x.x, x.y, x.z, x.w}}; }

Value Value::Mat3(const glm::dmat3& x) {
  Value out{ValueType::kMat3, {}};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out.v[c * 3 + r] = x[c][r];
  return out;
}

Value Value::Mat4(const glm::dmat4& x) {
  Value out{ValueType::kMat4, {}};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.v[c * 4 + r] = x[c][r];
  return out;
}

glm::dmat3 Value::AsMat3() const {
  glm::dmat3 m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = v[c * 3 + r];
  return m;
}

glm::dmat4 Value::AsMat4() const {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = v[c * 4 + r];
  return m;
}

Value Value::RoundedToFloat() const {
  Value out = *this;
  if (type == ValueType::kInt) return out;
  for (double& x : out.v) x = static_cast<double>(static_cast<float>(x));
  return out;
}

namespace {

// The shortest float spelling of `x` that reads back the same, with a point ("128.0").
std::string FloatSpelling(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(x));
  std::string out(buffer, ec == std::errc() ? end : buffer);
  if (out.find_first_of(".eEn") == std::string::npos) out += ".0";  // n: inf, nan
  return out;
}

}  // namespace

std::string GlslSpelling(const Value& value) {
  if (value.type == ValueType::kInt) return std::to_string(static_cast<long long>(value.v[0]));
  if (value.type == ValueType::kFloat) return FloatSpelling(value.v[0]);
  std::string out = std::string(TypeName(value.type)) + "(";
  for (int i = 0; i < ComponentCount(value.type); ++i) {
    out += (i > 0 ? ", " : "") + FloatSpelling(value.v[static_cast<std::size_t>(i)]);
  }
  return out + ")";
}

}  // namespace shadecheck
