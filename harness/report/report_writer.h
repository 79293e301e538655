// Writes a run's report folder: report.json (schema in docs/report.md), junit.xml, report.html
// and, per failing case, expected, actual and heat-map PNGs.
//
// Callers include this header alone: it brings the schema (report_json.h), the images
// (report_images.h) and the atomic writing (atomic_file.h) that writing a report is made of.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "harness/io/atomic_file.h"
#include "harness/report/report.h"
#include "harness/report/report_images.h"
#include "harness/report/report_json.h"
#include "harness/results/case_result.h"

namespace shadecheck {

/// ReportJson of `run` with the image paths WriteReport would give its cases.
nlohmann::ordered_json ReportJson(const RunResult& run);

/// `result` without its pixel data, with `images`.
ReportCase ToReportCase(CaseResult result, CaseImages images);

/// How the report files are written.
struct ReportFileOptions {
  bool inline_images = false;  // report.html embeds the PNGs (data: URIs): one self-contained file
};

/// report.html of `report` for the folder `dir`: HtmlReport, or with `options.inline_images`
/// InlineHtmlReport of the PNGs the cases name, read from `dir` (an error if one cannot be read).
Result<std::string> HtmlReportFor(const Report& report, const std::filesystem::path& dir,
                                  const ReportFileOptions& options);

/// Writes report.html, junit.xml and last report.json of `report` into `dir` (created if missing),
/// each atomically. The images are expected to be there already.
Result<void> WriteReportFiles(const Report& report, const std::filesystem::path& dir,
                              const ReportFileOptions& options = {});

/// Writes the failing cases' images, then WriteReportFiles, into `dir` (created if missing).
/// Images go first and report.json last, through a temporary file and a rename, so a report.json
/// that exists is complete. Files of earlier runs are not removed.
Result<void> WriteReport(const RunResult& run, const std::filesystem::path& dir);

}  // namespace shadecheck
