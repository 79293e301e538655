#include "harness/results/environment.h"

#include <utility>

namespace shadecheck {

std::optional<std::string> EnvironmentDifference(const Environment& journal,
                                                 const Environment& here,
                                                 std::string_view recorded_as,
                                                 std::string_view here_as) {
  if (journal.backend.empty() && journal.renderer.empty() && journal.glslang_version.empty()) {
    return "the journal records no renderer or compiler";
  }
  const std::pair<const char*, std::string Environment::*> kFields[] = {
      {"back end", &Environment::backend},
      {"front end", &Environment::frontend},
      {"renderer", &Environment::renderer},
      {"GL version", &Environment::gl_version},
      {"glslang", &Environment::glslang_version},
      {"SPIRV-Tools", &Environment::spirv_tools_version},
  };
  std::string differences;
  for (const auto& [name, field] : kFields) {
    if (journal.*field == here.*field) continue;
    if (!differences.empty()) differences += "; ";
    differences += std::string(name) + " '" + journal.*field + "' " + std::string(recorded_as) +
                   ", '" + here.*field + "' " + std::string(here_as);
  }
  if (differences.empty()) return std::nullopt;
  return differences;
}

}  // namespace shadecheck
