// A small report with one case of every status, for the report writers' and readers' tests.
#pragma once

#include <limits>

#include "harness/report/report.h"

namespace shadecheck::testing {

/// A passing comparison with bands and a worst pixel inside its band.
inline CompareResult SamplePassingComparison() {
  CompareResult c;
  c.passed = true;
  c.compared = 60;
  c.excluded = 4;
  c.max_abs_error = 3.0e-6;
  c.max_x = 2;
  c.max_y = 5;
  c.max_channel = 0;
  c.rmse = 1.0e-6;
  c.abs_tolerance = 0.0;
  c.used_bands = true;
  c.ambiguous = 1;
  c.band_median = 1.0e-5;
  c.band_p99 = 2.0e-5;
  c.band_median_ulps = 80;
  c.band_p99_ulps = 160;
  c.worst = WorstPixel{2, 5, 0, 0.5, 0.49999, 0.50001, 0.500003, 7.0e-6};
  return c;
}

/// A failing comparison: 3 pixels outside, the worst by 0.25 in green.
inline CompareResult SampleFailingComparison() {
  CompareResult c = SamplePassingComparison();
  c.passed = false;
  c.over_tolerance = 3;
  c.fraction_over = 0.05;
  c.max_abs_error = 0.25;
  c.max_channel = 1;
  c.worst = WorstPixel{1, 7, 1, 0.5, 0.4999, 0.5001, 0.75, -0.2499};
  return c;
}

/// A case of `status` with id `id`; pass, xfail and fail have metrics, fail and xfail images.
inline ReportCase SampleCase(const std::string& id, CaseStatus status) {
  ReportCase reported;
  CaseResult& r = reported.result;
  r.id = id;
  r.shader = id.substr(0, id.find('/'));
  r.path = "cases/" + id + ".toml";
  r.status = status;
  switch (status) {
    case CaseStatus::kPass:
      r.comparison = SamplePassingComparison();
      break;
    case CaseStatus::kXfail:
    case CaseStatus::kFail:
      r.comparison = SampleFailingComparison();
      r.message = status == CaseStatus::kXfail ? "the lecture's defect" : "";
      reported.images =
          CaseImages{"images/" + r.shader + ".expected.png", "images/" + r.shader + ".actual.png",
                     "images/" + r.shader + ".heatmap.png"};
      break;
    case CaseStatus::kError:
      r.message = "shaders/" + r.shader + ".frag:3:7: 'x' : undeclared identifier";
      break;
    case CaseStatus::kSkip:
      r.message = "too slow on llvmpipe";
      break;
    case CaseStatus::kDisagree:
      r.comparison = SampleFailingComparison();
      r.message = "spirv and glsl disagree at 1 pixels: (0, 0)";
      break;
    case CaseStatus::kTimeout:
    case CaseStatus::kCrash:
    case CaseStatus::kMissing:
      r.message = "grade's " + std::string(StatusName(status));
      break;
  }
  return reported;
}

/// Five cases, one each of pass, fail, xfail, error and skip, in run order.
inline Report SampleReport() {
  Report report;
  report.environment = Environment{"osmesa",
                                   "spirv",
                                   "llvmpipe (LLVM 15.0.6, 256 bits)",
                                   "4.5 (Core Profile) Mesa 22.3.6",
                                   "glslang 12.0.0",
                                   "SPIRV-Tools v2023.1"};
  report.cases = {SampleCase("ambient/basic", CaseStatus::kPass),
                  SampleCase("directional/backlit", CaseStatus::kFail),
                  SampleCase("defects/flat", CaseStatus::kXfail),
                  SampleCase("spot/cone", CaseStatus::kError),
                  SampleCase("fog/far", CaseStatus::kSkip)};
  return report;
}

/// SampleReport with one more case of each status grade and `--frontend both` add: disagree,
/// timeout, crash and missing (a case of every status), the passing case first.
inline Report EveryStatusReport() {
  Report report = SampleReport();
  for (const CaseStatus status :
       {CaseStatus::kDisagree, CaseStatus::kTimeout, CaseStatus::kCrash, CaseStatus::kMissing}) {
    const std::string id = "status/" + std::string(StatusName(status));
    report.cases.push_back(SampleCase(id, status));
  }
  return report;
}

}  // namespace shadecheck::testing
