#include "reference/image.h"

#include <algorithm>
#include <cmath>

namespace shadecheck::reference {

const std::vector<BranchBand>& BranchBandsOf(const ReferenceImage& image, const PixelBand& band) {
  static const std::vector<BranchBand> kNone;
  if (band.branches == 0 || band.branches > image.branch_bands.size()) return kNone;
  return image.branch_bands[band.branches - 1];
}

namespace {

// Every channel of `rgba` in `band`'s [lo, hi] (NaN where it may be NaN); anything if undefined.
bool ChannelsHold(const PixelBand& band, const float* rgba) {
  if (band.undefined) return true;
  for (std::size_t c = 0; c < 4; ++c) {
    const float value = rgba[c];
    const bool inside =
        std::isnan(value) ? band.may_be_nan : band.lo[c] <= value && value <= band.hi[c];
    if (!inside) return false;
  }
  return true;
}

}  // namespace

bool BandHolds(const ReferenceImage& image, const PixelBand& band, const float* rgba) {
  if (band.branches == 0) return ChannelsHold(band, rgba);
  if (band.undefined) return true;
  const std::vector<BranchBand>& branches = BranchBandsOf(image, band);
  return std::any_of(branches.begin(), branches.end(),
                     [rgba](const BranchBand& b) { return ChannelsHold(b.band, rgba); });
}

int BandSampleFor(int width, int height) {
  const double pixels = static_cast<double>(std::max(width, 0)) * std::max(height, 0);
  return std::max(1, static_cast<int>(std::sqrt(pixels / kBandSamplePixels)));
}

ReferenceImage ClearedImage(int width, int height, const glm::dvec4& clear_color,
                            std::optional<double> clear_depth) {
  ReferenceImage image;
  image.width = std::max(width, 0);
  image.height = std::max(height, 0);
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  image.rgba.assign(pixels, clear_color);
  image.coverage.assign(pixels, Coverage::kEmpty);
  if (clear_depth) {
    const double depth = std::clamp(*clear_depth, 0.0, 1.0);  // glClearDepth clamps
    image.depth.assign(pixels, depth);
    image.depth_bounds.assign(pixels, DepthBounds{depth, depth});
  }
  return image;
}

}  // namespace shadecheck::reference
