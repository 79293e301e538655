#include "reference/rasterizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

namespace shadecheck::reference {
namespace {

/// Coverage samples per pixel: the centre, then centre ± kEdgeUncertaintyPixels diagonally.
constexpr int kSampleCount = 5;
/// The centre's bit in a pixel's sample mask.
constexpr std::uint8_t kCentreBit = 1;
/// A sample mask with every sample covered.
constexpr std::uint8_t kAllSamples = (1 << kSampleCount) - 1;
/// Offset of pixel centres from integer window coordinates.
constexpr double kPixelCentre = 0.5;
/// Widens the pixel range of a bounding box, in pixels: far above the rounding of the bound
/// arithmetic (1e-13 px at 4096 px), so a sample exactly on a vertex's x or y is never skipped.
constexpr double kBoundsSlack = 1e-9;
/// Marks a pixel whose centre no triangle of the current draw covers.
constexpr std::size_t kNoTriangle = std::numeric_limits<std::size_t>::max();

/// A sample position relative to the pixel centre, in pixels.
struct SampleOffset {
  double dx;
  double dy;
};

/// The samples, centre first (bit i of a sample mask is sample i).
constexpr std::array<SampleOffset, kSampleCount> kSamples = {{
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

  double operator()(double x, double y) const {
    return sign * (dx * (y - origin_y) - dy * (x - origin_x));
  }
};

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
  return Edge{origin.x, origin.y, end.x - origin.x, end.y - origin.y, flip ? -1.0 : 1.0, inclusive};
}

/// Whether a point with edge-function value `value` is on the inside of `edge`.
bool InsideOf(const Edge& edge, double value) {
  return value > 0 || (value == 0 && edge.inclusive);
}

/// One triangle set up for rasterisation, its vertices ordered counter-clockwise on screen.
struct Triangle {
  std::array<std::uint32_t, 3> vertex;  // mesh vertex indices
  std::uint32_t provoking;              // the last vertex in index order, for flat varyings
  std::array<Edge, 3> edge;             // edge[i] lies opposite vertex[i]
  std::array<double, 3> z_ndc;
  std::array<double, 3> inverse_w;
  double min_x, max_x, min_y, max_y;  // bounding box, window coordinates
};

/// Sets up the triangle of indices `i0, i1, i2`; false if it has zero area (GL draws nothing).
bool SetUpTriangle(const std::vector<WindowVertex>& window, std::uint32_t i0, std::uint32_t i1,
                   std::uint32_t i2, Triangle& out) {
  std::array<std::uint32_t, 3> v = {i0, i1, i2};
  // Orientation from the same canonical edge function the coverage test uses.
  const double area = MakeEdge(window[i1], window[i2])(window[i0].x, window[i0].y);
  if (area == 0 || std::isnan(area)) return false;
  if (area < 0) std::swap(v[1], v[2]);
  out.vertex = v;
  out.provoking = i2;
  for (int i = 0; i < 3; ++i) {
    const WindowVertex& p = window[v[i]];
    out.edge[i] = MakeEdge(window[v[(i + 1) % 3]], window[v[(i + 2) % 3]]);
    out.z_ndc[i] = p.z_ndc;
    out.inverse_w[i] = p.inverse_w;
  }
  const WindowVertex& a = window[i0];
  const WindowVertex& b = window[i1];
  const WindowVertex& c = window[i2];
  out.min_x = std::min({a.x, b.x, c.x});
  out.max_x = std::max({a.x, b.x, c.x});
  out.min_y = std::min({a.y, b.y, c.y});
  out.max_y = std::max({a.y, b.y, c.y});
  return true;
}

/// Whether the triangle covers window point (x, y) (inside all edges and the depth range); if
/// so, `barycentric` holds its screen-space barycentric coordinates.
bool Covers(const Triangle& triangle, double x, double y, std::array<double, 3>& barycentric) {
  std::array<double, 3> e;
  for (int i = 0; i < 3; ++i) {
    e[i] = triangle.edge[i](x, y);
    if (!InsideOf(triangle.edge[i], e[i])) return false;
  }
  const double sum = e[0] + e[1] + e[2];
  for (int i = 0; i < 3; ++i) barycentric[i] = e[i] / sum;
  // Clip z in [-w, w] is z_ndc in [-1, 1], and z_ndc is linear in screen space.
  const double z = barycentric[0] * triangle.z_ndc[0] + barycentric[1] * triangle.z_ndc[1] +
                   barycentric[2] * triangle.z_ndc[2];
  return z >= -1 && z <= 1;
}

/// Interpolates the varyings at screen-space `barycentric` into `out`.
void Interpolate(const Triangle& triangle, const std::array<double, 3>& barycentric,
                 const std::vector<Interpolation>& modes,
                 const std::vector<double>& vertex_varyings, double* out) {
  const std::size_t count = modes.size();
  std::array<double, 3> perspective;
  for (int i = 0; i < 3; ++i) perspective[i] = barycentric[i] * triangle.inverse_w[i];
  const double perspective_sum = perspective[0] + perspective[1] + perspective[2];
  for (int i = 0; i < 3; ++i) perspective[i] /= perspective_sum;
  std::array<const double*, 3> at;
  for (int i = 0; i < 3; ++i) at[i] = vertex_varyings.data() + triangle.vertex[i] * count;
  const double* provoking = vertex_varyings.data() + triangle.provoking * count;
  for (std::size_t k = 0; k < count; ++k) {
    switch (modes[k]) {
      case Interpolation::kSmooth:
        out[k] = perspective[0] * at[0][k] + perspective[1] * at[1][k] + perspective[2] * at[2][k];
        break;
      case Interpolation::kNoPerspective:
        out[k] = barycentric[0] * at[0][k] + barycentric[1] * at[1][k] + barycentric[2] * at[2][k];
        break;
      case Interpolation::kFlat:
        out[k] = provoking[k];
        break;
    }
  }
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

/// The triangle number `index` in messages.
std::string TriangleName(std::size_t index) { return "triangle " + std::to_string(index); }

}  // namespace

ReferenceImage ClearedImage(int width, int height, const glm::dvec4& clear_color,
                            std::optional<double> /*clear_depth*/) {
  ReferenceImage image;
  image.width = std::max(width, 0);
  image.height = std::max(height, 0);
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  image.rgba.assign(pixels, clear_color);
  image.coverage.assign(pixels, Coverage::kEmpty);
  return image;
}

Result<void> Draw(const ShaderModel& model, const Mesh& mesh, ReferenceImage& image,
                  const DrawState& /*state*/) {
  const std::size_t image_pixels =
      static_cast<std::size_t>(std::max(image.width, 0)) * std::max(image.height, 0);
  if (image.rgba.size() != image_pixels || image.coverage.size() != image_pixels) {
    return Fail("the reference image is " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " but holds " + std::to_string(image.rgba.size()) +
                " colours and " + std::to_string(image.coverage.size()) + " coverage values");
  }
  const std::size_t triangle_count = mesh.indices.size() / 3;
  if (mesh.indices.size() % 3 != 0) {
    return Fail("the mesh has " + std::to_string(mesh.indices.size()) +
                " indices, not a multiple of 3");
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.vertices.size()) {
      return Fail(TriangleName(i / 3) + " uses vertex " + std::to_string(mesh.indices[i]) +
                  ", but the mesh has " + std::to_string(mesh.vertices.size()) + " vertices");
    }
  }

