// Where two renderings of one case, judged against the same reference, get different verdicts
// (`run --frontend both`: glslang's SPIR-V against Mesa's GLSL compiler).
#pragma once

#include <cstdint>
#include <vector>

#include "harness/compare/comparator.h"

namespace shadecheck {

/// Disagreeing pixels listed by position at most; the count covers all of them.
inline constexpr int kListedDisagreements = 5;

/// A pixel position, row 0 at the bottom.
struct PixelPosition {
  int x = 0;
  int y = 0;
  friend bool operator==(const PixelPosition&, const PixelPosition&) = default;
};

/// The pixels one comparison passes and the other fails.
struct VerdictDiff {
  std::int64_t pixels = 0;           // how many
  std::vector<PixelPosition> first;  // the first kListedDisagreements in scan order
};

/// Compares the per-pixel verdicts of `a` and `b`, two comparisons of images `width` pixels wide
/// against one reference: a pixel disagrees when one fails it (outside its band, or over
/// tolerance without bands) and the other does not. Pixels both fail, both pass or both exclude
/// agree, whatever their values; so two images inside the band everywhere never disagree.
VerdictDiff CompareVerdicts(const CompareResult& a, const CompareResult& b, int width);

}  // namespace shadecheck
