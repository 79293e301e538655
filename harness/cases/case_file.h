// Case files (cases/**/*.toml): a shader and a scene, optionally swept over parameters.
// The format is documented key by key in docs/cases.md.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/core/result.h"
#include "harness/core/value.h"
#include "harness/scene/scene.h"

namespace shadecheck {

/// A uniform value a case sets by name, overriding its binding.
struct UniformOverride {
  Value value;  // type inferred from the TOML: integer -> kInt, float -> kFloat, array of n -> vecn/mat
  SourcePos where;
};

/// One runnable case: a sweep expands one file into several.
struct CaseSpec {
  std::string id;           // "directional/backlit" or "directional/backlit[material.shininess=8]"
  std::string shader;       // binding name
  std::string path;         // the case file, as found under the cases folder
  std::string description;  // free text from the file
  Scene scene;
  std::map<std::string, UniformOverride, std::less<>> overrides;
  std::vector<std::pair<std::string, std::string>> params;  // sweep parameter -> value as printed
};

/// Parses one case file against the known shaders.
Result<std::vector<CaseSpec>> LoadCaseFile(
    const std::filesystem::path& file, const std::filesystem::path& root,
    const std::map<std::string, ShaderBinding, std::less<>>& bindings);

/// Every `*.toml` under `dir` (recursively), cases sorted by id; the first bad file fails it all.
Result<std::vector<CaseSpec>> LoadCases(
    const std::filesystem::path& dir,
    const std::map<std::string, ShaderBinding, std::less<>>& bindings);

}  // namespace shadecheck
