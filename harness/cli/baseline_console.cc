#include "harness/cli/baseline_console.h"

#include <cstdio>
#include <optional>
#include <string>

#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

std::string ErrorText(std::optional<double> error) {
  if (!error) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", *error);
  return text;
}

}  // namespace

void PrintRegression(const Regression& regression, std::ostream& out) {
  constexpr const char* kTags[] = {"NEW FAILURE", "FIXED      ", "STATUS     ", "ERROR      "};
  int counts[4] = {};
  out << "against " << regression.baseline << ":\n";
  for (const Change& change : regression.changes) {
    const int kind = static_cast<int>(change.kind);
    ++counts[kind];
    out << "  " << kTags[kind] << " " << StemName(change.submission, change.id) << "  "
        << (change.before ? std::string(StatusName(*change.before)) : "absent") << " -> "
        << StatusName(change.after);
    if (change.kind == ChangeKind::kChangedError || change.before_error || change.after_error) {
      out << "  max " << ErrorText(change.before_error) << " -> " << ErrorText(change.after_error);
    }
    out << "\n";
  }
  out << "  " << counts[0] << " new failures, " << counts[1] << " fixed, " << counts[2]
      << " other status changes, " << counts[3] << " changed errors\n";
}

}  // namespace shadecheck
