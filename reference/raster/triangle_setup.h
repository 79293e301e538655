// Internal to the rasteriser (reference/rasterizer.cc): triangle set-up and coverage. A mesh
// triangle in window coordinates, its edge functions with GL's top-left tie rule, the coverage
// samples of a pixel, the depth plane, and the perspective-correct interpolation of varyings.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "reference/model.h"
#include "reference/raster_tolerances.h"

namespace shadecheck::reference::raster {

/// Coverage samples per pixel: the centre, then centre ± kEdgeUncertaintyPixels diagonally.
inline constexpr int kSampleCount = 5;
/// The centre's bit in a pixel's sample mask.
inline constexpr std::uint8_t kCentreBit = 1;
/// A sample mask with every sample covered.
inline constexpr std::uint8_t kAllSamples = (1 << kSampleCount) - 1;
/// Offset of pixel centres from integer window coordinates.
inline constexpr double kPixelCentre = 0.5;
/// |z_ndc| of every vertex at most this: a point's z_ndc, a convex combination computed with a few
/// roundings, cannot leave [-1, 1] (Triangle::z_inside).
inline constexpr double kZInside = 1.0 - 0x1p-20;
/// Marks a pixel whose centre no triangle of the current draw covers.
inline constexpr std::size_t kNoTriangle = std::numeric_limits<std::size_t>::max();

/// A sample position relative to the pixel centre, in pixels.
struct SampleOffset {
  double dx;
  double dy;
};

/// The samples, centre first (bit i of a sample mask is sample i).
inline constexpr std::array<SampleOffset, kSampleCount> kSamples = {{
    {0.0, 0.0},
    {-kEdgeUncertaintyPixels, -kEdgeUncertaintyPixels},
    {kEdgeUncertaintyPixels, -kEdgeUncertaintyPixels},
    {-kEdgeUncertaintyPixels, kEdgeUncertaintyPixels},
    {kEdgeUncertaintyPixels, kEdgeUncertaintyPixels},
}};

/// A vertex after the perspective divide and the viewport transform.
struct WindowVertex {
  double x;          // pixels from the left edge
  double y;          // pixels from the bottom edge
  double z_ndc;      // clip z / w; inside the depth range when in [-1, 1]
  double depth;      // window depth (z_ndc + 1) / 2, glDepthRange(0, 1)
  double w;          // clip w; the reference draws only triangles with w > 0 at every vertex
  double inverse_w;  // 1 / clip w, for perspective-correct interpolation
};

/// The edge function of one triangle edge, positive on the triangle's side. It is evaluated from
/// the lexicographically smaller end point (negated if needed), so two triangles sharing an edge
/// get exactly opposite values at every point and, with the tie rule, no sample is lost or
/// doubled along the edge.
struct Edge {
  double origin_x;
  double origin_y;
  double dx;
  double dy;
  double sign;     // +1 or -1
  bool inclusive;  // a top or left edge: a sample exactly on it is inside
  double norm1;    // |dx| + |dy|: how fast the edge function can change per pixel of x or y

  /// The edge function at (x, y); T is double, or reference/lanes.h's Lanes for several points.
  template <typename T>
  T operator()(const T& x, const T& y) const {
    return T(sign) * (T(dx) * (y - T(origin_y)) - T(dy) * (x - T(origin_x)));
  }
};

/// Whether a point with edge-function value `value` is on the inside of `edge`.
inline bool InsideOf(const Edge& edge, double value) {
  return value > 0 || (value == 0 && edge.inclusive);
}

/// One triangle set up for rasterisation, its vertices ordered counter-clockwise on screen.
struct Triangle {
  std::array<std::uint32_t, 3> vertex;  // mesh vertex indices
  std::uint32_t provoking;   // the first or last vertex in index order, for flat varyings
  std::array<Edge, 3> edge;  // edge[i] lies opposite vertex[i]
  std::array<double, 3> z_ndc;
  bool z_inside;  // every z_ndc well inside [-1, 1]: so is every point's, no test needed
  // Per edge, how far from it (in edge-function units) a pixel centre of the triangle's reach
  // must lie for all its samples to be on its side (SampleMask's shortcut).
  std::array<double, 3> sample_reach;
  std::array<double, 3> inverse_w;
  double min_x, max_x, min_y, max_y;  // bounding box, window coordinates
  // Window depth is the plane depth_origin + depth_dx·(x - origin_x) + depth_dy·(y - origin_y),
  // screen-linear as GL interpolates it, through the vertex in index order first.
  double origin_x, origin_y, depth_origin;
  double depth_dx, depth_dy;  // window depth per pixel
  double depth_slope;         // |depth_dx| + |depth_dy|; infinite if the plane is not computable
  double depth_error;         // how far llvmpipe's depth of a fragment may lie from DepthAt

