#include "harness/report/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include <nlohmann/json.hpp>

#include "harness/report/report_reader.h"
#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr int kJournalVersion = 1;  // the header's "journal" value; bumped with the line format
// A journal holds what report.json does, a line per case: the same limit.
constexpr FileKind kJournalFileKind{"the journal", kMaxReportFileBytes};

std::string Line(const nlohmann::ordered_json& json) {
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string HeaderLine(const Environment& environment) {
  nlohmann::ordered_json header;
  header["journal"] = kJournalVersion;
  header["environment"] = EnvironmentJson(environment);
  return Line(header);
}

}  // namespace

Result<JournalContents> ReadJournal(const fs::path& dir) {
  const fs::path file = dir / kJournalFile;
  std::error_code error;
  if (!fs::exists(fs::symlink_status(file, error))) {
    return Fail(file.string() + ": no journal to resume from (run without --resume first)");
  }
  auto read = ReadFile(file, kJournalFileKind);
  if (!read) return std::unexpected(read.error());
  const std::string& text = *read;
  JournalContents contents;
  std::size_t begin = 0;
  int line = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;  // torn last line: the case in flight
    ++line;
    const std::string where = file.string() + ":" + std::to_string(line);
    auto parsed = ParseJson(std::string_view(text).substr(begin, end - begin),
                            SourcePos{file.string(), line, 1});
    if (!parsed) return std::unexpected(parsed.error());
    const nlohmann::json& json = *parsed;
    if (line == 1) {
      if (!json.is_object() || !json.contains("journal") || json["journal"] != kJournalVersion) {
        return Fail(where + ": not a shadecheck journal header (version " +
                    std::to_string(kJournalVersion) + ")");
      }
      auto environment = EnvironmentFromJson(json.value("environment", nlohmann::json()), where);
      if (!environment) return std::unexpected(environment.error());
      contents.environment = std::move(*environment);
    } else {
      auto reported = CaseFromJson(json, where);
      if (!reported) return std::unexpected(reported.error());
      SHADECHECK_RETURN_IF_ERROR(CheckImagePaths(*reported, dir, where));
      contents.cases.push_back(std::move(*reported));
    }
    begin = end + 1;
  }
  if (line == 0) return Fail(file.string() + ": empty journal (no header line)");
  return contents;
}

Result<JournalWriter> JournalWriter::Create(const fs::path& dir, const JournalContents& contents) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return Fail(dir.string() + ": cannot create folder: " + error.message());
  std::string text = HeaderLine(contents.environment);
  for (const ReportCase& reported : contents.cases) text += Line(CaseJson(reported));
  const fs::path file = dir / kJournalFile;
  if (auto written = WriteFileAtomically(file, text); !written) {
    return std::unexpected(written.error());
  }
  const int fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) {
    return Fail(file.string() +
                ": cannot open for appending: " + std::generic_category().message(errno));
  }
  return JournalWriter(file, fd);
}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : file_(std::move(other.file_)), fd_(other.fd_) {
  other.fd_ = -1;
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

Result<void> JournalWriter::Append(const ReportCase& reported) {
  const std::string line = Line(CaseJson(reported));
  // One write(2) with O_APPEND: the kernel has the whole line once it returns.
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      return Fail(file_.string() + ": cannot append: " + std::generic_category().message(errno));
    }
    written += static_cast<std::size_t>(n);
  }
  return {};
}

}  // namespace shadecheck
