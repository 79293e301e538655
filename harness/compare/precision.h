// Coarser ways of looking at an image than the banded comparison: an 8-bit framebuffer and a
// handful of probe pixels.
#pragma once

#include "reference/image.h"

namespace shadecheck {

/// Largest value of an 8-bit unorm channel: one step is 1 / kUnorm8Max.
inline constexpr double kUnorm8Max = 255.0;

/// What `image` must read back as from an RGBA8 framebuffer: each value clamped to [0, 1] and
/// rounded to the nearest k / 255; each band widened to the steps at or around its clamped ends,
/// since GL leaves the rounding direction to the implementation.
void QuantizeToUnorm8(reference::ReferenceImage& image);

/// Keeps `probes` pixels of `image` compared, piglit's style (probe a few points, not the
/// image): covered pixels spread evenly in scan order; every other pixel becomes kUncertain
/// (excluded). With fewer covered pixels than `probes`, all of them stay; `probes` <= 0 keeps all.
void KeepProbes(reference::ReferenceImage& image, int probes);

}  // namespace shadecheck
