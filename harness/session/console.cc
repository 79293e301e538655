#include "harness/session/console.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "harness/report/report.h"  // kReportFile, kHtmlReportFile

namespace shadecheck {
namespace {

constexpr std::size_t kRunTagWidth = 5;         // "PASS ", "FAIL ", "XFAIL"; longer tags stay whole
constexpr std::size_t kGradeTagWidth = 7;       // "PASS   ", "TIMEOUT", "MISSING"
constexpr std::size_t kBarWidth = 30;           // characters of the progress bar
constexpr const char* kEraseLine = "\r\x1b[K";  // to the line's start, then clear it

constexpr unsigned char kFirstPrintable = 0x20;  // below: C0 control characters
constexpr unsigned char kDelete = 0x7f;

// `text` as Printable gives it, but each line end kept and the next line indented by `indent`.
std::string PrintableLines(std::string_view text, std::string_view indent) {
  std::string out;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    if (at > 0) out += "\n" + std::string(indent);
    out += Printable(text.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

// The message of `result` with its submission's name, wherever it is quoted (`alice: no such
// submission folder`, `alice/spot.frag:3: ...`), made Printable: a name's line end is no line's.
std::string MessageOf(const CaseResult& result) {
  std::string message = ReportedMessage(result);
  const std::string printable = Printable(result.submission);
  if (printable == result.submission) return message;
  for (std::size_t at = 0; (at = message.find(result.submission, at)) != std::string::npos;
       at += printable.size()) {
    message.replace(at, result.submission.size(), printable);
  }
  return message;
}

// The status in capitals, padded to `width`.
std::string Tag(CaseStatus status, std::size_t width) {
  std::string tag(StatusName(status));
  std::transform(tag.begin(), tag.end(), tag.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  tag.resize(std::max(tag.size(), width), ' ');
  return tag;
}

// The worst violation of a comparison with pixels outside their band: how far outside, its
// channel and pixel ("  outside by 0.12 in r at (31, 7)"; "  non-finite in r at (31, 7)" for a
// NaN or infinite output); without bands, how far the largest error is over the tolerance. Empty
// when no pixel outside is located (a size mismatch; only undefined pixels failing, strict).
std::string WorstViolation(const CompareResult& c) {
  int x = c.worst.x;
  int y = c.worst.y;
  int channel = c.worst.channel;
  double outside = -c.worst.margin;
  if (!c.used_bands) {
    x = c.max_x;
    y = c.max_y;
    channel = c.max_channel;
    outside = c.max_abs_error - c.abs_tolerance;
  }
  if (x < 0 || y < 0 || !(outside > 0.0)) return "";
  const std::string name(ChannelName(channel));
  char text[160];
  if (std::isfinite(outside)) {
    std::snprintf(text, sizeof text, "  outside by %.3g in %s at (%d, %d)", outside, name.c_str(),
                  x, y);
  } else {
    std::snprintf(text, sizeof text, "  non-finite in %s at (%d, %d)", name.c_str(), x, y);
  }
  return text;
}

// A case line's first line: the tag, the submission in grade's style, the id and the metrics:
// the worst violation of a case with pixels outside their band, and their count.
std::string CaseHead(const CaseResult& result, CaseLineStyle style) {
  const bool run = style == CaseLineStyle::kRun;
  std::string line = Tag(result.status, run ? kRunTagWidth : kGradeTagWidth) + " ";
  if (!run) line += Printable(result.submission) + "  ";
  line += Printable(result.id);
  if (result.comparison) {
    const CompareResult& c = *result.comparison;
    if (c.over_tolerance > 0) line += WorstViolation(c);
    char metrics[160];
    std::snprintf(metrics, sizeof metrics, "  over %lld", static_cast<long long>(c.over_tolerance));
    line += metrics;
    if (run && (c.ambiguous > 0 || c.undefined > 0)) {
      std::snprintf(metrics, sizeof metrics, "  ambiguous %lld  undefined %lld",
                    static_cast<long long>(c.ambiguous), static_cast<long long>(c.undefined));
      line += metrics;
    }
  }
  return line;
}

}  // namespace

std::string Printable(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= kFirstPrintable && byte != kDelete) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", byte);
      out += escape;
    }
  }
  return out;
}

std::string CaseLine(const CaseResult& result, CaseLineStyle style) {
  const bool run = style == CaseLineStyle::kRun;
  std::string line = CaseHead(result, style);
  const bool show_message =
      run || result.status != CaseStatus::kPass || result.grade.matched == kFixedFormula;
  if (const std::string message = MessageOf(result); !message.empty() && show_message) {
    // Every line of the message indented: none can start where a score or a case line does.
    const std::string_view indent = run ? "      " : "        ";
    line += "\n" + std::string(indent) + PrintableLines(message, indent);
  }
  return line;
}

std::string TotalsLine(const StatusCounts& counts) {
  std::string line;
  for (const StatusRow& row : kStatuses) {
    const std::int64_t count = counts.*row.count;
    const bool always = row.status == CaseStatus::kPass || row.status == CaseStatus::kFail;
    if (count == 0 && !always) continue;
    line += (line.empty() ? "" : ", ") + std::to_string(count) + " " + std::string(row.count_name);
  }
  return line;
}

std::string RecapLines(const std::vector<ReportCase>& cases, CaseLineStyle style) {
  std::string lines;
  for (const ReportCase& reported : cases) {
    const CaseResult& result = reported.result;
    if (!Unexpected(result.status)) continue;
    lines += "  " + CaseHead(result, style);
    // The message's first line after the metrics: one line per case.
    if (const std::string message = MessageOf(result); !message.empty()) {
      lines += "  " + Printable(std::string_view(message).substr(0, message.find('\n')));
    }
    lines += "\n";
  }
  if (lines.empty()) return lines;
  return "The following cases did not pass:\n" + lines;
}

std::string ProgressLine(std::size_t done, std::size_t total, const StatusCounts& counts,
                         std::chrono::steady_clock::duration elapsed) {
  const std::size_t filled = total == 0 ? kBarWidth : std::min(done, total) * kBarWidth / total;
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(elapsed).count();
  char clock[32];
  std::snprintf(clock, sizeof clock, "%lld:%02lld", static_cast<long long>(seconds / 60),
                static_cast<long long>(seconds % 60));
  return "[" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "] " +
         std::to_string(done) + "/" + std::to_string(total) + "  " + TotalsLine(counts) + "  " +
         clock;
}

bool StdoutIsTerminal() {
  const char* term = std::getenv("TERM");
  return ::isatty(STDOUT_FILENO) != 0 && !(term != nullptr && std::strcmp(term, "dumb") == 0);
}

ProgressConsole::ProgressConsole(std::ostream& out, bool terminal, std::size_t total,
                                 std::size_t done, StatusCounts counts)
    : out_(out), terminal_(terminal), total_(total), done_(done), counts_(counts) {
  if (terminal_) Draw();
}

void ProgressConsole::Finished(CaseStatus status, const std::string& line) {
  ++done_;
  counts_.Add(status);
  if (!line.empty()) {
    if (drawn_) out_ << kEraseLine;
    out_ << line << "\n";
    drawn_ = false;
  }
  if (terminal_) {
    Draw();
  } else {
    out_.flush();
  }
}

void ProgressConsole::Close() {
  if (drawn_) out_ << kEraseLine << std::flush;
  drawn_ = false;
}

void ProgressConsole::Draw() {
  out_ << kEraseLine
       << ProgressLine(done_, total_, counts_, std::chrono::steady_clock::now() - start_)
       << std::flush;
  drawn_ = true;
}

int ExitCodeOf(const StatusCounts& counts) {
  for (const StatusRow& row : kStatuses) {
    if (row.unexpected && counts.*row.count > 0) return kExitFail;
  }
  return kExitPass;
}

std::string ReportFileLines(const std::filesystem::path& report_dir) {
  return "report: " + (report_dir / kReportFile).string() + "\n" +
         "html report: " + (report_dir / kHtmlReportFile).string() + "\n";
}

std::string SessionEndLines(const StatusCounts& counts, const std::optional<Shard>& shard,
                            const std::filesystem::path& report_dir) {
  return TotalsLine(counts) + (shard ? " (shard " + ShardName(*shard) + ")" : "") + "\n" +
         ReportFileLines(report_dir);
}

std::string ResumingLine(std::size_t resumed, std::size_t total) {
  return "resuming: " + std::to_string(resumed) + " of " + std::to_string(total) +
         " cases from the journal";
}

std::string InterruptedLine(std::size_t done, std::size_t total) {
  return "interrupted after " + std::to_string(done) + " of " + std::to_string(total) +
         " cases; continue with the same command and --resume";
}

std::string KeptAfterWriteErrorLine() {
  return "the report folder keeps its previous report files, and the finished cases are in its "
         "journal: make room and continue with the same command and --resume";
}

}  // namespace shadecheck