  double DepthAt(double x, double y) const {
    return depth_origin + depth_dx * (x - origin_x) + depth_dy * (y - origin_y);
  }
};

/// Sets up the triangle of indices `i0, i1, i2`; false if it has zero area (GL draws nothing).
/// The provoking vertex is `i0` if `provoking_first`, else `i2`: index order, whatever the
/// reordering for orientation.
bool SetUpTriangle(const std::vector<WindowVertex>& window, std::uint32_t i0, std::uint32_t i1,
                   std::uint32_t i2, bool provoking_first, Triangle& out);

/// The screen-space barycentric coordinates of a point whose edge-function values are `e`; T as
/// for Edge.
template <typename T>
std::array<T, 3> BarycentricOf(const std::array<T, 3>& e) {
  const T sum = e[0] + e[1] + e[2];
  return {e[0] / sum, e[1] / sum, e[2] / sum};
}

/// Whether the triangle covers window point (x, y) (inside all edges and the depth range); if
/// so, `barycentric` holds its screen-space barycentric coordinates.
inline bool Covers(const Triangle& triangle, double x, double y, std::array<double, 3>& barycentric,
                   std::array<double, 3>& e) {
  for (int i = 0; i < 3; ++i) {
    e[i] = triangle.edge[i](x, y);
    if (!InsideOf(triangle.edge[i], e[i])) return false;
  }
  barycentric = BarycentricOf(e);
  // Clip z in [-w, w] is z_ndc in [-1, 1], and z_ndc is linear in screen space.
  const double z = barycentric[0] * triangle.z_ndc[0] + barycentric[1] * triangle.z_ndc[1] +
                   barycentric[2] * triangle.z_ndc[2];
  return z >= -1 && z <= 1;
}

/// Covers, without the edge values.
inline bool Covers(const Triangle& triangle, double x, double y,
                   std::array<double, 3>& barycentric) {
  std::array<double, 3> e;
  return Covers(triangle, x, y, barycentric, e);
}

/// Whether (x, y) is inside the three edges of `triangle` (Covers without the depth clip).
inline bool InsideEdges(const Triangle& triangle, double x, double y) {
  for (int i = 0; i < 3; ++i) {
    if (!InsideOf(triangle.edge[i], triangle.edge[i](x, y))) return false;
  }
  return true;
}

/// The perspective-correct weights of the vertices at screen-space `barycentric`; T as for Edge.
template <typename T>
std::array<T, 3> PerspectiveWeights(const Triangle& triangle, const std::array<T, 3>& barycentric) {
  std::array<T, 3> perspective;
  for (int i = 0; i < 3; ++i) perspective[i] = barycentric[i] * T(triangle.inverse_w[i]);
  const T perspective_sum = perspective[0] + perspective[1] + perspective[2];
  for (int i = 0; i < 3; ++i) perspective[i] = perspective[i] / perspective_sum;
  return perspective;
}

/// One varying interpolated as `mode` says from its values at the triangle's vertices (`a`, in
/// vertex order) and at its provoking vertex (`flat`); T as for Edge.
template <typename T>
T Interpolated(Interpolation mode, const std::array<T, 3>& barycentric,
               const std::array<T, 3>& perspective, const std::array<double, 3>& a, double flat) {
  switch (mode) {
    case Interpolation::kSmooth:
      return perspective[0] * T(a[0]) + perspective[1] * T(a[1]) + perspective[2] * T(a[2]);
    case Interpolation::kNoPerspective:
      return barycentric[0] * T(a[0]) + barycentric[1] * T(a[1]) + barycentric[2] * T(a[2]);
    case Interpolation::kFlat:
      break;
  }
  return T(flat);
}

/// Interpolates the varyings at screen-space `barycentric` (perspective-correct weights
/// `perspective`) into `out`.
inline void Interpolate(const Triangle& triangle, const std::array<double, 3>& barycentric,
                        const std::array<double, 3>& perspective,
                        const std::vector<Interpolation>& modes,
                        const std::vector<double>& vertex_varyings, double* out) {
  const std::size_t count = modes.size();
  std::array<const double*, 3> at;
  for (int i = 0; i < 3; ++i) at[i] = vertex_varyings.data() + triangle.vertex[i] * count;
  const double* provoking = vertex_varyings.data() + triangle.provoking * count;
  for (std::size_t k = 0; k < count; ++k) {
    out[k] = Interpolated(modes[k], barycentric, perspective, {at[0][k], at[1][k], at[2][k]},
                          provoking[k]);
  }
}

/// Pixels from (x_first, y_first) to (x_last, y_last) inclusive.
struct PixelRange {
  int x_first, x_last, y_first, y_last;
};

/// The pixels whose samples may fall inside `triangle`, clamped to the image.
PixelRange Reach(const Triangle& triangle, int width, int height);

}  // namespace shadecheck::reference::raster
