#include "harness/cli/run_command.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "harness/cases/expectations.h"
#include "harness/cli/baseline_console.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/compile/compiler.h"
#include "harness/render/renderer.h"
#include "harness/report/baseline.h"
#include "harness/report/journal.h"
#include "harness/report/profile_json.h"
#include "harness/report/report_reader.h"
#include "harness/report/report_writer.h"
#include "harness/runner/runner.h"
#include "harness/runner/shard.h"
#include "harness/session/console.h"
#include "harness/session/folder_lock.h"
#include "harness/session/run_profile.h"
#include "harness/session/session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// The front ends of `--frontend`: SPIR-V first under `both`, so its image gives the verdict.
std::vector<Frontend> Frontends(const std::string& frontend) {
  if (frontend == "glsl") return {Frontend::kGlsl};
  if (frontend == "both") return {Frontend::kSpirv, Frontend::kGlsl};
  return {Frontend::kSpirv};
}

}  // namespace

void AddRunCommand(CLI::App& app, RunArgs& args) {
  CLI::App* run = app.add_subcommand("run", "Run the case suite and write the report");
  AddSuiteOptions(*run, args.suite);
  run->add_option("--shaders", args.shaders,
                  "Take shader sources from this folder (binding files stay the suite's); "
                  "repeat it to fall back to later folders for files the first lacks");
  AddSelectionOptions(*run, args.selection);
  run->add_option("--report-dir", args.report_dir, kReportDirHelp);
  run->add_flag("--inline-images", args.inline_images, kInlineImagesHelp);
  run->add_flag("--all-images", args.all_images,
                "Write expected, actual and heat-map images of every case, not only failing ones");
  run->add_flag("--record", args.record,
                "Store each golden case's image (beside its case file) before judging it: "
                "docs/cases.md#golden-images");
  run->add_flag("--strict", args.strict,
                "Fail pixels whose value GLSL leaves undefined (pow(0, 0), normalize(0), ...)");
  run->add_option("--renderer", args.renderer, kRendererHelp)
      ->check(CLI::IsMember(RendererNames()));
  run->add_option("--frontend", args.frontend,
                  "Compile path: spirv (glslang, default), glsl (Mesa's own compiler) or both "
                  "(each case through both; differing verdicts are 'disagree')")
      ->check(CLI::IsMember({"spirv", "glsl", "both"}));
  run->add_flag("--resume", args.resume,
                "Continue an interrupted run: keep the cases in the report folder's journal and "
                "run the rest");
  run->add_option("--baseline", args.baseline,
                  "Compare with an earlier report.json: new failures, fixes, changed errors");
  run->add_flag("--profile", args.profile,
                "Print the time per stage (and write it into report.json's `profile`)");
  run->add_flag("--all-bands", args.all_bands,
                "Compute every pixel's band instead of clearing pixels with the cheap check first "
                "(same verdicts; band statistics from every pixel, not a sample)");
  run->add_option("--threads", args.threads,
                  "Threads computing references (default: one per core); verdicts do not depend "
                  "on it")
      ->check(CLI::Range(1, 256));
  run->add_option("--shard", args.shard,
                  "Run slice I of N (I/N, from 0), or N with the index from GTEST_SHARD_INDEX, "
                  "JOB_COMPLETION_INDEX or SLURM_ARRAY_TASK_ID (docs/scaling.md)");
}

