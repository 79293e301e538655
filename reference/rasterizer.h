// Rasterisation as GL specifies it, in double: pixel centres, top-left rule, perspective-correct
// interpolation, near/far clipping per pixel. The same triangles the GPU draws.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "harness/core/mesh.h"
#include "harness/core/result.h"
#include "reference/model.h"

namespace shadecheck::reference {

/// Distance in pixels within which a pixel centre's coverage by an edge is uncertain: llvmpipe
/// snaps vertices to 1/256 pixel, and float vertex transforms move them by about 1e-4 pixel.
inline constexpr double kEdgeUncertaintyPixels = 1.0 / 128.0;

/// What the reference knows about one pixel.
enum class Coverage : std::uint8_t {
  kEmpty,      // no triangle covers it: the clear colour
  kCovered,    // covered, and stays covered if the centre moves by kEdgeUncertaintyPixels
  kUncertain,  // within kEdgeUncertaintyPixels of a silhouette edge: excluded from comparison
};

/// A reference image; row 0 is the bottom row, as glReadPixels returns it.
struct ReferenceImage {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec4> rgba;      // width * height, the expected colour (clear colour if empty)
  std::vector<Coverage> coverage;    // width * height
};

/// A width x height image cleared to `clear_color`, every pixel kEmpty.
ReferenceImage ClearedImage(int width, int height, const glm::dvec4& clear_color);

/// Draws `mesh` through `model` into `image` (one glDrawElements: later triangles overwrite).
/// Fails if a triangle crosses the camera plane (w <= 0), which the reference does not clip.
Result<void> Draw(const ShaderModel& model, const Mesh& mesh, ReferenceImage& image);

}  // namespace shadecheck::reference
