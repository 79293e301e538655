#include "harness/session/run_profile.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <thread>
#include <utility>
#include <vector>

#include "harness/report/profile_json.h"

namespace shadecheck {
namespace {

// LP_NUM_THREADS when the run's reference threads already occupy every core: the cases' draws are
// small, so llvmpipe's rasteriser threads would only add hand-offs (docs/performance.md measures
// 0, 1 and 2).
constexpr int kLlvmpipeThreadsWhenBusy = 0;

// KiB per MiB, for getrusage's ru_maxrss (KiB on Linux).
constexpr double kKibPerMib = 1024.0;

/// The stage rows of `t` (`report_write` added to report), each with its total, share of the
/// sum and mean over `cases`, then the sum; the feedback row only `with_feedback`.
std::string StageTable(const StageTimes& t, std::chrono::nanoseconds report_write, double cases,
                       bool with_feedback) {
  std::vector<std::pair<const char*, StageTimes::Duration>> rows = {
      {"compile", t.compile},
      {"setup", t.setup},
      {"render", t.render},
      {"readback", t.readback},
      {"reference", t.reference},
      {"compare", t.compare},
      {"report", t.report + report_write}};
  if (with_feedback) rows.emplace_back("feedback", t.feedback);
  const double sum = Milliseconds(t.Sum() + report_write);
  std::string out;
  char line[200];
  std::snprintf(line, sizeof line, "%-10s %10s %7s %12s\n", "stage", "total ms", "share",
                "per case ms");
  out += line;
  for (const auto& [name, duration] : rows) {
    const double ms = Milliseconds(duration);
    std::snprintf(line, sizeof line, "%-10s %10.1f %6.1f%% %12.3f\n", name, ms,
                  sum > 0 ? 100.0 * ms / sum : 0.0, ms / cases);
    out += line;
  }
  std::snprintf(line, sizeof line, "%-10s %10.1f %6.1f%% %12.3f\n", "sum", sum, 100.0, sum / cases);
  out += line;
  return out;
}

/// Seconds of a getrusage time.
double Seconds(const timeval& time) {
  return static_cast<double>(time.tv_sec) + static_cast<double>(time.tv_usec) * 1e-6;
}

/// getrusage(`who`)'s CPU time and peak resident memory as a line: "<cpu> 3.30 s (user 3.14, sys
/// 0.16; <whose>); <memory> 165.4 MB".
std::string UsageLine(int who, const char* cpu, const char* whose, const char* memory) {
  rusage usage{};
  getrusage(who, &usage);
  char line[300];
  std::snprintf(line, sizeof line, "%s %.2f s (user %.2f, sys %.2f; %s); %s %.1f MB\n", cpu,
                Seconds(usage.ru_utime) + Seconds(usage.ru_stime), Seconds(usage.ru_utime),
                Seconds(usage.ru_stime), whose, memory,
                static_cast<double>(usage.ru_maxrss) / kKibPerMib);
  return line;
}

}  // namespace

int DefaultRunThreads() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

std::string ChooseLlvmpipeThreads(int reference_threads) {
  if (const char* set = std::getenv("LP_NUM_THREADS"); set != nullptr) return set;
  const int cores = DefaultRunThreads();
  const int chosen =
      reference_threads >= cores ? kLlvmpipeThreadsWhenBusy : cores - reference_threads;
  const std::string value = std::to_string(chosen);
  setenv("LP_NUM_THREADS", value.c_str(), 0);
  return value;
}

std::string ProfileTable(const RunResult& run, std::chrono::nanoseconds report_write,
                         const std::string& llvmpipe_threads) {
  const StageTimes& t = run.totals;
  const double sum = Milliseconds(t.Sum() + report_write);
  const double cases = run.cases.empty() ? 1.0 : static_cast<double>(run.cases.size());
  std::string out = StageTable(t, report_write, cases, /*with_feedback=*/false);
  char line[200];
  const double wall = Milliseconds(run.wall + report_write);
  std::snprintf(line, sizeof line,
                "wall %.1f ms for %zu cases (%.3f ms per case); %d reference threads, "
                "LP_NUM_THREADS=%s\n",
                wall, run.cases.size(), wall / cases, run.threads, llvmpipe_threads.c_str());
  out += line;
  const double overhead = sum - Milliseconds(t.render) - Milliseconds(t.reference);
  std::snprintf(line, sizeof line,
                "harness overhead (all but render and reference): %.1f ms, %.1f%% of the sum\n",
                overhead, sum > 0 ? 100.0 * overhead / sum : 0.0);
  out += line;
  long long compared = 0, cleared = 0;
  for (const CaseResult& result : run.cases) {
    if (!result.comparison) continue;
    compared += result.comparison->compared;
    cleared += result.comparison->cleared;
  }
  std::snprintf(
      line, sizeof line,
      "bands: %lld of %lld compared pixels cleared by the cheap check (%.1f%%), the "
      "rest computed\n",
      cleared, compared,
      compared > 0 ? 100.0 * static_cast<double>(cleared) / static_cast<double>(compared) : 0.0);
  out += line;
  out += UsageLine(RUSAGE_SELF, "process CPU time", "every thread, llvmpipe's too",
                   "peak resident memory");
  return out;
}

void GradeProfile::Add(const CaseResult& result) {
  if (result.times.Sum() == StageTimes::Duration::zero()) return;  // not judged in a worker
  totals += result.times;
  ++cases;
  if (result.times.feedback > StageTimes::Duration::zero()) {
    given_feedback += result.times;
    ++feedback_cases;
  }
}

std::string GradeProfileTable(const GradeProfile& profile, int jobs) {
  const double cases = profile.cases > 0 ? static_cast<double>(profile.cases) : 1.0;
  std::string out = StageTable(profile.totals, {}, cases, /*with_feedback=*/true);
  char line[300];
  const StageTimes& f = profile.given_feedback;
  const double own = Milliseconds(f.Sum() - f.feedback);
  const double feedback = Milliseconds(f.feedback);
  const double each =
      profile.feedback_cases > 0 ? static_cast<double>(profile.feedback_cases) : 1.0;
  std::snprintf(line, sizeof line,
                "feedback: %lld failing cases, %.3f ms each against %.3f ms of their own "
                "judging (%.3f of it)\n",
                static_cast<long long>(profile.feedback_cases), feedback / each, own / each,
                own > 0 ? feedback / own : 0.0);
  out += line;
  const double startup = Milliseconds(profile.worker_startup);
  std::snprintf(line, sizeof line,
                "workers: %d started, %.1f ms of start-up (exec, libraries, GL context), %.1f ms "
                "each\n",
                profile.workers, startup, profile.workers > 0 ? startup / profile.workers : 0.0);
  out += line;
  const double wall = Milliseconds(profile.wall);
  std::snprintf(line, sizeof line, "wall %.1f ms for %lld cases (%.3f ms per case), -j %d\n", wall,
                static_cast<long long>(profile.cases), wall / cases, jobs);
  out += line;
  out += UsageLine(RUSAGE_CHILDREN, "workers' CPU time", "llvmpipe's threads too",
                   "the largest worker's peak resident memory");
  return out;
}

}  // namespace shadecheck
