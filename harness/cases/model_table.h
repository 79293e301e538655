// A binding file's [model] table: a lighting formula composed from docs/models.md's vocabulary.
#pragma once

#include <map>
#include <string>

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

}  // namespace shadecheck
