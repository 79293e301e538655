#include "harness/cli/grade_command.h"

#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "harness/cases/case_file.h"
#include "harness/cases/toml_fields.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/suite_loader.h"
#include "harness/grade/grade_report.h"
#include "harness/grade/grader.h"
#include "harness/grade/rubric.h"
#include "harness/grade/worker.h"
#include "harness/grade/worker_protocol.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr int kBarWidth = 30;  // characters of the terminal progress bar

std::string Tag(CaseStatus status) {
  std::string tag(StatusName(status));
  std::transform(tag.begin(), tag.end(), tag.begin(), ::toupper);
  tag.resize(std::max<std::size_t>(tag.size(), 7), ' ');
  return tag;
}

std::string CaseLine(const SubmissionPlan& plan, const CaseResult& result) {
  std::string line = Tag(result.status) + " " + plan.submission + "  " + result.id;
  if (result.comparison) {
    char metrics[96];
    std::snprintf(metrics, sizeof metrics, "  max %.3g  over %lld",
                  result.comparison->max_abs_error,
                  static_cast<long long>(result.comparison->over_tolerance));
    line += metrics;
  }
  if (!result.message.empty() && result.status != CaseStatus::kPass) {
    line += "\n        " + result.message;
  }
  return line;
}

// `N passed, N failed` and the other statuses there are.
std::string Totals(const std::map<CaseStatus, int>& counts) {
  const auto count = [&counts](CaseStatus s) {
    const auto found = counts.find(s);
    return found == counts.end() ? 0 : found->second;
  };
  std::string line = std::to_string(count(CaseStatus::kPass)) + " passed, " +
                     std::to_string(count(CaseStatus::kFail)) + " failed";
  const std::pair<CaseStatus, const char*> kOthers[] = {
      {CaseStatus::kXfail, " xfail"},      {CaseStatus::kError, " errors"},
      {CaseStatus::kTimeout, " timeouts"}, {CaseStatus::kCrash, " crashes"},
      {CaseStatus::kMissing, " missing"},
  };
  for (const auto& [status, name] : kOthers) {
    if (count(status) > 0) line += ", " + std::to_string(count(status)) + name;
  }
  return line;
}

std::string ScoreLine(const std::string& submission, const Score& score) {
  return "score " + submission + ": " + FormatNumber(score.earned, 4) + " / " +
         FormatNumber(score.possible, 4) + "  (" + Totals(score.counts) + ")";
}

}  // namespace

void AddGradeCommand(CLI::App& app, GradeArgs& args, GradeWorkerArgs& worker_args) {
  CLI::App* grade = app.add_subcommand(
      "grade", "Grade submission folders (shader files by name) in isolated workers");
  grade->add_option("submissions", args.submissions, "Submission folders")->required();
  grade->add_option("--cases", args.cases, "Case folder (default: the project's cases/)");
  grade->add_option("--filter", args.filter, "Only case ids matching this glob (directional/*)");
  grade->add_option("--report-dir", args.report_dir, "Report folder (default: build/report)");
  grade->add_option("-j,--jobs", args.jobs, "Workers running at once")->check(CLI::PositiveNumber);
  grade->add_option("--timeout", args.timeout, "Wall-clock seconds per case (default 10)")
      ->check(CLI::PositiveNumber);
  grade->add_flag("--no-feedback", args.no_feedback,
                  "Do not try lighting variants on failing cases");

  CLI::App* worker = app.add_subcommand("grade-worker", "");
  worker->group("");  // hidden: started by grade
  worker->add_option("--submission", worker_args.submission)->required();
  worker->add_option("--cases", worker_args.cases);
  worker->add_option("--cpu-seconds", worker_args.cpu_seconds);
  worker->add_flag("--no-feedback", worker_args.no_feedback);
  worker->add_option("case_ids", worker_args.case_ids);
}

