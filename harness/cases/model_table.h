// A binding file's [model] table: a lighting formula composed from docs/models.md's vocabulary.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/result.h"
#include "reference/composition.h"

namespace shadecheck {

/// The composition the [model] table `model` of binding file `path` writes, named `name` (the
/// shader's). Unknown keys and values, uniforms [uniforms] does not bind (`bound`), and parts the
/// terms cannot express (reference::CheckComposition) are errors at their file:line:col.
Result<reference::Composition> ReadModelTable(
    const std::string& path, const toml::table& model, const std::string& name,
    const std::map<std::string, std::string, std::less<>>& bound);

/// What one key of the [model] vocabulary may be set to: a word of a fixed set, a boolean or a
/// number. A search over one-key changes of a table (harness/runner/binding_doctor.h) tries them.
struct ModelKeyValues {
  std::string_view part;                // "" for [model]'s own keys, else the part: "specular"
  std::string_view key;                 // "shininess"
  std::vector<std::string_view> words;  // its words; empty for a boolean or a number
  bool boolean = false;                 // true or false
};

/// Every key of docs/models.md's vocabulary that takes a word of a fixed set, a boolean or a
/// number, in the order the reader reads them; the words are the reader's own.
const std::vector<ModelKeyValues>& ModelKeyVocabulary();

}  // namespace shadecheck
