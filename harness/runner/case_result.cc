#include "harness/runner/case_result.h"

namespace shadecheck {

std::string_view StatusName(CaseStatus status) {
  switch (status) {
    case CaseStatus::kPass:
      return "pass";
    case CaseStatus::kFail:
      return "fail";
    case CaseStatus::kError:
      return "error";
  }
  return "?";
}

}  // namespace shadecheck
