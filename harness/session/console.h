// What `run`, `grade` and `merge` print about cases, and the exit code their statuses give: one
// line per case, the totals line, and the lines of an interrupted or resumed session.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "harness/report/report.h"
#include "harness/results/case_status.h"
#include "harness/results/case_result.h"
#include "harness/runner/shard.h"

namespace shadecheck {

/// Exit code: everything passed (or scored) as required.
inline constexpr int kExitPass = 0;
/// Exit code: a case failed or erred, or a mutation score is below the minimum.
inline constexpr int kExitFail = 1;
/// Exit code: bad input or usage; nothing was judged.
inline constexpr int kExitBadInput = 2;
/// Exit code when SIGINT or SIGTERM stopped a run (128 + SIGINT, as a shell reports it).
inline constexpr int kExitInterrupted = 130;

/// `text` with each control character (C0 and DEL) written as a C escape (`\n`, `\t`, `\x1b`):
/// a name from the file system, printed, stays on its line and cannot pass for another line.
std::string Printable(std::string_view text);

/// How a case line reads: `run`'s (the id, every message, the ambiguous and undefined pixel
/// counts) or `grade`'s (the submission and the id, the message of a case that did not pass or
/// passed by a corrected formula only).
enum class CaseLineStyle { kRun, kGrade };

/// `PASS  directional/basic  over 0`, `FAIL  directional/backlit  outside by 0.12 in r at (31, 7)
/// over 2816` (the pixel furthest outside its band, by how much and in which channel, then the
/// count of pixels outside), and the message on the next line.
std::string CaseLine(const CaseResult& result, CaseLineStyle style);

/// `N passed, N failed`, then the other statuses there are (`, N xfail`, `, N disagree`,
/// `, N errors`, `, N skipped`, `, N timeouts`, `, N crashes`, `, N missing`).
std::string TotalsLine(const StatusCounts& counts);

/// kExitPass when every case passed, xfailed or was skipped, else kExitFail.
int ExitCodeOf(const StatusCounts& counts);

/// The recap a session ends with, as ctest's "The following tests FAILED": a heading and one line
/// per case whose status is Unexpected (`  FAIL  directional/backlit  outside by 0.12 in r at
/// (31, 7)  over 31`, the
/// submission first in grade's style), in run order; empty when there is none.
std::string RecapLines(const std::vector<ReportCase>& cases, CaseLineStyle style);

/// `[#########.....................] 104/317  103 passed, 1 failed  0:07`: the progress of a
/// session on a terminal, the elapsed time in minutes and seconds.
std::string ProgressLine(std::size_t done, std::size_t total, const StatusCounts& counts,
                         std::chrono::steady_clock::duration elapsed);

/// Whether standard output is a terminal a progress line may be redrawn on (not a pipe, a file
/// or TERM=dumb).
bool StdoutIsTerminal();

/// Prints a session's case lines to `out` and, on a terminal, one progress line below them,
/// redrawn in place as cases finish; on a pipe or file only the case lines, so logs stay clean.
class ProgressConsole {
 public:
  /// `done` cases of `total` are finished already (resumed), with `counts`.
  ProgressConsole(std::ostream& out, bool terminal, std::size_t total, std::size_t done,
                  StatusCounts counts);
  /// Counts a finished case and prints `line` (when not empty) above the progress line.
  void Finished(CaseStatus status, const std::string& line);
  /// Erases the progress line; call before printing the session's last lines.
  void Close();

  /// The cases finished so far, resumed ones included, and their statuses.
  std::size_t done() const { return done_; }
  const StatusCounts& counts() const { return counts_; }

 private:
  void Draw();

  std::ostream& out_;
  bool terminal_;
  std::size_t total_;
  std::size_t done_;
  StatusCounts counts_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool drawn_ = false;
};

/// `report: DIR/report.json` and `html report: DIR/report.html`, a line each.
std::string ReportFileLines(const std::filesystem::path& report_dir);

/// The last lines of a session: TotalsLine of `counts`, with ` (shard I/N)` when sharded, then
/// ReportFileLines.
std::string SessionEndLines(const StatusCounts& counts, const std::optional<Shard>& shard,
                            const std::filesystem::path& report_dir);

/// `resuming: N of M cases from the journal`.
std::string ResumingLine(std::size_t resumed, std::size_t total);

/// `interrupted after N of M cases; continue with the same command and --resume`.
std::string InterruptedLine(std::size_t done, std::size_t total);

/// What a session says after a file of its report folder could not be written (a full disk): the
/// previous report files are whole and the finished cases are in the journal, for --resume.
std::string KeptAfterWriteErrorLine();

}  // namespace shadecheck
