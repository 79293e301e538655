// What `run`, `grade` and `merge` share around their cases: the report folder's lock, the plan
// (every case key in order, image stems, this shard's slice), resuming from the journal, the
// journal kept as cases finish, the report assembled at the end and its files written; the
// Session runs them in order. The commands supply what differs: where results come from (the
// runner in-process, or isolated workers) and what a grade adds (points, scores).
#pragma once

#include <cstddef>
#include <expected>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "harness/cases/case_file.h"
#include "harness/cases/suite.h"
#include "harness/report/journal.h"
#include "harness/report/report.h"
#include "harness/report/report_json.h"    // StatusCounts
#include "harness/report/report_writer.h"  // ReportFileOptions
#include "harness/results/case_result.h"
#include "harness/runner/shard.h"
#include "harness/session/console.h"
#include "harness/session/folder_lock.h"

namespace shadecheck {

/// Which cases a command takes, as ctest's -R/-E and gtest's filter: ids matching any of
/// `filters` (every id when there is none), less those matching any of `excludes`. Globs are
/// fnmatch patterns over the whole id; empty ones are ignored.
struct CaseSelection {
  std::vector<std::string> filters;   // --filter, repeatable
  std::vector<std::string> excludes;  // --exclude, repeatable

  /// Whether no glob is given (empty ones aside).
  bool empty() const;
};

/// The cases `selection` selects, in order; none left is an error naming the globs.
Result<std::vector<CaseSpec>> SelectCases(std::vector<CaseSpec> cases,
                                          const CaseSelection& selection);

/// The checks a suite passes when `run`, `grade` or `list` loads it, on the own shaders of the
/// bindings `cases` use, compiled once with a compiler of its own: each binding binds only its
/// shader's uniforms (CheckBoundUniformsDeclared, harness/runner/uniforms.h), then
/// CheckCasesDefined (harness/runner/definedness.h) on a thread per core.
Result<void> CheckCasesDefinedAtLoad(const Suite& suite, const std::vector<CaseSpec>& cases);

/// The cases of one run or grade in order, and the slice of them this process runs.
struct SessionPlan {
  std::vector<CaseKey> items;         // every (submission, case) of the whole run, in run order
  std::vector<std::string> stems;     // image stem of each item, unique over the whole run
  std::optional<Shard> shard;         // nullopt: not sharded
  std::vector<std::size_t> selected;  // positions in items this process runs, in order

  /// The position in items of `key` if this process runs it.
  std::optional<std::size_t> Find(const CaseKey& key) const;
  /// ShardInfo of the report, when sharded.
  std::optional<ShardInfo> shard_info() const;

 private:
  friend SessionPlan PlanSession(std::vector<CaseKey> items, std::optional<Shard> shard);
  std::map<CaseKey, std::size_t> index_of_;  // selected items only
};

/// Plans `items` (in run order) for `shard`: stems over all of them (so every shard names a
/// case's images alike), then the shard's slice (docs/scaling.md).
SessionPlan PlanSession(std::vector<CaseKey> items, std::optional<Shard> shard);

/// Results by position in the plan's items: the journal's when resuming, then as cases finish.
using Finished = std::vector<std::optional<ReportCase>>;

/// The statuses of the finished cases (a resumed session's journal).
StatusCounts CountFinished(const Finished& finished);

/// What a resumed session starts from.
struct Resumed {
  Finished finished;        // one entry per plan item; the journal's cases set
  std::size_t count = 0;    // items the journal had
  Environment environment;  // the journal's
};

/// Reads `report_dir`'s journal for `plan`; a journaled case the plan does not run is an error
/// naming the journal, the case and the options to repeat (`same_options`, e.g. "--cases,
/// --filter and --shard"). A case journaled twice counts once, its later entry kept.
Result<Resumed> ResumeSession(const std::filesystem::path& report_dir, const SessionPlan& plan,
                              std::string_view same_options);

/// Whether `environment` may continue a journal of `resumed`'s: else an error
/// `REPORT_DIR/journal.jsonl: WHAT DIFFERS; COMMAND again without --resume`.
Result<void> CheckResumedEnvironment(const Resumed& resumed, const Environment& environment,
                                     const std::filesystem::path& report_dir,
                                     std::string_view command);

/// Starts `report_dir`'s journal afresh for `environment` with the finished cases of the plan's
/// slice, after removing the temporaries an interrupted write left there.
Result<JournalWriter> OpenSessionJournal(const std::filesystem::path& report_dir,
                                         const Environment& environment, const SessionPlan& plan,
                                         const Finished& finished);

/// The report of the plan's slice: its finished cases in run order, the environment, the shard.
/// Items without a result are left out (FirstMissingResult).
Report AssembleReport(const SessionPlan& plan, Finished& finished, const Environment& environment);

/// The first item of the plan's slice without a result, as StemName gives it.
std::optional<std::string> FirstMissingResult(const SessionPlan& plan, const Finished& finished);

/// What a session's command says of itself and adds to its cases.
struct SessionOptions {
  std::filesystem::path report_dir;
  bool resume = false;            // continue report_dir's journal (--resume)
  std::string_view command;       // "run", "grade": in "COMMAND again without --resume"
  std::string_view same_options;  // what a resume repeats: "--cases, --filter and --shard"
  // What the command adds to each case's report entry, the journal's ones too (grade: points).
  std::function<void(ReportCase&)> amend;
};

/// Why a session ended without its report: the lines saying so, for stderr.
struct SessionStop {
  bool interrupted = false;  // by SIGINT or SIGTERM, with cases left to do
  std::string message;       // one line or more, without the last newline
};

/// Writes a report's files into a folder (WriteReportFiles, or grade's WriteGradeReportFiles).
using ReportFilesWriter = std::function<Result<void>(const Report&, const std::filesystem::path&,
                                                     const ReportFileOptions&)>;

/// One session over a report folder, in the order of its steps:
///   1. Open:   lock the folder, from before its journal is read to the last report file.
///   2. Plan:   the items in run order and this shard's slice; when resuming, the journal's cases.
///   3. Start:  the environment checked against the journal's, the journal opened afresh with
///              the cases kept, the resuming line and the progress console.
///   4. Record: each case as it finishes: its images, its journal entry, its line.
///   5. Finish: the report of the slice, unless interrupted or a file could not be written.
///   6. Write:  the report files.
/// A session that only writes a report (merge) opens and writes.
class Session {
 public:
  /// Step 1; fails when another process holds the folder.
  static Result<Session> Open(SessionOptions options);

