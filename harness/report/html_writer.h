// report.html: the report for people, one file beside the images it shows (docs/report.md).
#pragma once

#include <string>

#include "harness/report/report.h"

namespace shadecheck {

/// A self-contained HTML page of `report`: no scripts, no network, images by relative path into
/// the report folder. A table per submission (one for `run`) with a row per case
/// (`<tr data-case="ID">`), then per failing or xfail case its expected, actual and heat-map
/// images and its worst pixel.
std::string HtmlReport(const Report& report);

}  // namespace shadecheck
