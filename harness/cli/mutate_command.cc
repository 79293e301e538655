#include "harness/cli/mutate_command.h"

#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/compile/compiler.h"
#include "harness/mutate/mutation_run.h"
#include "harness/mutate/mutator.h"
#include "harness/render/renderer.h"
#include "harness/runner/runner.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

std::string Summary(const MutationResult& result) {
  const auto score = result.Score();
  char percent[32] = "n/a";
  if (score) std::snprintf(percent, sizeof percent, "%.1f%%", *score * 100.0);
  return result.shader + ": " + std::to_string(result.Count(MutantStatus::kKilled)) + " killed, " +
         std::to_string(result.Count(MutantStatus::kSurvived)) + " survived, " +
         std::to_string(result.Count(MutantStatus::kEquivalent)) + " equivalent, " +
         std::to_string(result.Count(MutantStatus::kStillborn)) + " stillborn of " +
         std::to_string(result.outcomes.size()) + ": score " + percent;
}

std::string MutantLine(const MutantOutcome& outcome) {
  const Mutant& m = outcome.mutant;
  return "  " + std::string(MutantStatusName(outcome.status)) + "  " + m.file + ":" +
         std::to_string(m.line) + ":" + std::to_string(m.column) + "  " + m.op + "  " +
         m.description;
}

// `mutate --per-case` for one shader: its cases' kills, a line each; the exit code.
int PrintKillsPerCase(const Suite& suite, const std::string& shader, const Compiler& compiler,
                      Renderer& renderer) {
  auto mutants = ShaderMutants(suite, shader, CheckOperatorNames());
  if (!mutants) {
    std::cerr << "error: " << mutants.error().message << "\n";
    return kExitBadInput;
  }
  const auto kills = KillsPerCase(suite, shader, *mutants, compiler, renderer);
  if (!kills) {
    std::cerr << "error: " << kills.error().message << "\n";
    return kExitBadInput;
  }
  std::set<std::string> informational;
  for (const CaseSpec& spec : suite.cases) {
    if (spec.informational) informational.insert(spec.id);
  }
  int exit_code = kExitPass;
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
  }
  std::cout << std::flush;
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
  if (!loaded) {
    std::cerr << loaded.error().message << "\n";
    return kExitBadInput;
  }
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
      std::cerr << "error: unknown shader '" << args.shader << "' (known: " << known << ")\n";
      return kExitBadInput;
    }
    if (std::find(shaders.begin(), shaders.end(), args.shader) == shaders.end()) {
      std::cerr << "error: shader '" << args.shader << "' has no cases under " << case_dir << "\n";
      return kExitBadInput;
    }
    shaders = {args.shader};
  }
  if (shaders.empty()) {
    std::cerr << "error: no cases under " << case_dir << "\n";
    return kExitBadInput;
  }

  auto renderer = CreateRenderer(args.renderer);
  if (!renderer) {
    std::cerr << "error: " << renderer.error().message << "\n";
    return kExitBadInput;
  }
  const Compiler compiler;
  int exit_code = kExitPass;
  for (const std::string& shader : shaders) {
    if (args.per_case) {
      exit_code = std::max(exit_code, PrintKillsPerCase(suite, shader, compiler, **renderer));
      continue;
    }
    const auto result = MutateShader(suite, shader, compiler, **renderer);
    if (!result) {
      std::cerr << "error: " << result.error().message << "\n";
      exit_code = std::max(exit_code, kExitBadInput);
      continue;
    }
    std::cout << Summary(*result) << "\n";
    for (const MutantStatus listed : {MutantStatus::kSurvived, MutantStatus::kEquivalent}) {
      for (const MutantOutcome& outcome : result->outcomes) {
        if (outcome.status == listed) std::cout << MutantLine(outcome) << "\n";
      }
    }
    std::cout << std::flush;
    const auto score = result->Score();
    if (score && *score < args.min_score) exit_code = std::max(exit_code, kExitFail);
  }
  return exit_code;
}

}  // namespace shadecheck
