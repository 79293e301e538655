// GLSL to validated SPIR-V with glslang and SPIRV-Tools, for client OpenGL 4.5.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "harness/compile/shader_interface.h"
#include "harness/compile/stage_file.h"
#include "core/result.h"

namespace shadecheck {

/// A linked, validated program.
struct CompiledProgram {
  std::vector<std::uint32_t> vertex_spirv;
  std::vector<std::uint32_t> fragment_spirv;
  ShaderInterface interface;
  StageSource vertex_source;  // what it was compiled from (the GLSL front end compiles it again)
  StageSource fragment_source;
  // Every uniform the stages declare, used or not: default-block uniforms and the members of
  // uniform blocks, read from the SPIR-V (none without SPIR-V).
  std::set<std::string> declared_uniforms;
  // Why glslang's SPIR-V path refuses a source that parses and links as plain GLSL (a `uniform
  // bool`, `#version 150`): then there is no SPIR-V, the interface is reflected from the GLSL,
  // and the program loads through Mesa's GLSL front end only. Empty: SPIR-V as above.
  std::string spirv_refusal;
};

/// glslang's process-wide state lives as long as one of these; create one per process.
class Compiler {
 public:
  Compiler();
  ~Compiler();
  Compiler(const Compiler&) = delete;
  Compiler& operator=(const Compiler&) = delete;

  /// Parses both stages for OpenGL (SPIR-V 1.0), links them in one program, assigns locations
  /// and bindings across the program, emits and validates SPIR-V, and reflects the interface.
  /// Where that fails but both stages parse and link as plain GLSL, the program has no SPIR-V
  /// and says why (CompiledProgram::spirv_refusal); its vertex inputs and blocks get the lowest
  /// free locations and bindings, and no initialiser is read. Errors (the SPIR-V path's) read
  /// `PATH:LINE: error: glslang's message`, one line per diagnostic.
  Result<CompiledProgram> Compile(const StageSource& vertex, const StageSource& fragment) const;

  /// "glslang 12.0.0".
  static std::string GlslangVersion();
  /// SPIRV-Tools' version string.
  static std::string SpirvToolsVersion();

 private:
  Result<CompiledProgram> CompileThroughSpirv(const StageSource& vertex,
                                              const StageSource& fragment) const;
  Result<CompiledProgram> CompileAsPlainGlsl(const StageSource& vertex,
                                             const StageSource& fragment) const;
};

/// The 1-based line of `source` that declares uniform `name` (`uniform vec3 name ...`), the first
/// if several do; 0 if none does (a block member, or no such uniform).
int UniformDeclarationLine(const StageSource& source, std::string_view name);

}  // namespace shadecheck
