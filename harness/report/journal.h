// The journal: every finished case appended to the report folder at once, one JSON line each, so
// that a run killed part-way loses at most the case in flight and `run --resume` carries on.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "harness/report/report.h"

namespace shadecheck {

/// The journal's file name in the report folder.
inline constexpr std::string_view kJournalFile = "journal.jsonl";

/// What a journal holds: the environment of its header line, then the cases in the order they
/// finished.
struct JournalContents {
  Environment environment;
  std::vector<ReportCase> cases;
};

/// Reads `dir`'s journal. A last line without its newline (cut off by a kill) is left out; any
/// other bad line is an error `journal.jsonl:LINE: what is wrong`.
Result<JournalContents> ReadJournal(const std::filesystem::path& dir);

/// Appends cases to a journal; each Append is one write(2), so a killed process leaves whole
/// lines behind (and at most a torn last one).
class JournalWriter {
 public:
  /// A fresh journal in `dir` (created if missing) holding `contents` (header and cases), written
  /// atomically, then opened for appending.
  static Result<JournalWriter> Create(const std::filesystem::path& dir,
                                      const JournalContents& contents);
  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&&) = delete;
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  ~JournalWriter();

  /// Appends one case's line.
  Result<void> Append(const ReportCase& reported);

 private:
  JournalWriter(std::filesystem::path file, int fd) : file_(std::move(file)), fd_(fd) {}

  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace shadecheck
