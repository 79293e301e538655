#include "harness/cli/grade_command.h"

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/cases/case_file.h"
#include "harness/cases/toml_fields.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/grade/formulas.h"
#include "harness/grade/grade_report.h"
#include "harness/grade/grader.h"
#include "harness/grade/mutant_images.h"
#include "harness/grade/platform_results.h"
#include "harness/grade/preflight.h"
#include "harness/grade/rubric.h"
#include "harness/report/journal.h"
#include "harness/report/report_writer.h"
#include "harness/runner/shard.h"
#include "harness/session/console.h"
#include "harness/session/folder_lock.h"
#include "harness/session/run_profile.h"
#include "harness/session/session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr int kScoreDigits = 6;  // significant digits of a score line, as in the gradebook

std::string ScoreLine(const std::string& submission, const Score& score) {
  StatusCounts counts;
  for (const auto& [status, count] : score.counts) counts.Add(status, count);
  return "score " + Printable(submission) + ": " + FormatNumber(score.earned, kScoreDigits) +
         " / " + FormatNumber(score.possible, kScoreDigits) + "  (" + TotalsLine(counts) + ")";
}

// --timeout's check: a finite number of seconds above 0 and at most kMaxCaseTimeoutSeconds.
CLI::Validator TimeoutSeconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double seconds = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(seconds) || seconds <= 0.0 ||
            seconds > kMaxCaseTimeoutSeconds) {
          return "'" + text + "' is not a number of seconds above 0 and at most " +
                 FormatNumber(kMaxCaseTimeoutSeconds);
        }
        return "";
      },
      "SECONDS");
}

// The most of stderr kept for a platform's failure file: the error lines that stopped the grade
// are its last few; a failure file is read by a person.
constexpr std::size_t kCapturedErrorBytes = 16 * 1024;

/// Copies what is written to a stream to where it went before and keeps the last
/// kCapturedErrorBytes of it, for as long as it lives.
class StreamCopy : public std::streambuf {
 public:
  explicit StreamCopy(std::ostream& stream) : stream_(stream), original_(stream.rdbuf(this)) {}
  ~StreamCopy() override { stream_.rdbuf(original_); }
  StreamCopy(const StreamCopy&) = delete;
  StreamCopy& operator=(const StreamCopy&) = delete;
  const std::string& text() const { return text_; }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = static_cast<char>(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    text_.append(s, static_cast<std::size_t>(n));
    if (text_.size() > kCapturedErrorBytes) text_.erase(0, text_.size() - kCapturedErrorBytes);
    return original_->sputn(s, n);
  }
  int sync() override { return original_->pubsync(); }

 private:
  std::ostream& stream_;
  std::streambuf* original_;
  std::string text_;
};

/// What a graded run hands to the platform's results file.
struct Graded {
  std::optional<Report> report;  // set once the report files are written
  std::map<std::string, Visibility> visibility;
  std::vector<RubricGroup> groups;
  fs::path report_dir;
};

int GradeSubmissions(const GradeArgs& args, Graded* graded);

// -j's check: a whole number of workers, 1 or more.
CLI::Validator JobCount() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long jobs = std::strtoll(text.c_str(), &end, 10);
        if (end == text.c_str() || *end != '\0' || errno == ERANGE || jobs < 1 ||
            jobs > std::numeric_limits<int>::max()) {
          return "'" + text + "' is not a number of jobs; give 1 or more";
        }
        return "";
      },
      "N");
}

}  // namespace

