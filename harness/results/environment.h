// The parts a verdict was reached with, recorded in every report and journal.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace shadecheck {

/// Versions of the parts under test, recorded in every report.
struct Environment {
  std::string backend;     // Renderer::name(): "osmesa"
  std::string frontend;    // "spirv", "glsl", or "spirv+glsl" (`--frontend both`)
  std::string renderer;    // GL_RENDERER
  std::string gl_version;  // GL_VERSION (contains Mesa's version)
  std::string glslang_version;
  std::string spirv_tools_version;

  bool operator==(const Environment&) const = default;
};

/// What differs between the environment a journal records and `here`, the one this machine
/// runs ("renderer 'softpipe' in the journal, 'llvmpipe (LLVM 15.0.6, 256 bits)' here", "the
/// journal records no renderer or compiler"), or nothing when they are the same: a resumed run
/// may only add cases judged by the same parts as the journal's. `recorded_as` and `here_as`
/// name the two sides in the message.
std::optional<std::string> EnvironmentDifference(const Environment& journal,
                                                 const Environment& here,
                                                 std::string_view recorded_as = "in the journal",
                                                 std::string_view here_as = "here");

}  // namespace shadecheck