  /// Step 2: plans `items` for `shard` (PlanSession) and, when resuming, reads the journal
  /// (ResumeSession), amending its cases.
  Result<void> Plan(std::vector<CaseKey> items, std::optional<Shard> shard);
  const SessionPlan& plan() const { return plan_; }
  /// Whether item `i` of the plan has its result (from the journal, or recorded).
  bool HasResult(std::size_t i) const { return finished_[i].has_value(); }

  /// Step 3, with the parts the cases run on: the journal's must be the same
  /// (CheckResumedEnvironment). Case lines and the progress go to `out`, a bar too on a
  /// `terminal`.
  Result<void> Start(const Environment& environment, std::ostream& out, bool terminal);

  /// Step 4 for item `i` of the plan: writes `result`'s images into the report folder and empties
  /// its pixels, keeps its report entry (amended), appends it to the journal and prints `line`
  /// (none when empty). After a write failure, or once Reject()ed, the journal takes no more
  /// cases and Finish fails.
  void Record(std::size_t i, CaseResult& result, const std::string& line);
  /// The journal takes no more cases and Finish fails with `message`: the cases recorded from now
  /// on may not be resumed (a worker ran on other parts).
  void Reject(std::string message);
  /// Whether a file of the report folder could not be written.
  bool failed() const { return write_error_.has_value(); }
  /// After Start: the statuses of the cases finished so far, resumed ones included.
  const StatusCounts& counts() const { return progress_->counts(); }

  /// Step 5: closes the progress line; then stops when `interrupted` left cases to do, when
  /// Reject()ed, when a file could not be written (saying the journal keeps the finished cases)
  /// or when a case has no result; else the report of the slice (AssembleReport).
  std::expected<Report, SessionStop> Finish(bool interrupted);

  /// Step 6: `write`s `report`'s files into the report folder; an error reads `error: ...`, and
  /// says that the journal keeps the finished cases when there is one.
  Result<void> Write(const Report& report, const ReportFilesWriter& write,
                     const ReportFileOptions& options) const;

  const std::filesystem::path& report_dir() const { return options_.report_dir; }

 private:
  Session(SessionOptions options, FolderLock lock)
      : options_(std::move(options)), lock_(std::move(lock)) {}

  SessionOptions options_;
  FolderLock lock_;
  SessionPlan plan_;
  Finished finished_;
  std::optional<Resumed> resumed_;  // its finished cases moved to finished_
  Environment environment_;
  std::optional<JournalWriter> journal_;
  std::optional<ProgressConsole> progress_;
  std::optional<std::string> write_error_;  // the first failure to write the report folder
  std::optional<std::string> rejected_;     // Reject()'s message
};

}  // namespace shadecheck
