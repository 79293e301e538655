// Rasterisation as GL specifies it, in double: pixel centres, top-left rule, perspective-correct
// interpolation, near/far clipping per pixel. The same triangles the GPU draws.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh.h"
#include "core/result.h"
#include "reference/image.h"
#include "reference/model.h"

namespace shadecheck::reference {

/// Distance in pixels within which a pixel centre's coverage by an edge is uncertain: llvmpipe
/// snaps vertices to 1/256 pixel, and float vertex transforms move them by about 1e-4 pixel.
inline constexpr double kEdgeUncertaintyPixels = 1.0 / 128.0;

/// One step of the GL_DEPTH_COMPONENT24 depth buffer, in window depth.
inline constexpr double kDepthStep = 1.0 / 16777215.0;  // 1 / (2^24 - 1)

/// How far llvmpipe's float window depth of one fragment may lie from the reference's, on a
/// triangle of constant depth: 5·2^-24. Interpolation: docs/numerics.md measures affine varyings
/// within 1.9·2^-24 of the largest vertex value, and window depth is in [0, 1], so 2·2^-24.
/// Vertex transform: a float gl_Position from one matrix-vector product and its divide by w leave
/// z_ndc in [-1, 1] within about 4 ulp (4·2^-24), halved by the viewport's z/2 + 1/2, whose two
/// roundings add up to 2^-24 more: 3·2^-24.
inline constexpr double kFragmentDepthError = 5.0 / 16777216.0;

/// Window depths closer than this to a cleared depth are undecidable for GL_LESS: one 24-bit step
/// (depths less than a step apart may quantise to one value, and GL_LESS then fails) plus one
/// fragment's kFragmentDepthError, about 6·2^-24. Between two fragments the band is kDepthStep
/// plus the error of each (11·2^-24 for constant depths).
inline constexpr double kDepthUncertainty = kDepthStep + kFragmentDepthError;

/// A sloped triangle's fragments err by its depth slope (|dz/dx| + |dz/dy|, per pixel) times
/// this many pixels more: llvmpipe evaluates the depth plane from the framebuffer origin in
/// float, a few roundings of terms up to slope·(x + y), about 4·2^-24·(x + y) px (4.9e-4 px for
/// images up to 1024 x 1024), at vertices that float transforms move by about 1e-4 px.
inline constexpr double kDepthSlopeErrorPixels = 1.0 / 1024.0;

/// Relative error of a varying llvmpipe interpolates, as a multiple of 2^-24 of the largest
/// magnitude among the triangle's vertex values (docs/numerics.md, measured; GLSL sets no bound).
inline constexpr double kAffineInterpolationError = 2.0;       // measured <= 1.9
inline constexpr double kPerspectiveInterpolationError = 4.0;  // measured <= 3.9

/// Fixed-function state of a draw that the reference must mirror.
struct DrawState {
  bool depth_test = false;  // GL_LESS against ReferenceImage::depth, writing it on a pass
  bool provoking_first =
      false;           // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION); GL's default is last
  bool bands = false;  // also evaluate each shaded pixel's band (ShaderModel::*Band)
  // With bands: the GPU's image (width * height * 4 floats). A pixel whose colour it proves inside
  // the band cheaply gets a cleared band (PixelBand::cleared) instead of the computed one; its
  // verdict and flags are those the computed band would give.
  const std::vector<float>* actual = nullptr;
  int band_sample = 0;  // with `actual`: ReferenceImage::band_sample; 0: BandSampleFor the image
  // With bands and without `actual`, > 1: only pixels whose x and y are multiples of this are
  // drawn (coverage, depth, colour and band); the others keep what the image held. For questions
  // a sample of bands answers (harness/runner/definedness.h); not an image to judge a GPU by.
  int band_grid = 0;
  // Non-null: width * height flags; only the pixels flagged non-zero are drawn (coverage, depth,
  // colour and band), and every other pixel becomes kUncertain, excluded from the comparison.
  // For questions a few pixels answer (grade's feedback: does an altered formula hold the output
  // there?); not an image to judge a GPU by. Must outlive the draw.
  const std::vector<std::uint8_t>* pixel_mask = nullptr;
  // Also record each shaded pixel's Region bits (ReferenceImage::regions), at the cost of a second
  // double evaluation there: for describing where a shader's output is wrong.
  bool regions = false;
  // Diagnostics only (reference_bench's share of the band widths): varying bands without
  // llvmpipe's interpolation error and without the vertices' position error, so the band is the
  // vertex and fragment stages' arithmetic alone. Not a band to judge a GPU by.
  bool exact_interpolation = false;
};

/// What the reference computes at one pixel centre (for `shadecheck explain`).
struct PixelTrace {
  std::size_t triangle = 0;             // index of the covering triangle in the mesh
  std::array<double, 3> barycentric{};  // screen-space, of the triangle's vertices
  std::vector<double> varyings;         // interpolated, as varyings() orders them
  std::vector<Interval> varying_bands;  // their bands
  glm::dvec4 value{0.0};                // the fragment stage's output
  PixelBand band;                       // its band (branches: see `branches`)
  std::vector<BranchBand> branches;     // at an ambiguous pixel, its branch combinations' bands
};

/// Draws `mesh` through `model` into `image` (one glDrawElements: later triangles overwrite,
/// unless the depth test rejects them). With the depth test, a pixel becomes kUncertain where the
/// depth order is undecidable (kDepthUncertainty against a cleared depth; between fragments the
/// errors of both, kFragmentDepthError and kDepthSlopeErrorPixels) or where a fragment that could
/// win may or may not cover it; rasterizer.cc describes the model.
/// Fails if a triangle crosses the camera plane (w <= 0), which the reference does not clip, and
/// if the depth test is on but `image` has no depth buffer.
Result<void> Draw(const ShaderModel& model, const Mesh& mesh, ReferenceImage& image,
                  const DrawState& state = {});

/// The reference's values at the centre of pixel (x, y) for the last triangle of `mesh` that
/// covers it (ignoring the depth test); nullopt if none does.
Result<std::optional<PixelTrace>> TracePixel(const ShaderModel& model, const Mesh& mesh, int width,
                                             int height, const DrawState& state, int x, int y);

}  // namespace shadecheck::reference
