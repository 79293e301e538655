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
#include "reference/draw_state.h"
#include "reference/image.h"
#include "reference/model.h"
#include "reference/raster_tolerances.h"

namespace shadecheck::reference {

/// What the reference computes at one pixel centre, from the covering triangle to the band.
struct PixelTrace {
  std::size_t triangle = 0;             // index of the covering triangle in the mesh
  std::array<double, 3> barycentric{};  // screen-space, of the triangle's vertices
  std::vector<double> varyings;         // interpolated, as varyings() orders them
  std::vector<Interval> varying_bands;  // their bands
  glm::dvec4 value{0.0};                // the fragment stage's output
  PixelBand band;                       // its band (branches: see `branches`)
  std::vector<BranchBand> branches;     // at an ambiguous pixel, its branch combinations' bands
  // The band with the varyings as their vertex bands give them, without interpolation and
  // position error (DrawQuery::exact_interpolation): the stages' arithmetic alone, inside `band`.
  PixelBand arithmetic_band;
};

/// Draws `mesh` through `model` into `image` (one glDrawElements: later triangles overwrite,
/// unless the depth test rejects them). With the depth test, a pixel becomes kUncertain where the
/// depth order is undecidable (kDepthUncertainty against a cleared depth; between fragments the
/// errors of both, kFragmentDepthError and kDepthSlopeErrorPixels) or where a fragment that could
/// win may or may not cover it; rasterizer.cc describes the model.
/// Fails if a triangle crosses the camera plane (w <= 0), which the reference does not clip, and
/// if the depth test is on but `image` has no depth buffer, or `query`'s mask is not of its size.
Result<void> Draw(const ShaderModel& model, const Mesh& mesh, ReferenceImage& image,
                  const DrawState& state = {}, const DrawQuery& query = {});

/// The reference's values at the centre of pixel (x, y) for the last triangle of `mesh` that
/// covers it (ignoring the depth test); nullopt if none does.
Result<std::optional<PixelTrace>> TracePixel(const ShaderModel& model, const Mesh& mesh, int width,
                                             int height, const DrawState& state, int x, int y);

}  // namespace shadecheck::reference
