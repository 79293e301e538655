// What running one case produced; the report writers read these, nothing else.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/compare/comparator.h"
#include "harness/results/case_status.h"
#include "harness/results/environment.h"
#include "harness/results/grade_outcome.h"

namespace shadecheck {

/// Time spent in each stage (steady_clock), for one case or summed over a run.
struct StageTimes {
  using Duration = std::chrono::nanoseconds;
  Duration compile{0};    // glslang, SPIR-V validation, the driver's link; a program's first case
  Duration setup{0};      // uniforms resolved, reference models and meshes built
  Duration render{0};     // uniforms, vertex buffers, draws and glFinish (llvmpipe's draw)
  Duration readback{0};   // glReadPixels of the finished frame
  Duration reference{0};  // reference::Draw: vertex stage, rasterisation, values and bands
  Duration compare{0};    // Compare and the case's verdict
  Duration report{0};     // keeping images and the per-case callback (progress output)
  Duration feedback{0};   // grade: a failing case's reruns with altered formulas; 0 under run

  /// The sum of the eight stages.
  Duration Sum() const {
    return compile + setup + render + readback + reference + compare + report + feedback;
  }
  StageTimes& operator+=(const StageTimes& other) {
    compile += other.compile;
    setup += other.setup;
    render += other.render;
    readback += other.readback;
    reference += other.reference;
    compare += other.compare;
    report += other.report;
    feedback += other.feedback;
    return *this;
  }
};

/// One case's outcome.
struct CaseResult {
  std::string id;           // stable case id
  std::string submission;   // the submission folder as given on the command line; empty for run
  std::string shader;       // shader name
  std::string path;         // case file
  std::string description;  // the case file's description
  std::vector<std::string> effects;  // the effects simulated, reference and set-up alike
  CaseStatus status = CaseStatus::kError;
  // Why the case has its status, and nothing else (a report adds grade's parts: ReportedMessage):
  // kError: `path:line:col: what is wrong`; kXfail, kSkip: the reason; kFail of an xfail case: why
  // its pass is unexpected; kTimeout, kCrash, kMissing: what happened; kDisagree: the count and
  // first positions of the disagreeing pixels; a golden case: how far it strays from its image; a
  // pass by a corrected formula: which; else empty.
  std::string message;
  // Judged against its recorded golden image (docs/cases.md#golden-images): "same as before",
  // not "correct".
  bool golden = false;
  std::optional<CompareResult> comparison;  // present for kPass, kXfail, kFail and kDisagree
  // What the shader's author should know that the verdict does not judge, e.g. "alice/phong.frag:
  // 23: uniform 'diffuse_albedo' is initialised to ..., the lecture's ..."; each one line.
  std::vector<std::string> notes;
  std::int64_t depth_ties = 0;  // pixels excluded because two depths were within uncertainty
  // Images, kept for failing cases (or all, see Runner::set_keep_images); row 0 at the bottom.
  int width = 0;
  int height = 0;
  std::vector<float> expected;  // width * height * 4
  std::vector<float> actual;    // width * height * 4
  StageTimes times;             // where this case's time went
  GradeOutcome grade;           // what grade adds; empty under every other command
};

/// The message a report gives `result`: its `message`, then grade's feedback sentence or why
/// there is none, then that it was retried, joined by "; " (docs/report.md's `message`).
std::string ReportedMessage(const CaseResult& result);

/// Sets `result`'s message and the grade parts ReportedMessage adds from `reported`, a report's
/// message, given its submission, status, and `grade`'s feedback sentence and `retried` as the
/// report has them: then ReportedMessage(result) == reported.
void ReadReportedMessage(std::string_view reported, CaseResult& result);

/// The key a case is known by across plans, journals, shards, merges and baselines: one case of
/// one submission (`submission` empty outside `grade`).
struct CaseKey {
  std::string submission;
  std::string case_id;

  auto operator<=>(const CaseKey&) const = default;
};

/// The key of `result`.
inline CaseKey KeyOf(const CaseResult& result) { return {result.submission, result.id}; }

/// A whole run.
struct RunResult {
  Environment environment;
  std::vector<CaseResult> cases;     // in case-id order
  StageTimes totals;                 // the cases' times summed (stages overlap across threads)
  std::chrono::nanoseconds wall{0};  // Runner::Run from start to end
  int threads = 1;                   // threads that computed references (Runner::set_threads)
  bool profiled = false;             // report.json carries the times (`run --profile`)
};

}  // namespace shadecheck
