// Fuzz target: a submission's fragment shader, read as grade reads it (ReadStage, its #line
// directives blanked by the compiler) and compiled by glslang with the lecture's directional vertex stage.
#include <cstddef>
#include <cstdint>

#include "harness/compile/compiler.h"
#include "harness/compile/stage_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shadecheck;
  static const Compiler compiler;
  static const auto vertex = ReadStage((fuzz::Project() / "shaders" / "directional.vert").string());
  if (!vertex) return 0;
  const auto fragment = ReadStage(fuzz::WriteInput("submission/directional.frag", data, size).string());
  if (!fragment) return 0;
  if (const auto program = compiler.Compile(*vertex, *fragment)) {
    (void)UniformDeclarationLine(program->fragment_source, "LightColor");
  }
  return 0;
}
