// `shadecheck dump CASE_ID`: one case as data for other tools (bench/piglit/ writes piglit
// .shader_test files from it). Not in the README: bench/piglit/README.md documents it.
#pragma once

#include <string>
#include <vector>

#include "harness/cases/suite.h"

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck dump`.
struct DumpArgs {
  std::vector<std::string> case_ids;  // as reports print them
  SuiteChoice suite;                  // --suite, --cases (harness/cases/suite.h)
  int probes = 16;                    // probe pixels per case, on a grid
};

/// Adds the hidden `dump` subcommand to `app`; parsing fills `args`.
void AddDumpCommand(CLI::App& app, DumpArgs& args);

/// Prints one JSON object per line per case: its GLSL stages, the uniforms the program receives,
/// the vertex data of its triangles and the reference's value at up to `probes` pixels whose
/// band is decided. Exit code 0, or 2 on bad input.
int RunDumpCommand(const DumpArgs& args);

}  // namespace shadecheck