void AddGradeCommand(CLI::App& app, GradeArgs& args) {
  CLI::App* grade = app.add_subcommand(
      "grade", "Grade submission folders (shader files by name) in isolated workers");
  grade->add_option("submissions", args.submissions, "Submission folders")->required();
  AddSuiteOptions(*grade, args.suite);
  AddSelectionOptions(*grade, args.selection);
  grade->add_option("--report-dir", args.report_dir, kReportDirHelp);
  grade->add_flag("--inline-images", args.inline_images, kInlineImagesHelp);
  grade
      ->add_option("-j,--jobs", args.jobs,
                   "Workers running at once, at most as many as the machine runs at once")
      ->check(JobCount());
  CLI::Option* timeout =
      grade->add_option("--timeout", args.timeout, "Wall-clock seconds per case (default 10)")
          ->check(TimeoutSeconds());
  grade->add_option("--time-budget", args.time_budget,
                    "Seconds the whole grade must fit in (a platform's job limit): each case's "
                    "timeout becomes its share, 0.5 to 10 s (docs/platforms.md)")
      ->check(TimeoutSeconds())
      ->excludes(timeout);
  grade->add_flag("--no-feedback", args.no_feedback,
                  "Do not look for the edit of the suite's own shader that explains a failing case");
  grade->add_flag("--profile", args.profile,
                  "Print the workers' time per stage (feedback included), their start-up, CPU "
                  "time and peak memory");
  grade->add_flag("--resume", args.resume,
                  "Continue an interrupted grade run: keep the cases in the report folder's "
                  "journal and grade the rest");
  grade->add_option("--shard", args.shard,
                    "Grade slice I of N of the (submission, case) pairs (I/N, from 0), or N with "
                    "the index from GTEST_SHARD_INDEX, JOB_COMPLETION_INDEX or "
                    "SLURM_ARRAY_TASK_ID (docs/scaling.md)");

  CLI::Option* platform =
      grade->add_option("--platform", args.platform,
                        "Also write this platform's results file for the one submission: "
                        "gradescope, prairielearn or classroom (docs/platforms.md)")
          ->check(CLI::IsMember(PlatformNames()));
  grade->add_option("--platform-file", args.platform_file,
                    "Where the platform's results file goes (Gradescope: "
                    "/autograder/results/results.json, PrairieLearn: /grade/results/results.json)")
      ->needs(platform);
  platform->needs(grade->get_option("--platform-file"));
}

int RunGradeCommand(const GradeArgs& args) {
  if (args.platform.empty()) return GradeSubmissions(args, nullptr);
  const Platform platform = *ParsePlatform(args.platform);
  const auto start = std::chrono::steady_clock::now();
  Graded graded;
  int code = kExitBadInput;
  std::string errors;
  {
    const StreamCopy copy(std::cerr);
    if (args.submissions.size() == 1) {
      code = GradeSubmissions(args, &graded);
    } else {
      std::cerr << "error: --platform grades one submission, not " << args.submissions.size()
                << " (a platform runs one job per submission)\n";
    }
    errors = copy.text();
  }
  std::string json;
  if (graded.report) {
    PlatformOptions options;
    options.visibility = [&graded](std::string_view id) {
      const auto found = graded.visibility.find(std::string(id));
      return found == graded.visibility.end() ? Visibility::kVisible : found->second;
    };
    options.execution_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    options.report_dir = graded.report_dir;
    options.groups = graded.groups;
    json = PlatformResultsJson(platform, *graded.report, options);
  } else {
    json = PlatformFailureJson(platform, "The grader stopped before grading (exit " +
                                             std::to_string(code) + "):\n" + errors);
  }
  if (auto written = WritePlatformFile(args.platform_file, json); !written) {
    std::cerr << "error: " << written.error().message << "\n";
    return kExitBadInput;
  }
  std::cout << PlatformName(platform) << " results: " << args.platform_file << "\n";
  return code;
}

