// What running one case produced; the report writers read these, nothing else.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/compare/comparator.h"

namespace shadecheck {

/// Case status; ordered so that std::max of two keeps the worse.
enum class CaseStatus {
  kPass,
  kXfail,  // failed, as its case file expects ([expect] status = "xfail")
  kFail,   // failed, or passed although expected to fail
  kDisagree,  // `--frontend both`: the two front ends' images get different pixel verdicts
  kError,
};

/// "pass", "fail", "disagree", "error": the spelling in reports.
constexpr std::string_view StatusName(CaseStatus status) {
  switch (status) {
    case CaseStatus::kPass:
      return "pass";
    case CaseStatus::kXfail:
      return "xfail";
    case CaseStatus::kFail:
      return "fail";
    case CaseStatus::kDisagree:
      return "disagree";
    case CaseStatus::kError:
      return "error";
  }
  return "?";
}

/// One case's outcome.
struct CaseResult {
  std::string id;      // stable case id
  std::string shader;  // shader name
  std::string path;    // case file
  std::string description;  // the case file's description
  CaseStatus status = CaseStatus::kError;
  std::string message;  // kError: `path:line:col: what is wrong`; kXfail: the expected reason;
                        // kFail of an xfail case: why its pass is unexpected; kDisagree: the
                        // count and first positions of the disagreeing pixels; else empty
  std::optional<CompareResult> comparison;  // present unless kError
  std::int64_t depth_ties = 0;  // pixels excluded because two depths were within uncertainty
  // Images, kept for failing cases (or all, see Runner::set_keep_images); row 0 at the bottom.
  int width = 0;
  int height = 0;
  std::vector<float> expected;  // width * height * 4
  std::vector<float> actual;    // width * height * 4
};

/// Versions of the parts under test, recorded in every report.
struct Environment {
  std::string backend;         // Renderer::name(): "osmesa"
  std::string frontend;        // "spirv", "glsl", or "spirv+glsl" (`--frontend both`)
  std::string renderer;        // GL_RENDERER
  std::string gl_version;      // GL_VERSION (contains Mesa's version)
  std::string glslang_version;
  std::string spirv_tools_version;
};

/// A whole run.
struct RunResult {
  Environment environment;
  std::vector<CaseResult> cases;  // in case-id order
};

}  // namespace shadecheck
