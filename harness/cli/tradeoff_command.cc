#include "harness/cli/tradeoff_command.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/compile/compiler.h"
#include "harness/mutate/mutation_run.h"
#include "harness/process/folders.h"
#include "harness/render/renderer.h"
#include "harness/tradeoff/harness_cost.h"
#include "harness/tradeoff/outputs.h"
#include "harness/tradeoff/plot.h"
#include "harness/tradeoff/sweep.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// The output folder when no --out is given, in the working directory as the report folder is.
constexpr const char* kDefaultOut = "shadecheck-tradeoff";

// The shaders --quick measures the harness's cost on: the smallest alone; without --quick every
// shader with cases is measured (docs/tradeoff.md gives the times of both).
const std::vector<std::string> kQuickCostShaders = {"flat"};
// At least 3 rounds so that one disturbed round cannot move a median, and at least 2 renders
// each so that a point has 6 samples or more; the upper limits keep a typo from running for days.
constexpr int kMinRounds = 3;
constexpr int kMaxRounds = 100;
constexpr int kMinRepetitions = 2;
constexpr int kMaxRepetitions = 1000;

void WarnNoGnuplot(const std::string& what) {
  std::cerr << "warning: gnuplot not found on PATH: " << what << "; install it with `"
            << tradeoff::kGnuplotInstall << "`\n";
}

std::string Command(const TradeoffArgs& args) {
  std::string command = "build/shadecheck tradeoff";
  if (args.quick) command += " --quick";
  if (args.threads != 1) command += " --threads " + std::to_string(args.threads);
  if (args.rounds != TradeoffArgs{}.rounds) command += " --rounds " + std::to_string(args.rounds);
  if (args.repetitions != TradeoffArgs{}.repetitions)
    command += " --repetitions " + std::to_string(args.repetitions);
  if (!args.harness_cost) command += " --no-harness-cost";
  if (!args.out.empty()) command += " --out " + args.out;
  return command;
}

}  // namespace

void AddTradeoffCommand(CLI::App& app, TradeoffArgs& args) {
  CLI::App* tradeoff = app.add_subcommand(
      "tradeoff",
      "Accuracy against time: shading models against the ideal image, and the harness's own "
      "accuracy against the mutants it misses");
  tradeoff->add_option("--out", args.out, "Output folder (default: ./shadecheck-tradeoff)");
  tradeoff->add_flag("--quick", args.quick,
                     "Three points at 128x128 and one shader's mutation check (seconds)");
  tradeoff->add_option("--threads", args.threads, "LP_NUM_THREADS for llvmpipe (default 1)")
      ->check(CLI::Range(0, 64));
  tradeoff
      ->add_option("--rounds", args.rounds,
                   "Passes over the whole grid, each timing every point (default 5)")
      ->check(CLI::Range(kMinRounds, kMaxRounds));
  tradeoff
      ->add_option("--repetitions", args.repetitions,
                   "Timed renders per point in each round (default 2); a time is the median of "
                   "all rounds' renders")
      ->check(CLI::Range(kMinRepetitions, kMaxRepetitions));
  tradeoff->add_flag("!--no-harness-cost", args.harness_cost,
                     "Skip measuring the harness's own accuracy (the mutation check)");
}

int RunTradeoffCommand(const TradeoffArgs& args) {
  // llvmpipe reads its thread count when the context is created: fix it before.
  setenv("LP_NUM_THREADS", std::to_string(args.threads).c_str(), 1);
  auto loaded = LoadSuite({}, {});
  if (!loaded) return PrintError(loaded.error());
  auto renderer = CreateOsMesaRenderer();
  if (!renderer) return PrintError(Labelled(renderer.error()));
  const Compiler compiler;

  const std::optional<fs::path> gnuplot = tradeoff::FindGnuplot();
  if (!gnuplot) WarnNoGnuplot("the tables will be written without the plot");

  tradeoff::SweepOptions options;
  options.points = tradeoff::DefaultSweepPoints(args.quick);
  options.rounds = args.rounds;
  options.repetitions = args.repetitions;
  std::cout << "LP_NUM_THREADS=" << args.threads << ", median of " << args.rounds * args.repetitions
            << " renders per point (" << args.rounds << " rounds of " << args.repetitions << ")\n";
  // The shading models as intended: the corrected variants where the lecture's have a defect
  // (docs/lecture-defects.md), the lecture's elsewhere.
  auto project = ProjectDir();
  if (!project) return PrintError(project.error());
  const fs::path shaders = *project / "shaders";
  auto corrected = LoadSuite({}, {(shaders / "fixed").string(), shaders.string()});
  if (!corrected) return PrintError(corrected.error());
  auto sweep = tradeoff::RunSweep(
      *corrected, options, compiler, **renderer, [](const tradeoff::SweepRow& row) {
        std::printf("%-12s %5d² %3dx%-3d  %8.3f ms  rmse %.3g  max %.3g\n", row.shader.c_str(),
                    row.size, row.tessellation, row.tessellation, row.render_seconds * 1000.0,
                    row.error.rmse, row.error.max_abs);
        std::fflush(stdout);
      });
  if (!sweep) return PrintError(Labelled(sweep.error()));

  std::vector<tradeoff::VariantCost> costs;
  if (args.harness_cost) {
    const std::vector<std::string> cost_shaders =
        args.quick ? kQuickCostShaders : ShadersWithCases(*loaded);
    auto measured = tradeoff::MeasureHarnessCost(
        *loaded, cost_shaders, tradeoff::DefaultVariants(), compiler, **renderer,
        [](const tradeoff::VariantCost& cost) {
          std::printf("%-30s suite %.3g s  mutate %.3g s  missed %d of %d\n", cost.variant.c_str(),
                      cost.suite_seconds, cost.mutate_seconds, cost.missed, cost.scored);
          std::fflush(stdout);
        });
    if (!measured) return PrintError(Labelled(measured.error()));
    costs = std::move(*measured);
  }

  const fs::path out = fs::path(args.out.empty() ? kDefaultOut : args.out);
  tradeoff::RunNotes notes{Command(args),
                           args.threads,
                           args.rounds,
                           args.repetitions,
                           (*renderer)->gl_renderer(),
                           (*renderer)->gl_version()};
  const auto plot = tradeoff::WriteOutputs(out, *sweep, options.shaders, costs, notes, gnuplot);
  if (!plot) return PrintError(Labelled(plot.error()));
  std::cout << "wrote " << (out / "index.md").string() << "\n";
  // The measurements are complete without the plot, and tradeoff.gp draws it later: a warning,
  // not a failure (docs/tradeoff.md).
  if (*plot == tradeoff::Plot::kNoGnuplot) {
    WarnNoGnuplot(
        "wrote the tables, tradeoff.dat and tradeoff.gp but no plot; draw it later with "
        "`gnuplot tradeoff.gp` in " +
        out.string());
  }
  return kExitPass;
}

}  // namespace shadecheck
