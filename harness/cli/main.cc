// The shadecheck command line. The only place that prints or chooses an exit code.
#include <CLI/CLI.hpp>

#include "harness/cli/cli_common.h"
#include "harness/cli/dump_command.h"
#include "harness/cli/explain_command.h"
#include "harness/cli/grade_command.h"
#include "harness/cli/list_command.h"
#include "harness/cli/merge_command.h"
#include "harness/cli/mutate_command.h"
#include "harness/cli/run_command.h"
#include "harness/cli/tradeoff_command.h"

int main(int argc, char** argv) {
  shadecheck::UseHugePages(argv);
  shadecheck::KeepFreedMemory();
  CLI::App app{"shadecheck: verifies GLSL lighting shaders pixel by pixel against a C++ reference"};
  app.require_subcommand(1);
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
  shadecheck::AddGradeCommand(app, grade_args, grade_worker_args);
  shadecheck::DumpArgs dump_args;
  shadecheck::AddDumpCommand(app, dump_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : shadecheck::kExitBadInput;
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
