// What one run reads: the shaders' binding files and the cases, in run order.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"

namespace shadecheck {

/// The shaders and cases of one run.
struct Suite {
  std::map<std::string, ShaderBinding, std::less<>> bindings;  // by shader name
  std::filesystem::path shader_sources;  // folder the .vert/.frag files are read from
  std::vector<std::filesystem::path> fallback_sources;  // searched in order for files it lacks
  std::vector<CaseSpec> cases;                          // in run order
};

}  // namespace shadecheck
