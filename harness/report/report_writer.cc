#include "harness/report/report_writer.h"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "harness/report/html_writer.h"
#include "harness/report/junit_writer.h"
#include "harness/report/profile_json.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr int kJsonIndent = 2;  // report.json is read by people too

std::vector<std::string> StemNames(const RunResult& run) {
  std::vector<std::string> names;
  for (const CaseResult& result : run.cases)
    names.push_back(CaseStemName(result.submission, result.id));
  return names;
}

}  // namespace

nlohmann::ordered_json ReportJson(const RunResult& run) {
  Report report;
  report.environment = run.environment;
  const std::vector<std::string> stems = UniqueStems(StemNames(run));
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    report.cases.push_back(ToReportCase(run.cases[i], PlannedImages(run.cases[i], stems[i])));
  }
  if (run.profiled) report.profile = ProfileJson(run);
  return ReportJson(report);
}

ReportCase ToReportCase(CaseResult result, CaseImages images) {
  result.width = 0;
  result.height = 0;
  result.expected = std::vector<float>();  // not `= {}`, which keeps the capacity
  result.actual = std::vector<float>();
  if (result.comparison) result.comparison->error_map = std::vector<float>();
  return ReportCase{std::move(result), std::move(images), std::nullopt};
}

Result<std::string> HtmlReportFor(const Report& report, const fs::path& dir,
                                  const ReportFileOptions& options) {
  if (!options.inline_images) return HtmlReport(report);
  ImageBytes images;
  for (const ReportCase& reported : report.cases) {
    for (const std::string* path :
         {&reported.images.expected, &reported.images.actual, &reported.images.heatmap}) {
      if (path->empty() || images.contains(*path)) continue;
      auto bytes = ReadReportImage(dir, *path);
      if (!bytes) return Fail("cannot embed an image: " + bytes.error().message);
      images.emplace(*path, *std::move(bytes));
    }
  }
  return InlineHtmlReport(report, images);
}

Result<void> WriteReportFiles(const Report& report, const fs::path& dir,
                              const ReportFileOptions& options) {
  if (auto created = CreateFolder(dir); !created) {
    return created;
  }
  if (auto created = CreateFolder(dir / kImagesFolder); !created) {
    return created;
  }
  auto html = HtmlReportFor(report, dir, options);
  if (!html) return std::unexpected(html.error());
  const std::string json =
      ReportJson(report).dump(kJsonIndent, ' ', false, nlohmann::json::error_handler_t::replace) +
      "\n";
  // All or nothing, report.json last: a full disk leaves the previous set whole.
  const FileContents files[] = {{dir / kHtmlReportFile, *std::move(html)},
                                {dir / kJunitFile, JunitXml(report)},
                                {dir / kReportFile, json}};
  return WriteFileSetAtomically(files);
}

Result<void> WriteReport(const RunResult& run, const fs::path& dir) {
  if (auto created = CreateFolder(dir); !created) {
    return created;
  }
  Report report;
  report.environment = run.environment;
  const std::vector<std::string> stems = UniqueStems(StemNames(run));
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    auto images = WriteCaseImages(run.cases[i], stems[i], dir);
    if (!images) return std::unexpected(images.error());
    report.cases.push_back(ToReportCase(run.cases[i], *images));
  }
  return WriteReportFiles(report, dir);
}

}  // namespace shadecheck
