#include "harness/cli/mutate_command.h"

#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/compile/compiler.h"
#include "harness/mutate/mutation_report.h"
#include "harness/mutate/mutation_run.h"
#include "harness/mutate/mutator.h"
#include "harness/render/renderer.h"
#include "harness/runner/runner.h"
#include "harness/session/folder_lock.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

std::string Summary(const MutationResult& result) {
  const auto score = result.Score();
  char percent[32] = "n/a";
  if (score) std::snprintf(percent, sizeof percent, "%.1f%%", *score * 100.0);
  std::string counts;
  for (const MutantStatusInfo& info : kMutantStatuses) {
    const int count = result.Count(info.status);
    if (count == 0 && !info.counted_when_none) continue;
    counts += (counts.empty() ? "" : ", ") + std::to_string(count) + " " + std::string(info.name);
  }
  return result.shader + ": " + counts + " of " + std::to_string(result.outcomes.size()) +
         ": score " + percent;
}

std::string MutantLine(const MutantOutcome& outcome) {
  const Mutant& m = outcome.mutant;
  std::string line = "  " + std::string(MutantStatusName(outcome.status)) + "  " + m.file + ":" +
                     std::to_string(m.line) + ":" + std::to_string(m.column) + "  " + m.op + "  " +
                     m.description;
  if (outcome.gap) line += "\n    " + outcome.gap->Hint();
  return line;
}

// `mutate --per-case` for one shader: its cases' kills, a line each, into `report`; the exit
// code.
int PrintKillsPerCase(const Suite& suite, const std::string& shader, const Compiler& compiler,
                      Renderer& renderer, MutationReport& report) {
  auto mutants = ShaderMutants(suite, shader, CheckOperatorNames());
  if (!mutants) return PrintError(Labelled(mutants.error()));
  auto kills = KillsPerCase(suite, shader, *mutants, compiler, renderer);
  if (!kills) return PrintError(Labelled(kills.error()));
  std::set<std::string> informational;
  for (const CaseSpec& spec : suite.cases) {
    if (spec.informational) informational.insert(spec.id);
  }
  int exit_code = kExitPass;
  ShaderKills reported{shader, static_cast<int>(mutants->size()), {}, {}};
  std::cout << shader << ": mutants each case fails, of " << mutants->size() << "\n";
  for (const CaseKills& k : *kills) {
    char count[16];
    std::snprintf(count, sizeof count, "%5d", k.killed);
    std::string line = std::string("  ") + count + "  " + k.id;
    if (informational.contains(k.id)) {
      line += "  (informational: points = 0)";
    } else if (k.killed == 0) {
      line += "  tests nothing: no mutant fails it";
      exit_code = kExitFail;
    }
    std::cout << line << "\n";
    reported.informational.push_back(informational.contains(k.id));
  }
  std::cout << std::flush;
  reported.cases = std::move(*kills);
  report.per_case.push_back(std::move(reported));
  return exit_code;
}

}  // namespace

void AddMutateCommand(CLI::App& app, MutateArgs& args) {
  CLI::App* mutate = app.add_subcommand(
      "mutate", "Mutation check: run each shader's cases on mutants of it and score the kills");
  mutate->add_option("--shader", args.shader, "Only this shader (default: every one with cases)");
  AddSuiteOptions(*mutate, args.suite);
  mutate->add_option("--renderer", args.renderer, kRendererHelp)
      ->check(CLI::IsMember(RendererNames()));
  mutate
      ->add_option("--min-score", args.min_score,
                   "Exit 1 if a shader's score (0..1, killed / scored) is below this")
      ->check(CLI::Range(0.0, 1.0));
  mutate->add_flag("--per-case", args.per_case,
                   "Run every case on every mutant and print how many mutants each case fails; "
                   "exit 1 if a case with points fails none");
  mutate->add_option("--report-dir", args.report_dir,
                     "Also write the check's results to mutation.json in this folder "
                     "(docs/report.md#mutationjson); default: no file");
  // The check's operators, then the feedback's only under their own heading.
  const auto check = CheckOperatorNames();
  std::string operators = "Operators:";
  std::string feedback_only =
      "\nOperators of students' mistakes, for grade's feedback only (not run by mutate):";
  for (const auto& op : MutationOperators()) {
    const bool checked = std::find(check.begin(), check.end(), op->name()) != check.end();
    (checked ? operators : feedback_only) +=
        "\n  " + std::string(op->name()) + ": " + std::string(op->summary());
  }
  mutate->footer(operators + feedback_only);
}

