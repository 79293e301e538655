#include "harness/compare/precision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace shadecheck {
namespace {

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// `band` widened to every 8-bit value its floats may store as.
void QuantizeBand(reference::PixelBand& band) {
  for (int c = 0; c < 4; ++c) {
    // NaN ends (an undefined band) stay as they are; infinities clamp like any value.
    if (std::isnan(band.lo[c]) || std::isnan(band.hi[c])) continue;
    // One float ulp more each side: the driver's k / 255 in float may round the other way.
    const float lo = static_cast<float>(std::floor(Clamp01(band.lo[c]) * kUnorm8Max) / kUnorm8Max);
    const float hi = static_cast<float>(std::ceil(Clamp01(band.hi[c]) * kUnorm8Max) / kUnorm8Max);
    band.lo[c] = std::nextafter(lo, -1.0f);
    band.hi[c] = std::nextafter(hi, 2.0f);
  }
}

}  // namespace

void QuantizeToUnorm8(reference::ReferenceImage& image) {
  for (glm::dvec4& pixel : image.rgba) {
    for (int c = 0; c < 4; ++c) pixel[c] = std::round(Clamp01(pixel[c]) * kUnorm8Max) / kUnorm8Max;
  }
  for (reference::PixelBand& band : image.bands) QuantizeBand(band);
  for (std::vector<reference::BranchBand>& branches : image.branch_bands) {
    for (reference::BranchBand& branch : branches) QuantizeBand(branch.band);
  }
}

void KeepProbes(reference::ReferenceImage& image, int probes) {
  if (probes <= 0) return;
  std::vector<std::size_t> covered;
  for (std::size_t i = 0; i < image.coverage.size(); ++i) {
    if (image.coverage[i] == reference::Coverage::kCovered) covered.push_back(i);
  }
  if (covered.size() <= static_cast<std::size_t>(probes)) return;
  std::vector<bool> keep(image.coverage.size(), false);
  const std::size_t n = static_cast<std::size_t>(probes);
  // Probe k sits in the middle of the k-th of `probes` equal runs of covered pixels.
  for (std::size_t k = 0; k < n; ++k) keep[covered[(2 * k + 1) * covered.size() / (2 * n)]] = true;
  for (std::size_t i = 0; i < image.coverage.size(); ++i) {
    if (!keep[i]) image.coverage[i] = reference::Coverage::kUncertain;
  }
}

}  // namespace shadecheck
