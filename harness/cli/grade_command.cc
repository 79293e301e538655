#include "harness/cli/grade_command.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/cli/cli_common.h"
#include "harness/cli/grade_console.h"
#include "harness/cli/grade_platform.h"
#include "harness/cli/suite_options.h"
#include "harness/grade/grade_report.h"
#include "harness/grade/grader.h"
#include "harness/grade/preflight.h"
#include "harness/process/interrupts.h"
#include "harness/runner/shard.h"
#include "harness/session/run_profile.h"
#include "harness/session/session.h"

namespace shadecheck {
namespace {

// The machine first: the suite's own shaders on one case, in a worker, as submissions run. If
// that fails the fault is the machine's, and nobody is charged (docs/grading.md). The
// environment, or an exit code.
std::expected<Environment, int> CheckMachine(const SelectedSuite& loaded, const GradeConfig& config,
                                             const std::function<bool()>& stop) {
  const Suite& suite = loaded.suite;
  const CaseSpec* check = PreflightCase(suite.cases, loaded.all_cases);
  if (check == nullptr) {
    return std::unexpected(
        PrintError(Error{"error: no case " + std::string(OwnShadersOwner(suite)) +
                         " shaders are expected to pass, to check this machine with"}));
  }
  // The suite's own shaders of the check case (the lecture's, unless --suite says otherwise).
  const std::string own = suite.bindings.at(check->shader).folder.string();
  auto machine = RunPreflight(*check, own, config, stop);
  if (!machine && machine.error().message == kPreflightStopped) {
    return std::unexpected(
        PrintStop({true, "interrupted before any case was graded; nothing was written"}));
  }
  if (!machine) return std::unexpected(PrintError(machine.error()));
  if (const std::string warning = RendererWarning(*machine); !warning.empty()) {
    std::cerr << warning << "\n";
  }
  std::cout << "checked: " << OwnShadersOwner(suite) << " shaders pass " << check->id << " on "
            << machine->renderer << " (" << machine->gl_version << ")\n";
  return *machine;
}

int GradeSubmissions(const GradeArgs& args, Graded* graded) {
  const std::string report_dir = args.report_dir.empty() ? kDefaultReportDir : args.report_dir;
  std::vector<std::string> paths = args.submissions;
  paths.push_back(report_dir);
  auto loaded = LoadSelectedSuite(args.suite, args.selection, {}, paths);
  if (!loaded) return PrintError(loaded.error());
  const Suite& suite = loaded->suite;
  auto grading = SuiteGradingOf(suite, suite.cases);
  if (!grading) return PrintError(grading.error());
  if (auto distinct = CheckSubmissionsDistinct(args.submissions); !distinct) {
    return PrintError(distinct.error());
  }
  auto shard = ResolveShard(args.shard, ProcessEnv);
  if (!shard) return PrintError(shard.error());
  const std::map<std::string, double>& points = grading->points;
  const auto add_points = [&points](ReportCase& reported) {  // the rubric as it is now
    const auto found = points.find(reported.result.id);
    reported.points = found == points.end() ? std::nullopt : std::optional(found->second);
  };
  auto session =
      Session::Open({report_dir, args.resume, "grade",
                     "submissions, --cases, --filter, --exclude and --shard", add_points});
  if (!session) return PrintError(session.error());

  std::vector<SubmissionPlan> plans;
  std::vector<CaseKey> keys;  // every (submission, case) pair in order
  for (const std::string& submission : args.submissions) {
    plans.push_back(PlanSubmission(suite, submission));
    if (!plans.back().problem.empty()) {
      std::cerr << "error: " << Printable(plans.back().problem) << "; its cases are graded "
                << StatusName(plans.back().results.front().status) << "\n";
    }
    for (const CaseResult& result : plans.back().results) keys.push_back(KeyOf(result));
  }
  if (auto planned = session->Plan(std::move(keys), *shard); !planned) {
    return PrintError(planned.error());
  }
  const SessionPlan& plan = session->plan();
  for (std::size_t p = 0; p < plans.size(); ++p) {
    KeepResults(plans[p], [&](std::size_t i) {
      const std::size_t at = p * suite.cases.size() + i;
      return plan.Find(plan.items[at]).has_value() && !session->HasResult(at);
    });
  }

  const GradeConfig config =
      GradeConfigOf(args, loaded->choice, *grading, plan.selected.size(), report_dir);
  CatchInterrupts();  // the workers are stopped, finished cases are in the journal
  const auto stop = [] { return Interrupted(); };
  const auto machine = CheckMachine(*loaded, config, stop);
  if (!machine) return machine.error();
  const Environment& environment = *machine;
  const bool terminal = StdoutIsTerminal();
  // On a terminal the bar alone while workers run, each failure after it; else a line per case.
  if (auto started = session->Start(environment, std::cout, terminal); !started) {
    return PrintError(started.error());
  }
  GradeCallbacks callbacks;
  callbacks.on_environment = [&](const Environment& worker) {
    if (const auto differs = EnvironmentDifference(environment, worker)) {
      session->Reject("error: a worker runs other parts than the machine's check (" + *differs +
                      "); the journal stops at its first case; grade again");
    }
  };
  callbacks.stop = stop;
  GradeProfile profile;  // --profile: the cases graded in this run
  callbacks.on_case = [&](const SubmissionPlan&, const CaseResult& result) {
    profile.Add(result);
    // Images go to the report folder now, so that the grader holds none (docs/grading.md).
    CaseResult recorded = result;
    session->Record(*plan.Find(KeyOf(result)), recorded,
                    terminal ? "" : CaseLine(result, CaseLineStyle::kGrade));
  };
  const auto grade_start = std::chrono::steady_clock::now();
  const GradeRun run = Grade(std::move(plans), config, callbacks);
  profile.wall = std::chrono::steady_clock::now() - grade_start;
  profile.workers = run.workers_started;
  profile.worker_startup = run.worker_startup;
  auto report = session->Finish(run.interrupted);
  if (!report) return PrintStop(report.error());

  report->graded = true;
  if (terminal) std::cout << FailureLines(*report);  // what the bar left out
  std::cout << ScoreLines(*report);
  if (auto written =
          session->Write(*report, WriteGradeReportFiles, {.inline_images = args.inline_images});
      !written) {
    return PrintError(written.error());
  }
  if (graded != nullptr) *graded = {*report, grading->views, grading->groups, report_dir};
  if (args.profile) std::cout << GradeProfileTable(profile, config.jobs);
  // Piped, the failures scrolled by among the passes: recap them (on a terminal they are above).
  if (!terminal) std::cout << RecapLines(report->cases, CaseLineStyle::kGrade);
  std::cout << SessionEndLines(session->counts(), plan.shard, session->report_dir())
            << "gradebook: " << (session->report_dir() / kGradebookFile).string() << "\n";
  return ExitCodeOf(session->counts());
}

}  // namespace

int RunGradeCommand(const GradeArgs& args) {
  if (args.platform.empty()) return GradeSubmissions(args, nullptr);
  return GradeForPlatform(args,
                          [&args](Graded& graded) { return GradeSubmissions(args, &graded); });
}

}  // namespace shadecheck
