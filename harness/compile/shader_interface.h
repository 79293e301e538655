// What a linked program exposes, read from glslang's reflection and the SPIR-V itself; the
// renderer sets uniforms and attributes from this alone (SPIR-V programs carry no names in GL).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/value.h"

namespace shadecheck {

/// A uniform in the default block, or a member of a uniform block.
struct UniformInfo {
  std::string name;              // as reflected ("LightColor", "mv_matrix")
  std::optional<ValueType> type;  // nullopt: a type shadecheck cannot set (samplers, arrays, ...)
  std::string type_name;          // GLSL spelling, also for unsupported types
  int location = -1;              // default-block uniforms: the location assigned at link time
  int block = -1;                 // index into ShaderInterface::blocks, or -1
  int offset = -1;                // block members: std140 byte offset
  std::optional<Value> initializer;  // `uniform vec3 x = vec3(1.0);` keeps its value
};

/// A uniform block laid out std140.
struct UniformBlockInfo {
  std::string name;  // block name ("constants")
  int binding = -1;  // assigned at link time
  int size = 0;      // bytes
};

/// A vertex shader input.
struct InputInfo {
  std::string name;
  std::optional<ValueType> type;
  std::string type_name;
  int location = -1;
};

/// The reflected interface of a linked vertex + fragment program.
struct ShaderInterface {
  std::vector<UniformInfo> uniforms;  // sorted by name
  std::vector<UniformBlockInfo> blocks;
  std::vector<InputInfo> inputs;  // sorted by location

  /// The uniform called `name`, or nullptr.
  const UniformInfo* FindUniform(std::string_view name) const;
  /// The vertex input called `name`, or nullptr.
  const InputInfo* FindInput(std::string_view name) const;
};

}  // namespace shadecheck
