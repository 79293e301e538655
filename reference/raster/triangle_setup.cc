#include "reference/raster/triangle_setup.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace shadecheck::reference::raster {
namespace {

/// Widens the pixel range of a bounding box, in pixels: far above the rounding of the bound
/// arithmetic (1e-13 px at 4096 px), so a sample exactly on a vertex's x or y is never skipped.
constexpr double kBoundsSlack = 1e-9;

/// Whether `a` precedes `b` in (x, y) order.
bool Precedes(const WindowVertex& a, const WindowVertex& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

/// The edge from `a` to `b` of a counter-clockwise triangle (in GL window coordinates, y up).
/// Tie rule, top-left as seen on screen: "top" is the higher-y side, since row 0 is the bottom.
/// Going counter-clockwise the interior is on the left, so a left edge runs downward (dy < 0) and
/// a top edge is horizontal running toward -x.
Edge MakeEdge(const WindowVertex& a, const WindowVertex& b) {
  const double run_x = b.x - a.x;
  const double run_y = b.y - a.y;
  const bool inclusive = run_y < 0 || (run_y == 0 && run_x < 0);
  const bool flip = Precedes(b, a);
  const WindowVertex& origin = flip ? b : a;
  const WindowVertex& end = flip ? a : b;
  const double dx = end.x - origin.x;
  const double dy = end.y - origin.y;
  return Edge{
      origin.x, origin.y, dx, dy, flip ? -1.0 : 1.0, inclusive, std::abs(dx) + std::abs(dy)};
}

/// The first pixel index whose samples may reach window coordinate `low`, clamped to [0, size].
int FirstPixel(double low, int size) {
  const double first = std::ceil(low - kPixelCentre - kEdgeUncertaintyPixels - kBoundsSlack);
  return static_cast<int>(std::clamp(first, 0.0, static_cast<double>(size)));
}

/// The last pixel index whose samples may reach window coordinate `high`, clamped to [-1, size-1].
int LastPixel(double high, int size) {
  const double last = std::floor(high - kPixelCentre + kEdgeUncertaintyPixels + kBoundsSlack);
  return static_cast<int>(std::clamp(last, -1.0, static_cast<double>(size - 1)));
}

}  // namespace

bool SetUpTriangle(const std::vector<WindowVertex>& window, std::uint32_t i0, std::uint32_t i1,
                   std::uint32_t i2, bool provoking_first, Triangle& out) {
  std::array<std::uint32_t, 3> v = {i0, i1, i2};
  // Orientation from the same canonical edge function the coverage test uses.
  const double area = MakeEdge(window[i1], window[i2])(window[i0].x, window[i0].y);
  if (area == 0 || std::isnan(area)) return false;
  if (area < 0) std::swap(v[1], v[2]);
  out.vertex = v;
  out.provoking = provoking_first ? i0 : i2;
  for (int i = 0; i < 3; ++i) {
    const WindowVertex& p = window[v[i]];
    out.edge[i] = MakeEdge(window[v[(i + 1) % 3]], window[v[(i + 2) % 3]]);
    out.z_ndc[i] = p.z_ndc;
    out.z_inside = (i == 0 || out.z_inside) && std::abs(p.z_ndc) <= kZInside;
    out.inverse_w[i] = p.inverse_w;
  }
  const WindowVertex& a = window[i0];
  const WindowVertex& b = window[i1];
  const WindowVertex& c = window[i2];
  out.min_x = std::min({a.x, b.x, c.x});
  out.max_x = std::max({a.x, b.x, c.x});
  out.min_y = std::min({a.y, b.y, c.y});
  out.max_y = std::max({a.y, b.y, c.y});
  // A sample moves an edge function by at most kEdgeUncertaintyPixels (|dx| + |dy|); the computed
  // values differ from the exact ones by far less than 2^-46 (|dx| + |dy|) times the distance from
  // the edge's origin (a vertex), which for centres of pixels the triangle may reach is at most
  // the bounding box's width plus height plus a few pixels.
  const double span = (out.max_x - out.min_x) + (out.max_y - out.min_y) + 4.0;
  for (std::size_t i = 0; i < 3; ++i) {
    out.sample_reach[i] = out.edge[i].norm1 * (kEdgeUncertaintyPixels + 0x1p-46 * span);
  }

  const double ab_x = b.x - a.x;
  const double ab_y = b.y - a.y;
  const double ac_x = c.x - a.x;
  const double ac_y = c.y - a.y;
  const double ab_depth = b.depth - a.depth;
  const double ac_depth = c.depth - a.depth;
  const double cross = ab_x * ac_y - ac_x * ab_y;
  out.origin_x = a.x;
  out.origin_y = a.y;
  out.depth_origin = a.depth;
  out.depth_dx = (ab_depth * ac_y - ac_depth * ab_y) / cross;
  out.depth_dy = (ab_x * ac_depth - ac_x * ab_depth) / cross;
  out.depth_slope = std::abs(out.depth_dx) + std::abs(out.depth_dy);
  if (!std::isfinite(out.depth_slope)) {
    // A sliver whose plane rounds to nothing: its depth is unknown, so every test with it ties.
    out.depth_dx = 0;
    out.depth_dy = 0;
    out.depth_slope = std::numeric_limits<double>::infinity();
  }
  out.depth_error = kFragmentDepthError + out.depth_slope * kDepthSlopeErrorPixels;
  return true;
}

PixelRange Reach(const Triangle& triangle, int width, int height) {
  return {FirstPixel(triangle.min_x, width), LastPixel(triangle.max_x, width),
          FirstPixel(triangle.min_y, height), LastPixel(triangle.max_y, height)};
}

}  // namespace shadecheck::reference::raster
