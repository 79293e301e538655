// `shadecheck explain CASE_ID --pixel X,Y`: the reference's values at one pixel, with their
// bands, beside what the shader wrote there.
#pragma once

#include <string>
#include <vector>

#include "harness/cases/suite.h"

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck explain`.
struct ExplainArgs {
  std::string case_id;               // as reports print it
  std::string pixel;                 // "X,Y", row 0 at the bottom
  std::string renderer = "osmesa";  // a name CreateRenderer knows
  SuiteChoice suite;                // --suite, --cases (harness/cases/suite.h)
  std::vector<std::string> shaders;  // shader folders, first wins; empty: the project's shaders/
};

/// Adds the `explain` subcommand to `app`; parsing fills `args`.
void AddExplainCommand(CLI::App& app, ExplainArgs& args);

/// Prints the explanation. Exit code 0 when the pixel passes, 1 when it fails, 2 on bad input.
int RunExplainCommand(const ExplainArgs& args);

}  // namespace shadecheck
