#include "harness/compare/verdict_diff.h"

#include <algorithm>

namespace shadecheck {
namespace {

// Whether a comparison fails pixel `i`: its error map holds the excess over the band (0 inside)
// or, without bands, the error against the tolerance; NaN where the pixel was excluded.
bool Fails(const CompareResult& c, std::size_t i) {
  const double threshold = c.used_bands ? 0.0 : c.abs_tolerance;
  return i < c.error_map.size() && c.error_map[i] > threshold;
}

}  // namespace

VerdictDiff CompareVerdicts(const CompareResult& a, const CompareResult& b, int width) {
  VerdictDiff diff;
  const std::size_t pixels = std::max(a.error_map.size(), b.error_map.size());
  for (std::size_t i = 0; i < pixels; ++i) {
    if (Fails(a, i) == Fails(b, i)) continue;
    if (diff.first.size() < static_cast<std::size_t>(kListedDisagreements) && width > 0) {
      diff.first.push_back({static_cast<int>(i % static_cast<std::size_t>(width)),
                            static_cast<int>(i / static_cast<std::size_t>(width))});
    }
    ++diff.pixels;
  }
  return diff;
}

}  // namespace shadecheck
