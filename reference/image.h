// What the reference draws into and the GPU's pixels are judged against: the reference image,
// each pixel's coverage and band. Shared by the rasteriser, which fills it, and the comparison.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "reference/interval.h"

namespace shadecheck::reference {

/// What the reference knows about one pixel.
enum class Coverage : std::uint8_t {
  kEmpty,      // no triangle covers it: the clear colour
  kCovered,    // covered, and stays covered if the centre moves by kEdgeUncertaintyPixels
  kUncertain,  // near a silhouette edge or of undecidable depth order: excluded from comparison
};

/// Where the GPU's stored depth of a pixel may lie, in window depth before quantisation.
struct DepthBounds {
  double low;
  double high;

  bool operator==(const DepthBounds&) const = default;
};

/// The accepted values of one pixel: per channel [lo, hi] (floats or infinities), and why.
struct PixelBand {
  std::array<float, 4> lo{};
  std::array<float, 4> hi{};
  bool undefined = false;   // GLSL leaves some result undefined here: anything is accepted
  bool may_be_nan = false;  // NaN is an accepted output
  bool ambiguous = false;   // an undecidable comparison: both branches are in the band
  bool cleared = false;     // not computed: the GPU's colour (lo = hi) lies inside it (Draw's
                            // cheap check, DrawState::actual)
  bool hulled = false;      // ambiguous with more than kMaxForcedSelects undecided selects: the
                            // band is the hull of the branches, not their union
  // Ambiguous, not hulled: 1 + the index in ReferenceImage::branch_bands of the bands of its
  // branch combinations (lo and hi are then their hull); the GPU's colour must lie in one of
  // them, all channels in the same. 0: none (lo and hi are the band).
  std::uint32_t branches = 0;
};

/// The band of one combination of branches at an ambiguous pixel.
struct BranchBand {
  BranchChoices choices;  // the undecided selects, in order of appearance, and the branch of each
  PixelBand band;         // its band (ambiguous, never with branches of its own)
};

/// A reference image; row 0 is the bottom row, as glReadPixels returns it.
struct ReferenceImage {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec4> rgba;    // width * height, the expected colour (clear colour if empty)
  std::vector<Coverage> coverage;  // width * height
  std::vector<double> depth;       // width * height window depths in [0, 1]; empty: no buffer
  std::vector<DepthBounds> depth_bounds;  // width * height with `depth`: what the GPU may hold
  std::int64_t depth_ties = 0;   // summed over draws, pixels a draw left kUncertain on a depth tie
  std::vector<PixelBand> bands;  // width * height with DrawState::bands; else empty
  // Per ambiguous pixel with PixelBand::branches, the bands of its branch combinations.
  std::vector<std::vector<BranchBand>> branch_bands;
  // With DrawQuery::regions, width * height Region bits (reference/model.h) of the fragment
  // shaded at each pixel (0 where none was); else empty.
  std::vector<std::uint8_t> regions;
  int band_sample = 0;  // with cleared bands: every pixel whose x and y are multiples of this has
                        // its band computed (the band statistics come from those)
};

/// With the cheap check, pixels on a grid have their bands computed all the same, so that the
/// band statistics describe the image: the grid's step is as coarse as leaves at least this many
/// of them (enough for a median and a 99th percentile; 1 in 64 pixels of a 256 x 256 image).
inline constexpr int kBandSamplePixels = 1024;

/// The step of that grid for a width x height image (1: every pixel, below 4096 pixels).
int BandSampleFor(int width, int height);

/// The branch bands of `band`, a band of `image` (empty unless it has PixelBand::branches).
const std::vector<BranchBand>& BranchBandsOf(const ReferenceImage& image, const PixelBand& band);

/// Whether `rgba` (4 floats) lies in `band`: every channel in [lo, hi] (NaN where it may be NaN),
/// or anything where undefined; with branches, every channel in one same branch band of `image`.
bool BandHolds(const ReferenceImage& image, const PixelBand& band, const float* rgba);

/// A width x height image cleared to `clear_color`, every pixel kEmpty. With `clear_depth`, a
/// depth buffer cleared to it (glClearDepth) is allocated for depth-tested draws.
ReferenceImage ClearedImage(int width, int height, const glm::dvec4& clear_color,
                            std::optional<double> clear_depth = std::nullopt);

}  // namespace shadecheck::reference