  // Vertex stage, perspective divide, viewport transform.
  const std::vector<Interpolation>& modes = model.varyings();
  const std::size_t varying_count = modes.size();
  std::vector<double> vertex_varyings(mesh.vertices.size() * varying_count);
  std::vector<WindowVertex> window(mesh.vertices.size());
  const double half_width = 0.5 * image.width;
  const double half_height = 0.5 * image.height;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const glm::dvec4 p = model.Vertex(mesh.vertices[v], vertex_varyings.data() + v * varying_count);
    window[v] = WindowVertex{(p.x / p.w + 1) * half_width, (p.y / p.w + 1) * half_height, p.z / p.w,
                             p.w, 1 / p.w};
  }
  for (std::size_t t = 0; t < triangle_count; ++t) {
    for (int k = 0; k < 3; ++k) {
      const WindowVertex& vertex = window[mesh.indices[3 * t + k]];
      if (!(vertex.w > 0)) {
        return Fail(TriangleName(t) +
                    " crosses the camera plane (w <= 0); the reference does not clip it");
      }
      if (!std::isfinite(vertex.x) || !std::isfinite(vertex.y) || !std::isfinite(vertex.z_ndc)) {
        return Fail(TriangleName(t) + " has a vertex with a non-finite clip position");
      }
    }
  }

  // Coverage: which samples the draw's triangles cover, and the last triangle over each centre.
  const int width = image.width;
  const int height = image.height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  std::vector<std::uint8_t> samples_covered(pixels, 0);
  std::vector<std::size_t> centre_triangle(pixels, kNoTriangle);
  std::array<double, 3> barycentric;
  Triangle triangle;
  for (std::size_t t = 0; t < triangle_count; ++t) {
    if (!SetUpTriangle(window, mesh.indices[3 * t], mesh.indices[3 * t + 1],
                       mesh.indices[3 * t + 2], triangle)) {
      continue;
    }
    const int x_first = FirstPixel(triangle.min_x, width);
    const int x_last = LastPixel(triangle.max_x, width);
    const int y_first = FirstPixel(triangle.min_y, height);
    const int y_last = LastPixel(triangle.max_y, height);
    for (int y = y_first; y <= y_last; ++y) {
      const double centre_y = y + kPixelCentre;
      for (int x = x_first; x <= x_last; ++x) {
        const double centre_x = x + kPixelCentre;
        std::uint8_t mask = 0;
        for (int s = 0; s < kSampleCount; ++s) {
          if (Covers(triangle, centre_x + kSamples[s].dx, centre_y + kSamples[s].dy, barycentric)) {
            mask = static_cast<std::uint8_t>(mask | (1 << s));
          }
        }
        const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
        samples_covered[pixel] = static_cast<std::uint8_t>(samples_covered[pixel] | mask);
        if (mask & kCentreBit) centre_triangle[pixel] = t;
      }
    }
  }

  // Fragment stage, once per pixel whose centre is covered, with the winning triangle.
  std::vector<double> fragment_varyings(varying_count);
  std::size_t set_up = kNoTriangle;
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    const std::uint8_t mask = samples_covered[pixel];
    if (mask == 0) continue;
    const std::size_t t = centre_triangle[pixel];
    if (t != kNoTriangle) {
      if (t != set_up) {
        SetUpTriangle(window, mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2],
                      triangle);
        set_up = t;
      }
      const double centre_x = static_cast<double>(pixel % width) + kPixelCentre;
      const double centre_y = static_cast<double>(pixel / width) + kPixelCentre;
      Covers(triangle, centre_x, centre_y, barycentric);
      Interpolate(triangle, barycentric, modes, vertex_varyings, fragment_varyings.data());
      image.rgba[pixel] = model.Fragment(fragment_varyings.data());
    }
    image.coverage[pixel] = mask == kAllSamples ? Coverage::kCovered : Coverage::kUncertain;
  }
  return {};
}

}  // namespace shadecheck::reference
