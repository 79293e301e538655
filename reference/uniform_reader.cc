#include "reference/uniform_reader.h"

namespace shadecheck::reference {

UniformReader::UniformReader(std::string_view model, const ValueMap& uniforms)
    : model_(model), uniforms_(uniforms) {}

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

}  // namespace shadecheck::reference