int RunRunCommand(const RunArgs& args) {
  const SuiteChoice choice = WithSuiteVariable(args.suite);
  std::vector<std::string> paths = SuitePaths(choice);
  paths.insert(paths.end(), args.shaders.begin(), args.shaders.end());
  paths.push_back(args.report_dir.empty() ? kDefaultReportDir : args.report_dir);
  if (!args.baseline.empty()) paths.push_back(args.baseline);
  if (const auto relative = RelativePathWithoutWorkingFolder(paths)) {
    std::cerr << Printable(*relative) << "\n";
    return kExitBadInput;
  }
  auto loaded = LoadSuite(choice, args.shaders);
  if (!loaded) {
    std::cerr << loaded.error().message << "\n";
    return kExitBadInput;
  }
  Suite suite = std::move(*loaded);
  const Expectations& expectations = suite.expectations;

  auto selected = SelectCases(std::move(suite.cases), args.selection);
  suite.cases.clear();
  if (!selected) {
    std::cerr << selected.error().message << "\n";
    return kExitBadInput;
  }
  const std::vector<CaseSpec> cases = std::move(*selected);

  // No case passes for output the shader does not control (harness/runner/definedness.h).
  if (auto defined = CheckCasesDefinedAtLoad(suite, cases); !defined) {
    std::cerr << defined.error().message << "\n";
    return kExitBadInput;
  }

  auto shard = ResolveShard(args.shard, ProcessEnv);
  if (!shard) {
    std::cerr << shard.error().message << "\n";
    return kExitBadInput;
  }
  std::vector<CaseKey> keys;
  for (const CaseSpec& spec : cases) keys.push_back(CaseKey{"", spec.id});
  const SessionPlan plan = PlanSession(std::move(keys), *shard);  // plan.items[i] is cases[i]

  std::optional<Report> baseline;
  if (!args.baseline.empty()) {
    auto read = ReadReport(args.baseline);
    if (!read) {
      std::cerr << read.error().message << "\n";
      return kExitBadInput;
    }
    baseline = std::move(*read);
  }

  const fs::path report_dir =
      args.report_dir.empty() ? fs::path(kDefaultReportDir) : fs::path(args.report_dir);
  // One writer per report folder, from before the journal is read to the last report file.
  auto folder_lock = FolderLock::Acquire(report_dir);
  if (!folder_lock) {
    std::cerr << folder_lock.error().message << "\n";
    return kExitBadInput;
  }
  std::optional<Resumed> resumed;
  if (args.resume) {
    auto read = ResumeSession(report_dir, plan, "--cases, --filter, --exclude and --shard");
    if (!read) {
      std::cerr << read.error().message << "\n";
      return kExitBadInput;
    }
    resumed = std::move(*read);
  }

  const int threads = args.threads > 0 ? args.threads : DefaultRunThreads();
  const std::string llvmpipe_threads = ChooseLlvmpipeThreads(threads);  // before the context
  // A driver that crashes while its context is made would take the run with it: try it apart.
  if (auto probed = ProbeRenderer(args.renderer); !probed) {
    std::cerr << "error: " << probed.error().message << "\n";
    return kExitBadInput;
  }
  auto renderer = CreateRenderer(args.renderer);
  if (!renderer) {
    std::cerr << "error: " << renderer.error().message << "\n";
    return kExitBadInput;
  }
  const std::vector<Frontend> frontends = Frontends(args.frontend);
  const Environment environment{(*renderer)->name(),        FrontendsName(frontends),
                                (*renderer)->gl_renderer(), (*renderer)->gl_version(),
                                Compiler::GlslangVersion(), Compiler::SpirvToolsVersion()};
  if (resumed) {
    if (auto same = CheckResumedEnvironment(*resumed, environment, report_dir, "run"); !same) {
      std::cerr << same.error().message << "\n";
      return kExitBadInput;
    }
  }

  // Each case ends up here once, from the journal, as a skip or from the runner.
  Finished finished = resumed ? std::move(resumed->finished) : Finished(plan.items.size());
  auto journal = OpenSessionJournal(report_dir, environment, plan, finished);
  if (!journal) {
    std::cerr << "error: " << journal.error().message << "\n";
    return kExitBadInput;
  }
  if (resumed && resumed->count > 0) {
    std::cout << ResumingLine(resumed->count, plan.selected.size()) << "\n";
  }
  ProgressConsole progress(std::cout, StdoutIsTerminal(), plan.selected.size(),
                           resumed ? resumed->count : 0, CountFinished(finished));

  const Compiler compiler;
  Runner runner(compiler, **renderer);
  runner.set_keep_images(args.all_images);
  runner.set_strict(args.strict);
  runner.set_record_golden(args.record);
  runner.set_frontends(frontends);
  runner.set_threads(threads);
  runner.set_exhaustive_bands(args.all_bands);
  std::optional<std::string> failure;  // the first report file that could not be written
  runner.set_cancel([&failure] { return g_interrupted != 0 || failure.has_value(); });
  CatchInterrupts();  // the case in flight finishes, then the run stops

  const auto record = [&](CaseResult& result, std::size_t i) {
    if (failure) return;
    auto images = WriteCaseImages(result, plan.stems[i], report_dir);
    if (!images) {
      failure = images.error().message;
      return;
    }
    progress.Finished(result.status, CaseLine(result, CaseLineStyle::kRun));
    // The pixels are in the files now; the runner keeps the rest (the profile reads its times).
    result.expected = std::vector<float>();  // not `= {}`, which keeps the capacity
    result.actual = std::vector<float>();
    if (result.comparison) result.comparison->error_map = std::vector<float>();
    ReportCase reported = ToReportCase(result, *images);
    if (auto appended = journal->Append(reported); !appended) {
      failure = appended.error().message;
      return;
    }
    finished[i] = std::move(reported);
  };
  Suite torun = suite;
  std::vector<std::size_t> torun_items;  // item index of each of torun's cases
  for (std::size_t i : plan.selected) {
    const CaseSpec& spec = cases[i];
    if (finished[i]) continue;
    if (auto reason = SkipReason(expectations, spec.id)) {
      CaseResult result = CaseResultFor(spec, CaseStatus::kSkip, *reason);
      record(result, i);
      continue;
    }
    torun.cases.push_back(spec);
    torun_items.push_back(i);
  }
  std::size_t next = 0;
  RunResult run =
      runner.Run(torun, [&](CaseResult& result) { record(result, torun_items[next++]); });
  progress.Close();
  if (failure) {
    std::cerr << "error: " << *failure << "\n" << KeptAfterWriteErrorLine() << "\n";
    return kExitBadInput;
  }

  Report report = AssembleReport(plan, finished, environment);
  if (g_interrupted != 0 && report.cases.size() < plan.selected.size()) {
    std::cerr << InterruptedLine(report.cases.size(), plan.selected.size()) << "\n";
    return kExitInterrupted;
  }

  if (baseline) {
    report.regression = CompareWithBaseline(*baseline, report, args.baseline);
    PrintRegression(*report.regression, std::cout);
  }
  run.profiled = args.profile;
  if (args.profile) report.profile = ProfileJson(run);
  const auto write_start = std::chrono::steady_clock::now();
  if (auto written = WriteReportFiles(report, report_dir, {.inline_images = args.inline_images});
      !written) {
    std::cerr << "error: " << written.error().message << "\n" << KeptAfterWriteErrorLine() << "\n";
    return kExitBadInput;
  }
  if (args.profile) {
    std::cout << ProfileTable(run, std::chrono::steady_clock::now() - write_start,
                              llvmpipe_threads);
  }

  const StatusCounts counts = CountStatuses(report);
  std::cout << RecapLines(report.cases, CaseLineStyle::kRun) << TotalsLine(counts);
  if (report.shard) std::cout << " (shard " << ShardName(**shard) << ")";
  std::cout << "\nreport: " << (report_dir / kReportFile).string() << "\n"
            << "html report: " << (report_dir / kHtmlReportFile).string() << "\n";
  return ExitCodeOf(counts);
}

}  // namespace shadecheck
