// `shadecheck mutate`: the mutation check of the cases (harness/mutate/mutation_run.h).
#pragma once

#include <string>

#include "harness/cases/suite.h"

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck mutate`.
struct MutateArgs {
  std::string shader;               // empty: every shader that has cases
  std::string renderer = "osmesa";  // a name CreateRenderer knows
  SuiteChoice suite;                // --suite, --cases (harness/cases/suite.h)
  double min_score = 0.0;           // 0..1: exit 1 if a shader scores below it; 0 never fails
  bool per_case = false;            // every case on every mutant: how many each case kills
  std::string report_dir;           // --report-dir: write mutation.json there; empty: no file
};

/// Adds the `mutate` subcommand to `app`; parsing fills `args`.
void AddMutateCommand(CLI::App& app, MutateArgs& args);

/// Runs the check; prints per shader `NAME: K killed, S survived, E equivalent, B stillborn of
/// N: score P%` (with `, G equivalent on these cases only` after the survivors when there are
/// any) and one line per survivor and equivalent mutant, a mutant equivalent on these cases only
/// followed by its hint; with args.per_case, instead a line per case, `  K  ID` (K: the mutants
/// it fails), and `  0  ID  tests nothing: ...` for a case with points that fails none. With
/// args.report_dir, locks that folder first and writes its mutation.json last (then prints
/// `report: PATH`). Exit code: 0, 1 if a shader scores below args.min_score or (with per_case) a
/// case with points tests nothing, 2 on bad input or when the report cannot be written.
int RunMutateCommand(const MutateArgs& args);

}  // namespace shadecheck
