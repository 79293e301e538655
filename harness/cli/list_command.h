// `shadecheck list`: the shaders and cases of the suite, as the markdown of docs/suite.md.
#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck list`.
struct ListArgs {
  std::string cases;  // case folder; empty: the project's cases/
};

/// Adds the `list` subcommand to `app`; parsing fills `args`.
void AddListCommand(CLI::App& app, ListArgs& args);

/// Prints the shaders and every case (id, expectation, description) as markdown. Exit code 0,
/// or 2 on bad input.
int RunListCommand(const ListArgs& args);

}  // namespace shadecheck
