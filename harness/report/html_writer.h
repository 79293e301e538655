// report.html: the report for people, beside the images it shows or with them inside
// (docs/report.md).
#pragma once

#include <map>
#include <string>

#include "harness/report/report.h"

namespace shadecheck {

/// The bytes of a report's PNG files, by their CaseImages path (`images/x.expected.png`).
using ImageBytes = std::map<std::string, std::string>;

/// An HTML page of `report`: no scripts, no network, images by relative path into the report
/// folder. The summary counts every status; a table per submission (one for `run`) has a row per
/// case (`<tr data-case="ID">`), the cases that did not pass first, then, per case that neither
/// passed nor was skipped, its message, its expected, actual and heat-map images and its worst
/// pixel.
std::string HtmlReport(const Report& report);

/// HtmlReport as one self-contained file: each image a data: URI of its bytes in `images` (an
/// image missing there keeps its relative path).
std::string InlineHtmlReport(const Report& report, const ImageBytes& images);

}  // namespace shadecheck
