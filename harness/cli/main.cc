// The shadecheck command line. The only place that prints or chooses an exit code.
#include <csignal>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>
#include <functional>
#include <utility>

#include <CLI/CLI.hpp>

#include "harness/cli/cli_common.h"
#include "harness/cli/dump_command.h"
#include "harness/cli/explain_command.h"
#include "harness/cli/grade_command.h"
#include "harness/cli/grade_worker_command.h"
#include "harness/cli/list_command.h"
#include "harness/cli/merge_command.h"
#include "harness/cli/mutate_command.h"
#include "harness/cli/run_command.h"
#include "harness/cli/tradeoff_command.h"
#include "harness/compile/compiler.h"
#include "harness/process/memory.h"

namespace shadecheck {
namespace {

constexpr const char* kExitCodesHelp =
    "\nExit codes: 0 every case passed (or was an expected failure or skipped), 1 a case failed, "
    "disagreed, erred, timed out, crashed or was missing (or a mutation score is below its "
    "minimum), 2 bad input or usage (nothing was judged), 130 interrupted (continue with "
    "--resume).";

// `shadecheck --version`: this tool's version and those of the parts that judge a case. The GL
// context is made in a child first (ProbeRenderer), so a broken driver is reported, not fatal.
int PrintVersions() {
  std::cout << "shadecheck " << SHADECHECK_VERSION << "\n"
            << Compiler::GlslangVersion() << "\n"      // "glslang 12.0.0"
            << Compiler::SpirvToolsVersion() << "\n";  // "SPIRV-Tools v2023.1 ..."
  const std::string_view backend = kRendererNames[0];
  if (auto probed = ProbeRenderer(backend); !probed) {
    std::cout << "renderer: none (" << probed.error().message << ")\n";
    return kExitPass;
  }
  auto renderer = CreateRenderer(backend);
  if (!renderer) {
    std::cout << "renderer: none (" << renderer.error().message << ")\n";
    return kExitPass;
  }
  std::cout << "GL " << (*renderer)->gl_version() << " (" << backend << ")\n"
            << "renderer " << (*renderer)->gl_renderer() << "\n";
  return kExitPass;
}

// The check every option taking a value gets: an empty value would read as the option not given
// (`--filter ''` running every case), so it is refused instead.
CLI::Validator NonEmpty() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        return text.empty() ? "the value is empty; give one, or leave the option out" : "";
      },
      "");
}

// Adds NonEmpty to each option of `app` and its subcommands that takes a value (a number's empty
// value is refused by it too, before CLI11's "Could not convert").
void RefuseEmptyValues(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_items_expected_max() > 0) option->check(NonEmpty());
  }
  for (CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) {
    RefuseEmptyValues(*sub);
  }
}

}  // namespace
}  // namespace shadecheck

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported like a full disk,
  // instead of killing the process with the case results not yet written.
  std::signal(SIGXFSZ, SIG_IGN);
  shadecheck::UseHugePages(argv);
  shadecheck::KeepFreedMemory();
  CLI::App app{"shadecheck: verifies GLSL lighting shaders pixel by pixel against a C++ reference"};
  app.require_subcommand(0, 1);
  app.footer(shadecheck::kExitCodesHelp);
  bool version = false;
  app.add_flag("--version", version,
               "Print the version of shadecheck, glslang, SPIRV-Tools, Mesa and the renderer");
  shadecheck::RunArgs run_args;
  shadecheck::AddRunCommand(app, run_args);
  shadecheck::MergeArgs merge_args;
  shadecheck::AddMergeCommand(app, merge_args);
  shadecheck::MutateArgs mutate_args;
  shadecheck::AddMutateCommand(app, mutate_args);
  shadecheck::TradeoffArgs tradeoff_args;
  shadecheck::AddTradeoffCommand(app, tradeoff_args);
  shadecheck::ListArgs list_args;
  shadecheck::AddListCommand(app, list_args);
  shadecheck::ExplainArgs explain_args;
  shadecheck::AddExplainCommand(app, explain_args);
  shadecheck::GradeArgs grade_args;
  shadecheck::GradeWorkerArgs grade_worker_args;
  shadecheck::AddGradeCommand(app, grade_args);
  shadecheck::AddGradeWorkerCommand(app, grade_worker_args);
  shadecheck::DumpArgs dump_args;
  shadecheck::AddDumpCommand(app, dump_args);
  shadecheck::RefuseEmptyValues(app);
  // A first word that is no subcommand is a misspelt one: say which, not "A subcommand is
  // required".
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;  // the listed ones: grade's hidden worker is not for users
    for (const CLI::App* sub :
         std::as_const(app).get_subcommands(std::function<bool(const CLI::App*)>{})) {
      known = known || sub->get_name() == argv[1];
      if (!sub->get_group().empty()) names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      return shadecheck::PrintError(shadecheck::Error{"error: unknown subcommand '" +
                                                      std::string(argv[1]) +
                                                      "' (the subcommands: " + names + ")"});
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : shadecheck::kExitBadInput;
  }
  if (version) return shadecheck::PrintVersions();
  if (app.get_subcommands().empty()) {
    std::cerr << "error: a subcommand is required\n" << app.help();
    return shadecheck::kExitBadInput;
  }
  if (app.got_subcommand("run")) return shadecheck::RunRunCommand(run_args);
  if (app.got_subcommand("merge")) return shadecheck::RunMergeCommand(merge_args);
  if (app.got_subcommand("mutate")) return shadecheck::RunMutateCommand(mutate_args);
  if (app.got_subcommand("tradeoff")) return shadecheck::RunTradeoffCommand(tradeoff_args);
  if (app.got_subcommand("list")) return shadecheck::RunListCommand(list_args);
  if (app.got_subcommand("explain")) return shadecheck::RunExplainCommand(explain_args);
  if (app.got_subcommand("dump")) return shadecheck::RunDumpCommand(dump_args);
  if (app.got_subcommand("grade")) return shadecheck::RunGradeCommand(grade_args);
  if (app.got_subcommand("grade-worker")) {
    return shadecheck::RunGradeWorkerCommand(grade_worker_args);
  }
  return shadecheck::kExitBadInput;
}
