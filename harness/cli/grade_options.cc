#include "harness/cli/grade_options.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>

#include <CLI/CLI.hpp>

#include "harness/cases/toml_fields.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/grade/mutant_images.h"  // kFeedbackCacheFolder
#include "harness/grade/platform_results.h"

namespace shadecheck {
namespace {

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
  grade
      ->add_option("--time-budget", args.time_budget,
                   "Seconds the whole grade must fit in (a platform's job limit): each case's "
                   "timeout becomes its share, 0.5 to 10 s (docs/platforms.md)")
      ->check(TimeoutSeconds())
      ->excludes(timeout);
  grade->add_flag(
      "--no-feedback", args.no_feedback,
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
      grade
          ->add_option("--platform", args.platform,
                       "Also write this platform's results file for the one submission: "
                       "gradescope, prairielearn or classroom (docs/platforms.md)")
          ->check(CLI::IsMember(PlatformNames()));
  grade
      ->add_option("--platform-file", args.platform_file,
                   "Where the platform's results file goes (Gradescope: "
                   "/autograder/results/results.json, PrairieLearn: /grade/results/results.json)")
      ->needs(platform);
  platform->needs(grade->get_option("--platform-file"));
}

Result<void> CheckSubmissionsDistinct(const std::vector<std::string>& submissions) {
  std::map<std::string, std::string> given;  // SubmissionIdentity -> the folder as first given
  for (const std::string& submission : submissions) {
    const auto [first, inserted] = given.try_emplace(SubmissionIdentity(submission), submission);
    if (!inserted) {
      return Fail("error: " + Printable(submission) + ": submission given twice" +
                  (first->second == submission ? "" : " (as " + Printable(first->second) + ")"));
    }
  }
  return {};
}

GradeConfig GradeConfigOf(const GradeArgs& args, const SuiteChoice& choice,
                          const SuiteGrading& grading, std::size_t cases,
                          const std::filesystem::path& report_dir) {
  GradeConfig config;
  config.worker_binary = std::filesystem::canonical("/proc/self/exe").string();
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
    config.timeout_seconds = BudgetTimeout(args.time_budget, cases, config.jobs);
    std::cout << "time budget " << FormatNumber(args.time_budget)
              << " s: " << FormatNumber(config.timeout_seconds, 3) << " s per case (" << cases
              << " cases, -j " << config.jobs << ")\n";
  }
  // llvmpipe's threads share the cores with the other workers: one each once -j fills them.
  config.llvmpipe_threads = std::max(1, cores / std::max(1, config.jobs));
  config.feedback = !args.no_feedback;
  config.feedback_cache = (report_dir / std::string(kFeedbackCacheFolder)).string();
  config.initializers_graded = grading.initializers_graded;
  config.formulas = grading.formulas;
  return config;
}

}  // namespace shadecheck
