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

constexpr std::array kStatuses = {CaseStatus::kSkip, CaseStatus::kPass,   CaseStatus::kXfail,   CaseStatus::kFail,
                                  CaseStatus::kError,  CaseStatus::kTimeout, CaseStatus::kCrash,
                                  CaseStatus::kMissing};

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
  if (auto written = WriteFileAtomically(dir / kReportFile, text); !written) return written;
  return WriteFileAtomically(dir / kGradebookFile, GradebookCsv(scores));
}

}  // namespace shadecheck
