// A shader's binding file (shaders/NAME.toml): which scene quantity feeds which uniform.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

#include "core/mesh.h"
#include "core/result.h"
#include "core/value.h"
#include "reference/composition.h"
#include "reference/correction.h"

namespace shadecheck {

/// The quantity name that keeps a uniform at the shader's own initialiser value.
inline constexpr std::string_view kInitializer = "initializer";

/// What [uniforms] records for a uniform given a value in the binding (`objectColor = [1.0, 0.5,
/// 0.31]`): the value is in ShaderBinding::values.
inline constexpr std::string_view kBindingValue = "value";

/// The parsed binding file of one shader.
struct ShaderBinding {
  std::string name;           // shader name, the file's stem ("directional")
  std::string path;           // the binding file, as given
  std::filesystem::path folder;  // the folder it is in: its suite's shaders, sources by default
  std::string vertex_file;    // stage sources, relative to the shaders folder
  std::string fragment_file;
  // The lighting formula: a [model] table's composition, or a lecture model's by name
  // (`model = "directional"`); none: the shader's cases are golden.
  std::optional<reference::Composition> model;
  std::map<std::string, Attribute, std::less<>> attributes;  // vertex input -> mesh attribute
  // uniform -> quantity, kInitializer or kBindingValue
  std::map<std::string, std::string, std::less<>> uniforms;
  std::map<std::string, Value, std::less<>> values;  // the uniforms bound to kBindingValue
  std::map<std::string, SourcePos, std::less<>> uniform_pos;  // where each uniform was bound
  // The corrections of the lecture's defects in this shader (docs/lecture-defects.md), by option:
  // its alternative fixes in the order written (renormalize_normal: kRenormalizeNormal,
  // kNormalizeFragmentOnly). `grade` accepts any combination of them, one of each option.
  std::map<std::string, std::vector<reference::Correction>, std::less<>> corrections;
};

/// The name [attributes] gives `attribute` ("normal").
std::string_view AttributeName(Attribute attribute);

/// Parses one binding file; unknown keys, attributes and quantities are errors with line:col.
Result<ShaderBinding> LoadBinding(const std::filesystem::path& file);

/// Every `*.toml` binding file directly in `dir`, by shader name.
Result<std::map<std::string, ShaderBinding, std::less<>>> LoadBindings(
    const std::filesystem::path& dir);

}  // namespace shadecheck
