#include "harness/grade/grade_report.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr int kJsonIndent = 2;  // as report_writer's
constexpr std::string_view kReportFile = "report.json";
constexpr std::string_view kTemporarySuffix = ".tmp";

constexpr std::array kStatuses = {CaseStatus::kPass,   CaseStatus::kXfail,   CaseStatus::kFail,
                                  CaseStatus::kError,  CaseStatus::kTimeout, CaseStatus::kCrash,
                                  CaseStatus::kMissing};

Result<void> WriteAtomically(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + std::string(kTemporarySuffix);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) return Fail(temporary.string() + ": cannot write");
  }
  std::error_code error;
  fs::rename(temporary, file, error);
  if (error)
    return Fail(file.string() + ": cannot rename the temporary file to it: " + error.message());
  return {};
}

}  // namespace

nlohmann::ordered_json GradesJson(const std::vector<std::pair<std::string, Score>>& scores) {
  nlohmann::ordered_json grades = nlohmann::ordered_json::array();
  for (const auto& [submission, score] : scores) {
    nlohmann::ordered_json entry;
    entry["submission"] = submission;
    entry["score"] = score.earned;
    entry["possible"] = score.possible;
    nlohmann::ordered_json counts;
    for (const CaseStatus status : kStatuses) {
      const auto found = score.counts.find(status);
      counts[std::string(StatusName(status))] = found == score.counts.end() ? 0 : found->second;
    }
    entry["counts"] = std::move(counts);
    grades.push_back(std::move(entry));
  }
  return grades;
}

Result<void> WriteGradeReport(const RunResult& run,
                              const std::vector<std::pair<std::string, Score>>& scores,
                              const fs::path& dir) {
  if (auto written = WriteReport(run, dir); !written) return written;
  nlohmann::ordered_json report = ReportJson(run);
  report["grades"] = GradesJson(scores);
  const std::string text =
      report.dump(kJsonIndent, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (auto written = WriteAtomically(dir / kReportFile, text); !written) return written;
  return WriteAtomically(dir / kGradebookFile, GradebookCsv(scores));
}

}  // namespace shadecheck