int RunMutateCommand(const MutateArgs& args) {
  auto loaded = LoadSuite(WithSuiteVariable(args.suite), {});
  if (!loaded) return PrintError(loaded.error());
  Suite suite = std::move(*loaded);
  std::string case_dir;  // the case folders, for messages
  for (const SuitePart& part : suite.parts) {
    case_dir += (case_dir.empty() ? "" : " or ") + part.cases.string();
  }

  std::vector<std::string> shaders = ShadersWithCases(suite);
  if (!args.shader.empty()) {
    if (!suite.bindings.contains(args.shader)) {
      std::string known;
      for (const auto& [name, binding] : suite.bindings)
        known += (known.empty() ? "" : ", ") + name;
      return PrintError(
          Error{"error: unknown shader '" + args.shader + "' (known: " + known + ")"});
    }
    if (std::find(shaders.begin(), shaders.end(), args.shader) == shaders.end()) {
      return PrintError(
          Error{"error: shader '" + args.shader + "' has no cases under " + case_dir});
    }
    shaders = {args.shader};
  }
  if (shaders.empty()) return PrintError(Error{"error: no cases under " + case_dir});

  // As run's: one writer per folder, locked before anything runs.
  std::optional<FolderLock> lock;
  if (!args.report_dir.empty()) {
    auto acquired = FolderLock::Acquire(args.report_dir);
    if (!acquired) return PrintError(acquired.error());
    lock.emplace(std::move(*acquired));
  }
  auto renderer = CreateRenderer(args.renderer);
  if (!renderer) return PrintError(Labelled(renderer.error()));
  const Compiler compiler;
  MutationReport report;
  report.environment = Environment{(*renderer)->name(),        FrontendsName({Frontend::kSpirv}),
                                   (*renderer)->gl_renderer(), (*renderer)->gl_version(),
                                   Compiler::GlslangVersion(), Compiler::SpirvToolsVersion()};
  int exit_code = kExitPass;
  for (const std::string& shader : shaders) {
    if (args.per_case) {
      exit_code =
          std::max(exit_code, PrintKillsPerCase(suite, shader, compiler, **renderer, report));
      continue;
    }
    auto result = MutateShader(suite, shader, compiler, **renderer);
    if (!result) {  // the other shaders are still checked
      exit_code = std::max(exit_code, PrintError(Labelled(result.error())));
      continue;
    }
    std::cout << Summary(*result) << "\n";
    for (const MutantStatusInfo& listed : kMutantStatuses) {
      if (!listed.listed) continue;
      for (const MutantOutcome& outcome : result->outcomes) {
        if (outcome.status == listed.status) std::cout << MutantLine(outcome) << "\n";
      }
    }
    std::cout << std::flush;
    const auto score = result->Score();
    if (score && *score < args.min_score) exit_code = std::max(exit_code, kExitFail);
    report.shaders.push_back(std::move(*result));
  }
  if (!args.report_dir.empty()) {
    if (auto written = WriteMutationReport(report, args.report_dir); !written) {
      return PrintError(Labelled(written.error()));
    }
    std::cout << "report: " << (fs::path(args.report_dir) / kMutationReportFile).string() << "\n";
  }
  return exit_code;
}

}  // namespace shadecheck