namespace {

int GradeSubmissions(const GradeArgs& args, Graded* graded) {
  const SuiteChoice choice = WithSuiteVariable(args.suite);
  std::vector<std::string> paths = SuitePaths(choice);
  paths.insert(paths.end(), args.submissions.begin(), args.submissions.end());
  paths.push_back(args.report_dir.empty() ? kDefaultReportDir : args.report_dir);
  if (const auto relative = RelativePathWithoutWorkingFolder(paths)) {
    std::cerr << Printable(*relative) << "\n";
    return kExitBadInput;
  }
  auto loaded = LoadSuite(choice, {});
  if (!loaded) {
    std::cerr << loaded.error().message << "\n";
    return kExitBadInput;
  }
  Suite suite = std::move(*loaded);
  const std::vector<CaseSpec> all_cases = suite.cases;  // before --filter
  auto selected_cases = SelectCases(std::move(suite.cases), args.selection);
  if (!selected_cases) {
    std::cerr << selected_cases.error().message << "\n";
    return kExitBadInput;
  }
  suite.cases = std::move(*selected_cases);
  std::vector<std::string> ids;
  for (const CaseSpec& spec : suite.cases) ids.push_back(spec.id);
  // Before any worker starts: no case gives points for output the shader does not control.
  if (auto defined = CheckCasesDefinedAtLoad(suite, suite.cases); !defined) {
    std::cerr << defined.error().message << "\n";
    return kExitBadInput;
  }

  auto grading = SuiteGradingOf(suite, suite.cases);
  if (!grading) {
    std::cerr << grading.error().message << "\n";
    return kExitBadInput;
  }
  const std::map<std::string, double>& points = grading->points;
  const auto points_of = [&points](const std::string& id) -> std::optional<double> {
    const auto found = points.find(id);
    if (found == points.end()) return std::nullopt;
    return found->second;
  };

  std::map<std::string, std::string> given;  // SubmissionIdentity -> the folder as first given
  for (const std::string& submission : args.submissions) {
    const auto [first, inserted] = given.try_emplace(SubmissionIdentity(submission), submission);
    if (!inserted) {
      std::cerr << "error: " << Printable(submission) << ": submission given twice"
                << (first->second == submission ? "" : " (as " + Printable(first->second) + ")")
                << "\n";
      return kExitBadInput;
    }
  }
  auto shard = ResolveShard(args.shard, ProcessEnv);
  if (!shard) {
    std::cerr << shard.error().message << "\n";
    return kExitBadInput;
  }
  const fs::path report_dir =
      args.report_dir.empty() ? fs::path(kDefaultReportDir) : fs::path(args.report_dir);
  // One writer per report folder, from before the journal is read to the last report file.
  auto folder_lock = FolderLock::Acquire(report_dir);
  if (!folder_lock) {
    std::cerr << folder_lock.error().message << "\n";
    return kExitBadInput;
  }
  std::vector<SubmissionPlan> plans;
  for (const std::string& submission : args.submissions) {
    plans.push_back(PlanSubmission(suite, submission));
    const SubmissionPlan& plan = plans.back();
    if (!plan.problem.empty()) {
      std::cerr << "error: " << Printable(plan.problem) << "; its cases are graded "
                << StatusName(plan.results.front().status) << "\n";
    }
  }

  // The plan: every (submission, case) pair in order, image stems over all of them, then this
  // shard's slice (docs/scaling.md).
  const std::size_t per_submission = suite.cases.size();
  std::vector<CaseKey> keys;
  for (const SubmissionPlan& submission : plans) {
    for (const CaseResult& result : submission.results) keys.push_back(KeyOf(result));
  }
  const SessionPlan plan = PlanSession(std::move(keys), *shard);

  // Results so far by position in the plan: the journal's when resuming, then as cases finish.
  std::optional<Resumed> resumed;
  if (args.resume) {
    auto read =
        ResumeSession(report_dir, plan, "submissions, --cases, --filter, --exclude and --shard");
    if (!read) {
      std::cerr << read.error().message << "\n";
      return kExitBadInput;
    }
    resumed = std::move(*read);
    for (std::optional<ReportCase>& reported : resumed->finished) {
      if (reported) reported->points = points_of(reported->result.id);  // the rubric as it is now
    }
  }
  Finished finished = resumed ? std::move(resumed->finished) : Finished(plan.items.size());
  for (std::size_t p = 0; p < plans.size(); ++p) {
    KeepResults(plans[p], [&](std::size_t i) {
      const std::size_t at = p * per_submission + i;
      return plan.Find(plan.items[at]).has_value() && !finished[at];
    });
  }

  GradeConfig config;
  config.worker_binary = fs::canonical("/proc/self/exe").string();
  config.suite = choice;
  // More workers than the machine runs at once only wait for a CPU, and their cases with them.
  const int cores = MachineCpus();
  config.jobs = std::min(args.jobs, cores);
  if (config.jobs < args.jobs) {
    std::cerr << "-j " << args.jobs << " capped at " << cores << ": this machine runs " << cores
              << " at once\n";
  }
  if (args.timeout > 0.0) config.timeout_seconds = args.timeout;
  if (args.time_budget > 0.0) {
    config.timeout_seconds = BudgetTimeout(args.time_budget, plan.selected.size(), config.jobs);
    std::cout << "time budget " << FormatNumber(args.time_budget) << " s: "
              << FormatNumber(config.timeout_seconds, 3) << " s per case (" << plan.selected.size()
              << " cases, -j " << config.jobs << ")\n";
  }
  // llvmpipe's threads share the cores with the other workers: one each once -j fills them.
  config.llvmpipe_threads = std::max(1, cores / std::max(1, config.jobs));
  config.feedback = !args.no_feedback;
  config.feedback_cache = (report_dir / std::string(kFeedbackCacheFolder)).string();
  config.initializers_graded = grading->initializers_graded;
  config.formulas = grading->formulas;
  CatchInterrupts();  // the workers are stopped, finished cases are in the journal
  const auto stop = [] { return g_interrupted != 0; };

  // The machine first: the lecture's own shaders on one case, in a worker, as submissions run.
  // If that fails the fault is the machine's, and nobody is charged (docs/grading.md).
  const CaseSpec* check = PreflightCase(suite.cases, all_cases);
  if (check == nullptr) {
    std::cerr << "error: no case " << OwnShadersOwner(suite)
              << " shaders are expected to pass, to check this machine with\n";
    return kExitBadInput;
  }
  // The suite's own shaders of the check case (the lecture's, unless --suite says otherwise).
  const std::string lecture = suite.bindings.at(check->shader).folder.string();
  const auto machine = RunPreflight(*check, lecture, config, stop);
  if (!machine) {
    if (machine.error().message == kPreflightStopped) {
      std::cerr << "interrupted before any case was graded; nothing was written\n";
      return kExitInterrupted;
    }
    std::cerr << machine.error().message << "\n";
    return kExitBadInput;
  }
  const Environment& environment = *machine;
  if (const std::string warning = RendererWarning(environment); !warning.empty()) {
    std::cerr << warning << "\n";
  }
  std::cout << "checked: " << OwnShadersOwner(suite) << " shaders pass " << check->id << " on "
            << environment.renderer << " (" << environment.gl_version << ")\n";
  if (resumed) {
    if (auto same = CheckResumedEnvironment(*resumed, environment, report_dir, "grade"); !same) {
      std::cerr << same.error().message << "\n";
      return kExitBadInput;
    }
  }

  // The journal: the kept cases now, each finished one at once.
  auto journal = OpenSessionJournal(report_dir, environment, plan, finished);
  if (!journal) {
    std::cerr << "error: " << journal.error().message << "\n";
    return kExitBadInput;
  }
  std::optional<Environment> other_environment;  // a worker's, unlike the preflight's
  std::optional<std::string> write_error;        // the first failure to write the report folder
  const std::size_t total = plan.selected.size();
  const std::size_t resumed_count = resumed ? resumed->count : 0;
  if (resumed_count > 0) std::cout << ResumingLine(resumed_count, total) << "\n";

  const bool terminal = StdoutIsTerminal();
  // On a terminal the bar alone while workers run, each failure after it; else a line per case.
  // It counts the finished cases and their statuses for the last lines too.
  ProgressConsole progress(std::cout, terminal, total, resumed_count, CountFinished(finished));
  GradeCallbacks callbacks;
  callbacks.on_environment = [&](const Environment& worker) {
    if (EnvironmentDifference(environment, worker)) other_environment = worker;
  };
  callbacks.stop = stop;
  GradeProfile profile;  // --profile: the cases graded in this run
  callbacks.on_case = [&](const SubmissionPlan&, const CaseResult& result) {
    profile.Add(result);
    const std::size_t i = *plan.Find(KeyOf(result));
    // Images go to the report folder now, so that the grader holds none (docs/grading.md).
    auto images = WriteCaseImages(result, plan.stems[i], report_dir);
    if (!images && !write_error) write_error = images.error().message;
    ReportCase reported = ToReportCase(result, images ? *images : CaseImages{});
    reported.points = points_of(result.id);
    if (!write_error && !other_environment) {
      if (auto appended = journal->Append(reported); !appended) {
        write_error = appended.error().message;
      }
    }
    finished[i] = std::move(reported);
    progress.Finished(result.status, terminal ? "" : CaseLine(result, CaseLineStyle::kGrade));
  };
  const auto grade_start = std::chrono::steady_clock::now();
  const GradeRun run = Grade(std::move(plans), config, callbacks);
  profile.wall = std::chrono::steady_clock::now() - grade_start;
  profile.workers = run.workers_started;
  profile.worker_startup = run.worker_startup;
  progress.Close();
  if (run.interrupted) {
    std::cerr << InterruptedLine(progress.done(), total) << "\n";
    return kExitInterrupted;
  }
  if (other_environment) {
    std::cerr << "error: a worker runs other parts than the machine's check ("
              << *EnvironmentDifference(environment, *other_environment)
              << "); the journal stops at its first case; grade again\n";
    return kExitBadInput;
  }
  if (write_error) {
    std::cerr << "error: " << *write_error << "\n" << KeptAfterWriteErrorLine() << "\n";
    return kExitBadInput;
  }

  // Grade reports every result it is given; a missing one is a bug, said plainly.
  if (const auto missing = FirstMissingResult(plan, finished)) {
    std::cerr << "error: no result for " << *missing << "\n";
    return kExitBadInput;
  }
  Report report = AssembleReport(plan, finished, environment);
  report.graded = true;
  if (terminal) {  // what the bar left out: each failure and its feedback
    for (const ReportCase& reported : report.cases) {
      if (Unexpected(reported.result.status)) {
        std::cout << CaseLine(reported.result, CaseLineStyle::kGrade) << "\n";
      }
    }
  }
  // Each submission's notes once (a changed initialiser is noted by every case it affects).
  std::map<std::string, std::set<std::string>> notes;
  for (const ReportCase& reported : report.cases) {
    notes[reported.result.submission].insert(reported.result.notes.begin(),
                                             reported.result.notes.end());
  }
  for (const auto& [submission, score] : ScoresOf(report)) {
    std::cout << ScoreLine(submission, score) << "\n";
    for (const std::string& note : notes[submission]) {
      std::cout << "  note: " << Printable(note) << "\n";
    }
  }
  if (auto written =
          WriteGradeReportFiles(report, report_dir, {.inline_images = args.inline_images});
      !written) {
    std::cerr << "error: " << written.error().message << "\n" << KeptAfterWriteErrorLine() << "\n";
    return kExitBadInput;
  }
  if (graded != nullptr) {
    graded->visibility = grading->visibility;
    graded->groups = grading->groups;
    graded->report_dir = report_dir;
    graded->report = report;
  }
  if (args.profile) std::cout << GradeProfileTable(profile, config.jobs);
  // Piped, the failures scrolled by among the passes: recap them (on a terminal they are above).
  if (!terminal) std::cout << RecapLines(report.cases, CaseLineStyle::kGrade);
  const StatusCounts& counts = progress.counts();
  std::cout << TotalsLine(counts);
  if (*shard) std::cout << " (shard " << ShardName(**shard) << ")";
  std::cout << "\n";
  std::cout << "report: " << (report_dir / kReportFile).string() << "\n";
  std::cout << "html report: " << (report_dir / kHtmlReportFile).string() << "\n";
  std::cout << "gradebook: " << (report_dir / kGradebookFile).string() << "\n";
  return ExitCodeOf(counts);
}

}  // namespace
}  // namespace shadecheck
