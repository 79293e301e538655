// The shadecheck command line. The only place that prints or chooses an exit code.
#include <fnmatch.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "harness/cases/binding.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/dump_command.h"
#include "harness/cli/explain_command.h"
#include "harness/cli/list_command.h"
#include "harness/cli/mutate_command.h"
#include "harness/cli/run_profile.h"
#include "harness/cli/suite_loader.h"
#include "harness/cases/case_file.h"
#include "harness/compile/compiler.h"
#include "harness/render/renderer.h"
#include "harness/report/report_writer.h"
#include "harness/runner/runner.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string cases;
  std::vector<std::string> shaders;
  std::string filter;
  std::string report_dir;
  bool all_images = false;
  bool strict = false;
  bool profile = false;  // print the stage table and write it into report.json
  int threads = 0;       // reference threads; 0: one per core
};

// The folder holding this executable (build/), where the default report folder lives.
fs::path ExecutableDir() {
  std::error_code error;
  const fs::path self = fs::canonical("/proc/self/exe", error);
  return error ? fs::current_path() : self.parent_path();
}

std::string CaseLine(const CaseResult& result) {
  char metrics[160] = "";
  if (result.comparison) {
    const CompareResult& c = *result.comparison;
    std::snprintf(metrics, sizeof metrics, "  max %.3g  over %lld", c.max_abs_error,
                  static_cast<long long>(c.over_tolerance));
    if (c.ambiguous > 0 || c.undefined > 0) {
      std::snprintf(metrics + std::strlen(metrics), sizeof metrics - std::strlen(metrics),
                    "  ambiguous %lld  undefined %lld", static_cast<long long>(c.ambiguous),
                    static_cast<long long>(c.undefined));
    }
  }
  std::string tag = result.status == CaseStatus::kPass    ? "PASS "
                    : result.status == CaseStatus::kXfail ? "XFAIL"
                    : result.status == CaseStatus::kFail  ? "FAIL "
                                                          : "ERROR";
  std::string line = tag + " " + result.id + metrics;
  if (!result.message.empty()) line += "\n      " + result.message;
  return line;
}

int Run(const RunArgs& args) {
  auto loaded = LoadSuite(args.cases, args.shaders);
  if (!loaded) {
    std::cerr << loaded.error().message << "\n";
    return kExitBadInput;
  }
  Suite suite = std::move(*loaded);
  std::vector<CaseSpec> cases = std::move(suite.cases);
  suite.cases.clear();
  for (CaseSpec& spec : cases) {
    if (args.filter.empty() || fnmatch(args.filter.c_str(), spec.id.c_str(), 0) == 0) {
      suite.cases.push_back(std::move(spec));
    }
  }
  if (suite.cases.empty()) {
    std::cerr << "error: no case matches --filter '" << args.filter << "'\n";
    return kExitBadInput;
  }

  const int threads = args.threads > 0 ? args.threads : DefaultRunThreads();
  const std::string llvmpipe_threads = ChooseLlvmpipeThreads(threads);
  auto renderer = CreateOsMesaRenderer();
  if (!renderer) {
    std::cerr << "error: " << renderer.error().message << "\n";
    return kExitBadInput;
  }
  const Compiler compiler;
  Runner runner(compiler, **renderer);
  runner.set_keep_images(args.all_images);
  runner.set_strict(args.strict);
  runner.set_threads(threads);
  RunResult run = runner.Run(
      suite, [](const CaseResult& result) { std::cout << CaseLine(result) << std::endl; });
  run.profiled = args.profile;

  const fs::path report_dir =
      args.report_dir.empty() ? ExecutableDir() / "report" : fs::path(args.report_dir);
  const auto write_start = std::chrono::steady_clock::now();
  if (auto written = WriteReport(run, report_dir); !written) {
    std::cerr << "error: " << written.error().message << "\n";
    return kExitBadInput;
  }
  const auto report_write = std::chrono::steady_clock::now() - write_start;
  if (args.profile) std::cout << ProfileTable(run, report_write, llvmpipe_threads);

  int passed = 0, failed = 0, xfail = 0, errors = 0;
  for (const CaseResult& result : run.cases) {
    (result.status == CaseStatus::kPass    ? passed
     : result.status == CaseStatus::kXfail ? xfail
     : result.status == CaseStatus::kFail  ? failed
                                           : errors)++;
  }
  std::cout << passed << " passed, " << failed << " failed";
  if (xfail > 0) std::cout << ", " << xfail << " xfail";
  if (errors > 0) std::cout << ", " << errors << " errors";
  std::cout << "\nreport: " << (report_dir / "report.json").string() << "\n";
  return failed + errors > 0 ? kExitFail : kExitPass;
}

}  // namespace
}  // namespace shadecheck

int main(int argc, char** argv) {
  CLI::App app{"shadecheck: verifies GLSL lighting shaders pixel by pixel against a C++ reference"};
  app.require_subcommand(1);
  shadecheck::RunArgs run_args;
  CLI::App* run = app.add_subcommand("run", "Run the case suite and write the report");
  run->add_option("--cases", run_args.cases, "Case folder (default: the project's cases/)");
  run->add_option("--shaders", run_args.shaders,
                  "Take shader sources from this folder (binding files stay the project's); "
                  "repeat it to fall back to later folders for files the first lacks");
  run->add_option("--filter", run_args.filter, "Only case ids matching this glob (directional/*)");
  run->add_option("--report-dir", run_args.report_dir, "Report folder (default: build/report)");
  run->add_flag("--all-images", run_args.all_images,
                "Write expected, actual and heat-map images of every case, not only failing ones");
  run->add_flag("--strict", run_args.strict,
                "Fail pixels whose value GLSL leaves undefined (pow(0, 0), normalize(0), ...)");
  run->add_flag("--profile", run_args.profile,
                "Print the time per stage (and write it into report.json's `profile`)");
  run->add_option("--threads", run_args.threads,
                  "Threads computing references (default: one per core); verdicts do not depend "
                  "on it")
      ->check(CLI::Range(1, 256));
  shadecheck::MutateArgs mutate_args;
  shadecheck::AddMutateCommand(app, mutate_args);
  shadecheck::ListArgs list_args;
  shadecheck::AddListCommand(app, list_args);
  shadecheck::ExplainArgs explain_args;
  shadecheck::AddExplainCommand(app, explain_args);
  shadecheck::DumpArgs dump_args;
  shadecheck::AddDumpCommand(app, dump_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : shadecheck::kExitBadInput;
  }
  if (*run) return shadecheck::Run(run_args);
  if (app.got_subcommand("mutate")) return shadecheck::RunMutateCommand(mutate_args);
  if (app.got_subcommand("list")) return shadecheck::RunListCommand(list_args);
  if (app.got_subcommand("explain")) return shadecheck::RunExplainCommand(explain_args);
  if (app.got_subcommand("dump")) return shadecheck::RunDumpCommand(dump_args);
  return shadecheck::kExitBadInput;
}
