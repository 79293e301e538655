#include "harness/cli/merge_command.h"

#include <cstdint>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "harness/cli/baseline_console.h"
#include "harness/cli/cli_common.h"
#include "harness/grade/grade_report.h"
#include "harness/report/baseline.h"
#include "harness/report/merge.h"
#include "harness/report/report_reader.h"
#include "harness/report/report_writer.h"
#include "harness/session/session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// The folder a report's image paths are relative to.
fs::path FolderOf(const std::string& given) {
  std::error_code error;
  return fs::is_directory(given, error) ? fs::path(given) : fs::path(given).parent_path();
}

// Copies `relative`, an image path of the report `report`, from its folder `from` to folder `to`
// (atomically), unless they are one folder. The path must lead to a file inside `from`.
Result<void> CopyImage(const std::string& report, const fs::path& from, const fs::path& to,
                       const std::string& relative) {
  auto bytes = ReadReportImage(from, relative);
  if (!bytes) return Fail(report + ": " + bytes.error().message);
  std::error_code error;
  if (fs::exists(to / relative, error) && fs::equivalent(from / relative, to / relative, error)) {
    return {};
  }
  SHADECHECK_RETURN_IF_ERROR(CreateFolder((to / relative).parent_path()));
  return WriteFileAtomically(to / relative, *bytes);
}

}  // namespace

void AddMergeCommand(CLI::App& app, MergeArgs& args) {
  CLI::App* merge = app.add_subcommand(
      "merge", "Combine shard reports into one report folder (every format regenerated)");
  merge->add_option("reports", args.reports, "report.json files, or report folders")->required();
  merge->add_option("--report-dir", args.report_dir, kReportDirHelp);
  merge->add_flag("--inline-images", args.inline_images, kInlineImagesHelp);
  merge->add_option("--baseline", args.baseline,
                    "Compare the merged report with an earlier report.json");
}

int RunMergeCommand(const MergeArgs& args) {
  std::vector<Report> reports;
  for (const std::string& given : args.reports) {
    auto read = ReadReport(given);
    if (!read) return PrintError(read.error());
    reports.push_back(std::move(*read));
  }
  auto merged = MergeReports(reports, args.reports);
  if (!merged) return PrintError(merged.error());
  auto session = Session::Open(
      {args.report_dir.empty() ? kDefaultReportDir : args.report_dir, false, "merge", "", nullptr});
  if (!session) return PrintError(session.error());
  const fs::path& report_dir = session->report_dir();
  for (std::size_t i = 0; i < reports.size(); ++i) {
    for (const ReportCase& reported : reports[i].cases) {
      for (const std::string* image :
           {&reported.images.expected, &reported.images.actual, &reported.images.heatmap}) {
        if (image->empty()) continue;
        if (auto copied = CopyImage(args.reports[i], FolderOf(args.reports[i]), report_dir, *image);
            !copied) {
          return PrintError(Labelled(copied.error()));
        }
      }
    }
  }
  if (!args.baseline.empty()) {
    auto baseline = ReadReport(args.baseline);
    if (!baseline) return PrintError(baseline.error());
    merged->regression = CompareWithBaseline(*baseline, *merged, args.baseline);
    PrintRegression(*merged->regression, std::cout);
  }
  // Grade shards get their scores and gradebook back, computed from the merged cases' points.
  if (auto written =
          session->Write(*merged, merged->graded ? WriteGradeReportFiles : WriteReportFiles,
                         {.inline_images = args.inline_images});
      !written) {
    return PrintError(written.error());
  }
  const StatusCounts counts = CountStatuses(*merged);
  std::cout << "merged " << reports.size() << " reports: " << TotalsLine(counts);
  std::cout << "\n"
            << RecapLines(merged->cases,
                          merged->graded ? CaseLineStyle::kGrade : CaseLineStyle::kRun);
  std::cout << ReportFileLines(report_dir);
  if (merged->graded) {
    std::cout << "gradebook: " << (report_dir / kGradebookFile).string() << "\n";
  }
  return ExitCodeOf(counts);
}

}  // namespace shadecheck
