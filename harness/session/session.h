// What `run` and `grade` share around their cases: the plan (every case key in order, image
// stems, this shard's slice), resuming from the journal, the journal kept as cases finish, and
// the report assembled at the end. The commands supply what differs: where results come from
// (the runner in-process, or isolated workers) and what a grade adds (points, scores).
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "harness/cases/case_file.h"
#include "harness/cases/suite.h"
#include "harness/report/journal.h"
#include "harness/report/report.h"
#include "harness/report/report_json.h"  // StatusCounts
#include "harness/results/case_result.h"
#include "harness/runner/shard.h"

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

/// CheckCasesDefined (harness/runner/definedness.h) on `cases` of `suite`, with a compiler of its
/// own and a thread per core: the check a suite's cases pass when `run`, `grade` or `list` loads
/// it.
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

}  // namespace shadecheck
