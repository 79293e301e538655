#include "harness/cli/run_command.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>

#include "harness/cases/expectations.h"
#include "harness/cli/baseline_console.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/compile/compiler.h"
#include "harness/process/interrupts.h"
#include "harness/render/renderer.h"
#include "harness/report/baseline.h"
#include "harness/report/profile_json.h"
#include "harness/report/report_reader.h"
#include "harness/runner/binding_doctor.h"
#include "harness/runner/runner.h"
#include "harness/runner/shard.h"
#include "harness/session/run_profile.h"
#include "harness/session/session.h"

namespace shadecheck {

int RunRunCommand(const RunArgs& args) {
  const std::string report_dir = args.report_dir.empty() ? kDefaultReportDir : args.report_dir;
  std::vector<std::string> paths = args.shaders;
  paths.push_back(report_dir);
  if (!args.baseline.empty()) paths.push_back(args.baseline);
  auto loaded = LoadSelectedSuite(args.suite, args.selection, args.shaders, paths);
  if (!loaded) return PrintError(loaded.error());
  Suite& suite = loaded->suite;
  const std::vector<CaseSpec> cases = std::move(suite.cases);  // plan item i is cases[i]
  suite.cases.clear();

  auto shard = ResolveShard(args.shard, ProcessEnv);
  if (!shard) return PrintError(shard.error());
  std::optional<Report> baseline;
  if (!args.baseline.empty()) {
    auto read = ReadReport(args.baseline);
    if (!read) return PrintError(read.error());
    baseline = std::move(*read);
  }
  auto session = Session::Open(
      {report_dir, args.resume, "run", "--cases, --filter, --exclude and --shard", nullptr});
  if (!session) return PrintError(session.error());
  std::vector<CaseKey> keys;
  for (const CaseSpec& spec : cases) keys.push_back(CaseKey{"", spec.id});
  if (auto planned = session->Plan(std::move(keys), *shard); !planned) {
    return PrintError(planned.error());
  }

  const int threads = args.threads > 0 ? args.threads : DefaultRunThreads();
  const std::string llvmpipe_threads = ChooseLlvmpipeThreads(threads);  // before the context
  // A driver that crashes while its context is made would take the run with it: try it apart.
  if (auto probed = ProbeRenderer(args.renderer); !probed) {
    return PrintError(Labelled(probed.error()));
  }
  auto renderer = CreateRenderer(args.renderer);
  if (!renderer) return PrintError(Labelled(renderer.error()));
  const std::vector<Frontend> frontends = Frontends(args.frontend);
  const Environment environment{(*renderer)->name(),        FrontendsName(frontends),
                                (*renderer)->gl_renderer(), (*renderer)->gl_version(),
                                Compiler::GlslangVersion(), Compiler::SpirvToolsVersion()};
  if (auto started = session->Start(environment, std::cout, StdoutIsTerminal()); !started) {
    return PrintError(started.error());
  }

  const Compiler compiler;
  Runner runner(compiler, **renderer);
  runner.set_keep_images(args.all_images);
  runner.set_strict(args.strict);
  runner.set_record_golden(args.record);
  runner.set_frontends(frontends);
  runner.set_threads(threads);
  runner.set_exhaustive_bands(args.all_bands);
  runner.set_cancel([&session] { return Interrupted() || session->failed(); });
  CatchInterrupts();  // the case in flight finishes, then the run stops

  // A case the suite's own shader fails says which key of its binding file would make it pass.
  BindingDoctor doctor(compiler, **renderer, frontends, args.strict);
  // Each case is recorded once: from the journal, as a skip or from the runner.
  const auto record = [&](CaseResult& result, std::size_t i) {
    if (result.status == CaseStatus::kFail) {
      const std::string diagnosis = doctor.Explain(suite, cases[i]);
      if (!diagnosis.empty()) result.message += (result.message.empty() ? "" : "\n") + diagnosis;
    }
    session->Record(i, result, CaseLine(result, CaseLineStyle::kRun));
  };
  Suite torun = suite;
  std::vector<std::size_t> torun_items;  // item index of each of torun's cases
  for (std::size_t i : session->plan().selected) {
    if (session->HasResult(i)) continue;
    if (auto reason = SkipReason(suite.expectations, cases[i].id)) {
      CaseResult result = CaseResultFor(cases[i], CaseStatus::kSkip, *reason);
      record(result, i);
      continue;
    }
    torun.cases.push_back(cases[i]);
    torun_items.push_back(i);
  }
  std::size_t next = 0;
  RunResult run =
      runner.Run(torun, [&](CaseResult& result) { record(result, torun_items[next++]); });
  auto report = session->Finish(Interrupted());
  if (!report) return PrintStop(report.error());

  if (baseline) {
    report->regression = CompareWithBaseline(*baseline, *report, args.baseline);
    PrintRegression(*report->regression, std::cout);
  }
  run.profiled = args.profile;
  if (args.profile) report->profile = ProfileJson(run);
  const auto write_start = std::chrono::steady_clock::now();
  if (auto written =
          session->Write(*report, WriteReportFiles, {.inline_images = args.inline_images});
      !written) {
    return PrintError(written.error());
  }
  if (args.profile) {
    std::cout << ProfileTable(run, std::chrono::steady_clock::now() - write_start,
                              llvmpipe_threads);
  }
  const StatusCounts counts = CountStatuses(*report);
  std::cout << RecapLines(report->cases, CaseLineStyle::kRun)
            << SessionEndLines(counts, session->plan().shard, session->report_dir());
  return ExitCodeOf(counts);
}

}  // namespace shadecheck
