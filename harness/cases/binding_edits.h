// One-key changes of a binding file's formula: the bindings a search tries when a suite's own
// shader fails its cases, to find the key that does not describe the shader
// (harness/runner/binding_doctor.h).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/cases/binding.h"

namespace shadecheck {

/// One key of a binding file's [model] table set to another value, and the binding it gives.
struct BindingEdit {
  std::string key;    // as the file writes it: "[model.specular] shininess"
  std::string value;  // the new value as TOML writes it: 32, "sum"
  std::string was;    // the value it replaces as TOML writes it; empty when the key is not written
  SourcePos where;    // the key, else the table it would go in
  ShaderBinding binding;
};

/// Every binding one key of `binding`'s [model] table away that still loads, in
/// ModelKeyVocabulary's order: each key of the table's parts set to each other word or boolean,
/// each number key to each of `numbers` (as a shader writes them: "32", "0.5") that is another
/// float. None for a binding without a table of its own (`model = "point"`). Only the formula is
/// changed: [uniforms] and [attributes] feed the GPU and the reference alike, so another binding
/// of theirs changes the scene, not whether the formula describes the shader. Fails when the file
/// no longer parses.
Result<std::vector<BindingEdit>> OneKeyEdits(const ShaderBinding& binding,
                                             std::span<const std::string> numbers);

}  // namespace shadecheck
