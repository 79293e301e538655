// `shadecheck list`: the shaders and cases of the suite, as the markdown of docs/suite.md.
#pragma once

#include <string>

#include "harness/cases/suite.h"
#include "harness/session/session.h"

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck list`.
struct ListArgs {
  SuiteChoice suite;        // --suite, --cases (harness/cases/suite.h)
  CaseSelection selection;  // --filter, --exclude
  bool ids = false;         // one id per line
  bool json = false;        // a JSON array, one object per case
};

/// Adds the `list` subcommand to `app`; parsing fills `args`.
void AddListCommand(CLI::App& app, ListArgs& args);

/// Prints the shaders and every selected case (id, expectation, description) as markdown, or the
/// ids alone, or JSON (docs/cases.md#listing-cases). Exit code 0, or 2 on bad input.
int RunListCommand(const ListArgs& args);

}  // namespace shadecheck