int RunGradeCommand(const GradeArgs& args) {
  auto loaded = LoadSuite(args.cases, {});
  if (!loaded) {
    std::cerr << loaded.error().message << "\n";
    return kExitBadInput;
  }
  Suite suite = std::move(*loaded);
  if (!args.filter.empty()) {
    std::erase_if(suite.cases, [&args](const CaseSpec& spec) {
      return ::fnmatch(args.filter.c_str(), spec.id.c_str(), 0) != 0;
    });
    if (suite.cases.empty()) {
      std::cerr << "error: no case matches --filter '" << args.filter << "'\n";
      return kExitBadInput;
    }
  }
  std::vector<std::string> ids;
  for (const CaseSpec& spec : suite.cases) ids.push_back(spec.id);

  const fs::path rubric_file = CaseFolder(args.cases) / kRubricFile;
  Rubric rubric;
  if (fs::exists(rubric_file)) {
    // Globs are checked against every case, so that --filter does not make a rubric invalid.
    auto all = LoadSuite(args.cases, {});
    std::vector<std::string> all_ids;
    for (const CaseSpec& spec : all->cases) all_ids.push_back(spec.id);
    auto read = LoadRubric(rubric_file, all_ids);
    if (!read) {
      std::cerr << read.error().message << "\n";
      return kExitBadInput;
    }
    rubric = std::move(*read);
  } else {
    rubric = OnePointEach(ids);
  }
  const std::map<std::string, double> points = CasePoints(rubric, ids);

  std::vector<SubmissionPlan> plans;
  for (const std::string& submission : args.submissions) {
    if (!fs::is_directory(submission)) {
      std::cerr << "error: " << submission
                << ": no such submission folder; its cases are graded missing\n";
    }
    plans.push_back(PlanSubmission(suite, submission));
  }

  GradeConfig config;
  config.worker_binary = fs::canonical("/proc/self/exe").string();
  config.cases = args.cases;
  config.jobs = args.jobs;
  if (args.timeout > 0.0) config.timeout_seconds = args.timeout;
  // llvmpipe's threads share the cores with the other workers: one each once -j fills them.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  config.llvmpipe_threads = std::max(1, cores / std::max(1, args.jobs));
  config.feedback = !args.no_feedback;

  const bool terminal = ::isatty(STDOUT_FILENO) != 0;
  const std::size_t total = plans.size() * suite.cases.size();
  std::size_t done = 0;
  std::map<CaseStatus, int> counts;
  std::map<std::string, std::size_t> finished_per_plan;
  const GradeRun run =
      Grade(std::move(plans), config, [&](const SubmissionPlan& plan, const CaseResult& result) {
        ++done;
        ++counts[result.status];
        if (terminal) {
          const std::size_t filled = total == 0 ? kBarWidth : done * kBarWidth / total;
          std::cout << "\r[" << std::string(filled, '#') << std::string(kBarWidth - filled, '.')
                    << "] " << done << "/" << total << "  " << Totals(counts) << "\x1b[K"
                    << std::flush;
        } else {
          std::cout << CaseLine(plan, result) << std::endl;
        }
      });
  if (terminal) std::cout << "\n";

  RunResult report;
  report.environment = run.environment;
  std::vector<std::pair<std::string, Score>> scores;
  for (const SubmissionPlan& plan : run.submissions) {
    report.cases.insert(report.cases.end(), plan.results.begin(), plan.results.end());
    scores.emplace_back(plan.submission, ScoreOf(points, plan.results));
    std::cout << ScoreLine(plan.submission, scores.back().second) << "\n";
  }
  const fs::path report_dir =
      args.report_dir.empty() ? ExecutableDir() / "report" : fs::path(args.report_dir);
  if (auto written = WriteGradeReport(report, scores, report_dir); !written) {
    std::cerr << "error: " << written.error().message << "\n";
    return kExitBadInput;
  }
  std::cout << Totals(counts) << "\n";
  std::cout << "report: " << (report_dir / "report.json").string() << "\n";
  std::cout << "gradebook: " << (report_dir / kGradebookFile).string() << "\n";
  for (const auto& [status, count] : counts) {
    if (status != CaseStatus::kPass && status != CaseStatus::kXfail && count > 0) {
      return kExitFail;
    }
  }
  return kExitPass;
}

int RunGradeWorkerCommand(const GradeWorkerArgs& args) {
  const fs::path project_shaders = (ProjectDir() / "shaders").lexically_normal();
  auto loaded = LoadSuite(args.cases, {args.submission, project_shaders.string()});
  if (!loaded) {
    std::cerr << loaded.error().message << "\n";
    return kExitBadInput;
  }
  Suite suite = std::move(*loaded);
  std::map<std::string, const CaseSpec*> by_id;
  for (const CaseSpec& spec : suite.cases) by_id[spec.id] = &spec;
  std::vector<CaseSpec> cases;
  for (const std::string& id : args.case_ids) {
    const auto found = by_id.find(id);
    if (found == by_id.end()) {
      std::cerr << "error: no case '" << id << "'\n";
      return kExitBadInput;
    }
    cases.push_back(*found->second);
  }
  suite.cases = std::move(cases);
  const WorkerOptions options{.cpu_seconds = args.cpu_seconds,
                              .feedback = !args.no_feedback,
                              .lecture_sources = project_shaders};
  if (auto served = ServeWorker(suite, options, kWorkerMessageFd); !served) {
    std::cerr << "error: " << served.error().message << "\n";
    return kExitBadInput;
  }
  return kExitPass;
}

}  // namespace shadecheck
