// `shadecheck tradeoff`: accuracy against time, of the shading models (harness/tradeoff/sweep.h)
// and of the harness itself (harness/tradeoff/harness_cost.h).
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck tradeoff`.
struct TradeoffArgs {
  std::string out;           // output folder; empty: ./shadecheck-tradeoff
  bool quick = false;        // a few points and one shader's mutation check (the e2e test)
  int threads = 1;           // LP_NUM_THREADS for every render
  int rounds = 5;            // passes over the whole grid
  int repetitions = 2;       // timed renders per point per round (the median of all is kept)
  bool harness_cost = true;  // also measure the harness's own accuracy (the mutation check)
};

/// Adds the `tradeoff` subcommand to `app`; parsing fills `args`.
void AddTradeoffCommand(CLI::App& app, TradeoffArgs& args);

/// Runs the sweep and the harness cost, prints one line per measurement and writes the outputs
/// (harness/tradeoff/outputs.h). Exit code: 0, also without gnuplot (the tables are written, a
/// warning says how to install it); 2 on bad input or a failed stage.
int RunTradeoffCommand(const TradeoffArgs& args);

}  // namespace shadecheck
