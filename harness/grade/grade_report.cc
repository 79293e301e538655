#include "harness/grade/grade_report.h"

#include <array>
#include <cmath>
#include <map>
#include <system_error>

#include "harness/grade/feedback.h"
#include "harness/report/junit_writer.h"
#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr int kJsonIndent = 2;  // as report_writer's

}  // namespace

nlohmann::ordered_json GradesJson(const std::vector<std::pair<std::string, Score>>& scores) {
  nlohmann::ordered_json grades = nlohmann::ordered_json::array();
  for (const auto& [submission, score] : scores) {
    nlohmann::ordered_json entry;
    entry["submission"] = submission;
    entry["score"] = score.earned;
    entry["possible"] = score.possible;
    nlohmann::ordered_json counts;
    // In CaseStatus's order, every status a grade gives.
    for (std::size_t i = 0; i < kStatusCount; ++i) {
      const auto status = static_cast<CaseStatus>(i);
      if (RowOf(status).given_by == StatusGivenBy::kRun) continue;
      const auto found = score.counts.find(status);
      counts[std::string(StatusName(status))] = found == score.counts.end() ? 0 : found->second;
    }
    entry["counts"] = std::move(counts);
    if (!score.feedback.empty()) entry["feedback"] = score.feedback;
    grades.push_back(std::move(entry));
  }
  return grades;
}

double RoundScore(double points) {
  const double scale = std::pow(10.0, kScoreDecimals);
  return std::round(points * scale) / scale;
}

std::vector<std::pair<std::string, Score>> ScoresOf(const Report& report) {
  std::vector<std::pair<std::string, Score>> scores;
  std::map<std::string, std::size_t> position;
  // Per submission, per shader: its failing cases, for the feedback's summary.
  std::map<std::string, std::map<std::string, std::vector<const CaseResult*>>> failing;
  for (const ReportCase& reported : report.cases) {
    const CaseResult& result = reported.result;
    const auto [it, inserted] = position.try_emplace(result.submission, scores.size());
    if (inserted) scores.emplace_back(result.submission, Score{});
    Score& score = scores[it->second].second;
    ++score.counts[result.status];
    if (result.status == CaseStatus::kFail)
      failing[result.submission][result.shader].push_back(&result);
    if (!reported.points) continue;
    score.possible += *reported.points;
    if (result.status == CaseStatus::kPass || result.status == CaseStatus::kXfail) {
      score.earned += *reported.points;
    }
  }
  for (auto& [submission, score] : scores) {
    score.earned = RoundScore(score.earned);
    score.possible = RoundScore(score.possible);
    for (const auto& [shader, results] : failing[submission]) {
      if (std::string summary = FeedbackSummary(shader, results); !summary.empty()) {
        score.feedback.push_back(std::move(summary));
      }
    }
  }
  return scores;
}

Result<void> WriteGradeReportFiles(const Report& report, const fs::path& dir,
                                   const ReportFileOptions& options) {
  std::error_code error;
  fs::create_directories(dir / kImagesFolder, error);
  if (error) return Fail(dir.string() + ": cannot create folder: " + error.message());
  const std::vector<std::pair<std::string, Score>> scores = ScoresOf(report);
  auto html = HtmlReportFor(report, dir, options);
  if (!html) return std::unexpected(html.error());
  nlohmann::ordered_json json = ReportJson(report);
  json["grades"] = GradesJson(scores);
  // All or nothing, report.json last: a full disk leaves the previous set whole.
  const FileContents files[] = {
      {dir / kHtmlReportFile, *std::move(html)},
      {dir / kJunitFile, JunitXml(report)},
      {dir / kGradebookFile, GradebookCsv(scores)},
      {dir / kReportFile,
       json.dump(kJsonIndent, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"}};
  return WriteFileSetAtomically(files);
}

}  // namespace shadecheck
