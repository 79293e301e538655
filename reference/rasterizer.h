// Rasterisation as GL specifies it, in double: pixel centres, top-left rule, perspective-correct
// interpolation, near/far clipping per pixel. The same triangles the GPU draws.
#pragma once

#include <cstdint>
#include <optional>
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
  std::vector<double> depth;         // width * height window depths in [0, 1]; empty: no depth test
  std::int64_t depth_ties = 0;       // pixels made kUncertain because two depths were too close
};

/// Fixed-function state of a draw that the reference must mirror.
struct DrawState {
  bool depth_test = false;       // GL_LESS against ReferenceImage::depth
  bool provoking_first = false;  // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION); GL's default is last
};

/// A width x height image cleared to `clear_color`, every pixel kEmpty. With `clear_depth`, a
/// depth buffer cleared to it (glClearDepth) is allocated for depth-tested draws.
ReferenceImage ClearedImage(int width, int height, const glm::dvec4& clear_color,
                            std::optional<double> clear_depth = std::nullopt);

/// Draws `mesh` through `model` into `image` (one glDrawElements: later triangles overwrite,
/// unless the depth test rejects them).
/// Fails if a triangle crosses the camera plane (w <= 0), which the reference does not clip.
Result<void> Draw(const ShaderModel& model, const Mesh& mesh, ReferenceImage& image,
                  const DrawState& state = {});

}  // namespace shadecheck::reference
