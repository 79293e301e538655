// The draw loops of reference::Draw and TracePixel: the vertex stage, coverage per pixel (with the
// depth test, the worlds below), and the queue of shaded pixels. The parts they use live in
// reference/raster/: triangle set-up and coverage (triangle_setup.h), the fragment stage and its
// widening (fragment_stage.h), the cheap check (cheap_check_queue.h).
#include "reference/rasterizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "reference/raster/cheap_check_queue.h"
#include "reference/raster/fragment_stage.h"
#include "reference/raster/triangle_setup.h"

namespace shadecheck::reference {
namespace {

using raster::CheapCheckQueue;
using raster::Covers;
using raster::Edge;
using raster::FragmentStage;
using raster::InsideEdges;
using raster::kAllSamples;
using raster::kCentreBit;
using raster::kNoTriangle;
using raster::kPixelCentre;
using raster::kSampleCount;
using raster::kSamples;
using raster::PixelRange;
using raster::Reach;
using raster::SetUpTriangle;
using raster::Triangle;
using raster::WindowVertex;

/// The largest GL_DEPTH_COMPONENT24 value: a window depth d is stored as round(d * kDepthMax).
constexpr double kDepthMax = 16777215.0;

// The sample masks, the draw loops' per-pixel coverage test, live here with internal linkage so
// that the compiler inlines them into the loops (from a header it did not, a measurable cost).

/// The mask of the samples of the pixel centred at (centre_x, centre_y) that `triangle` covers.
std::uint8_t SampleMaskOfEachSample(const Triangle& triangle, double centre_x, double centre_y,
                                    std::array<double, 3>& barycentric) {
  std::uint8_t mask = 0;
  for (int s = 0; s < kSampleCount; ++s) {
    const double x = centre_x + kSamples[s].dx;
    const double y = centre_y + kSamples[s].dy;
    // Without a depth to clip, the edges decide alone (Covers would say the same).
    if (triangle.z_inside ? InsideEdges(triangle, x, y) : Covers(triangle, x, y, barycentric)) {
      mask = static_cast<std::uint8_t>(mask | (1 << s));
    }
  }
  return mask;
}

/// SampleMaskOfEachSample, decided at the centre where every edge is farther from it than a sample
/// can reach (Triangle::sample_reach): then every sample's computed edge value has the centre's
/// sign, strictly.
inline std::uint8_t SampleMask(const Triangle& triangle, double centre_x, double centre_y,
                               std::array<double, 3>& barycentric) {
  if (triangle.z_inside) {
    const double e0 = triangle.edge[0](centre_x, centre_y);
    const double e1 = triangle.edge[1](centre_x, centre_y);
    const double e2 = triangle.edge[2](centre_x, centre_y);
    const std::array<double, 3>& reach = triangle.sample_reach;
    if (e0 < -reach[0] || e1 < -reach[1] || e2 < -reach[2]) return 0;
    if (e0 > reach[0] && e1 > reach[1] && e2 > reach[2]) return kAllSamples;
  }
  return SampleMaskOfEachSample(triangle, centre_x, centre_y, barycentric);
}

/// Per edge of a triangle, what NarrowToRow needs of it: dx / dy, and whether it narrows at all.
struct RowSlopes {
  std::array<double, 3> slope;
  std::array<bool, 3> narrows;
};

/// |origin| and |crossing| bounds (pixels) within which NarrowToRow trusts an edge.
constexpr double kNarrowCoordinateBound = 0x1p24;
/// |dx / dy| bound within which NarrowToRow trusts an edge.
constexpr double kNarrowSlopeBound = 0x1p16;

/// The RowSlopes of `triangle` (once per triangle).
inline RowSlopes SlopesOf(const Triangle& triangle) {
  RowSlopes out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const Edge& edge = triangle.edge[i];
    out.slope[i] = edge.dy == 0 ? 0.0 : edge.dx / edge.dy;
    out.narrows[i] = edge.dy != 0 && std::abs(out.slope[i]) < kNarrowSlopeBound &&
                     std::abs(edge.origin_x) < kNarrowCoordinateBound &&
                     std::abs(edge.origin_y) < kNarrowCoordinateBound;
  }
  return out;
}

/// Narrows [x_first, x_last] to the pixels of the row centred at `centre_y` that some sample of
/// may lie inside every edge of `triangle`: the others' SampleMask is 0 for certain, so skipping
/// them changes nothing. Per edge the real crossing of the row, widened by the samples' reach
/// (kEdgeUncertaintyPixels across, times the slope along) and a whole pixel for the roundings of
/// the crossing and of the edge function (2^-40 of a pixel here, given the bounds tested); an
/// edge beyond those bounds (nearly horizontal, or far from the image) narrows nothing.
inline void NarrowToRow(const Triangle& triangle, const RowSlopes& slopes, double centre_y,
                        int& x_first, int& x_last) {
  double low = x_first;
  double high = x_last;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!slopes.narrows[i]) continue;
    const Edge& edge = triangle.edge[i];
    const double slope = slopes.slope[i];
    const double crossing = edge.origin_x + slope * (centre_y - edge.origin_y);
    if (!(std::abs(crossing) < kNarrowCoordinateBound)) continue;
    const double spread = (1 + std::abs(slope)) * kEdgeUncertaintyPixels + 1;
    // The edge function is -sign·dy·(x - crossing): inside below the crossing when sign·dy > 0.
    if (edge.sign * edge.dy > 0) {
      high = std::min(high, std::floor(crossing + spread - kPixelCentre));
    } else {
      low = std::max(low, std::ceil(crossing - spread - kPixelCentre));
    }
  }
  x_first = static_cast<int>(low);
  x_last = static_cast<int>(high);
}

/// The first multiple of `step` (>= 1) at or after `first` (>= 0).
inline int OnStep(int first, int step) { return (first + step - 1) / step * step; }

/// The triangle number `index` in messages.
std::string TriangleName(std::size_t index) { return "triangle " + std::to_string(index); }

// The depth test. The coverage samples stand for the places the GPU's one sample may take
// relative to the geometry; call each a world. In world s exactly the triangles covering sample s
// produce a fragment, at their depth plane's value at the pixel centre (llvmpipe interpolates
// depth from the float vertex positions at the true centre; snapping moves only the edges).
// Each world runs GL_LESS in draw order on bounds [low, high] of the stored depth: a fragment of
// depth d ± e passes for certain below low by more than kDepthStep, fails for certain above high
// by more than kDepthStep, and otherwise ties: the world is undecided and low drops to d - e.
// After the draw a pixel no world changed in keeps its state. It is kCovered only if in every
// world a fragment of this draw certainly won and the winners continue one surface (their depths
// agree within the band plus the slope across the samples, as the two triangles of a shared edge
// do), so a partial coverage matters only where it could win, and a silhouette in front of an
// earlier triangle of the same draw is uncertain too. Otherwise it is kUncertain. Colour and depth
// are the centre world's, its ties decided as GL would in exact arithmetic.

/// One pixel's worlds during a depth-tested draw, set from the image when a triangle first
/// reaches the pixel.
struct PixelWorlds {
  std::array<double, kSampleCount> low;  // bounds of the stored depth in each world
  std::array<double, kSampleCount> high;
  std::array<float, kSampleCount> slope;  // depth slope of the world's winner, if it won certainly
  double depth;                           // the centre world's depth, as GL in exact arithmetic
  std::uint8_t changed;  // worlds in which a fragment of this draw passed or may have passed
  std::uint8_t tied;     // worlds whose outcome is undecidable
};

/// The 24-bit value GL stores for window depth `depth`.
double Quantised(double depth) { return std::round(depth * kDepthMax); }

/// Whether the winners of all worlds continue the centre world's surface: within the band of
/// their errors plus their depth change across the samples' reach of the centre.
bool ContinuesOneSurface(const PixelWorlds& p) {
  const double centre = 0.5 * (p.low[0] + p.high[0]);
  const double centre_error = 0.5 * (p.high[0] - p.low[0]);
  for (int s = 1; s < kSampleCount; ++s) {
    const double depth = 0.5 * (p.low[s] + p.high[s]);
    const double error = 0.5 * (p.high[s] - p.low[s]);
    const double reach = (static_cast<double>(p.slope[0]) + p.slope[s]) * kEdgeUncertaintyPixels;
    if (!(std::abs(depth - centre) <= kDepthStep + centre_error + error + reach)) return false;
  }
  return true;
}

/// Flat varyings are constant per triangle and jump across the edges between triangles, so a
/// pixel whose samples fall in triangles with different flat values could show either: it is
/// uncertain like a silhouette. Tells whether triangles `a` and `b` give the same flat values.
class FlatValues {
 public:
  FlatValues(const Mesh& mesh, const std::vector<Interpolation>& modes,
             const std::vector<double>& vertex_varyings, bool provoking_first)
      : mesh_(mesh),
        vertex_varyings_(vertex_varyings),
        count_(modes.size()),
        provoking_(provoking_first ? 0 : 2) {
    for (std::size_t i = 0; i < modes.size(); ++i) {
      if (modes[i] == Interpolation::kFlat) flat_.push_back(i);
    }
  }

  /// Whether the model has any flat varying.
  bool any() const { return !flat_.empty(); }

  /// Whether triangles `a` and `b` give every flat varying the same value.
  bool Same(std::size_t a, std::size_t b) const {
    if (a == b) return true;
    const double* va = Provoking(a);
    const double* vb = Provoking(b);
    for (std::size_t i : flat_) {
      if (va[i] != vb[i]) return false;
    }
    return true;
  }

 private:
  const double* Provoking(std::size_t t) const {
    return vertex_varyings_.data() + mesh_.indices[3 * t + provoking_] * count_;
  }

  const Mesh& mesh_;
  const std::vector<double>& vertex_varyings_;
  std::size_t count_;
  int provoking_;
  std::vector<std::size_t> flat_;
};

/// DrawQuery::mask: whether a pixel is drawn.
class PixelMask {
 public:
  explicit PixelMask(const std::vector<std::uint8_t>* mask) : mask_(mask) {}
  bool Has(std::size_t pixel) const { return mask_ == nullptr || (*mask_)[pixel] != 0; }
  // Every pixel off the mask excluded from the comparison.
  void ExcludeOthers(ReferenceImage& image) const {
    if (mask_ == nullptr) return;
    for (std::size_t i = 0; i < image.coverage.size(); ++i) {
      if ((*mask_)[i] == 0) image.coverage[i] = Coverage::kUncertain;
    }
  }

 private:
  const std::vector<std::uint8_t>* mask_;
};

/// A draw without the depth test: later triangles overwrite; a pixel is kCovered where the
/// draw's triangles together cover all its samples, kUncertain where they cover some, or where
/// its samples fall in triangles whose flat varyings differ.
void DrawOverwriting(const Mesh& mesh, const std::vector<WindowVertex>& window,
                     bool provoking_first, const FlatValues& flat, int step, const PixelMask& only,
                     CheapCheckQueue& cheap_check, ReferenceImage& image) {
  const int width = image.width;
  const int height = image.height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  const std::size_t triangle_count = mesh.indices.size() / 3;
  std::vector<std::uint8_t> samples_covered(pixels, 0);
  std::vector<std::size_t> centre_triangle(pixels, kNoTriangle);
  // Only with flat varyings: per pixel, whether its samples lie in triangles of different values.
  std::vector<std::uint8_t> flat_jump(flat.any() ? pixels : 0, 0);
  std::vector<std::size_t> sample_triangle(flat.any() ? pixels : 0, kNoTriangle);
  std::array<double, 3> barycentric;
  Triangle triangle;
  for (std::size_t t = 0; t < triangle_count; ++t) {
    if (!SetUpTriangle(window, mesh.indices[3 * t], mesh.indices[3 * t + 1],
                       mesh.indices[3 * t + 2], provoking_first, triangle)) {
      continue;
    }
    const PixelRange range = Reach(triangle, width, height);
    const RowSlopes slopes = SlopesOf(triangle);
    for (int y = OnStep(range.y_first, step); y <= range.y_last; y += step) {
      const double centre_y = y + kPixelCentre;
      int x_first = range.x_first;
      int x_last = range.x_last;
      NarrowToRow(triangle, slopes, centre_y, x_first, x_last);
      for (int x = OnStep(x_first, step); x <= x_last; x += step) {
        const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
        if (!only.Has(pixel)) continue;
        const std::uint8_t mask = SampleMask(triangle, x + kPixelCentre, centre_y, barycentric);
        samples_covered[pixel] = static_cast<std::uint8_t>(samples_covered[pixel] | mask);
        if (mask & kCentreBit) centre_triangle[pixel] = t;
        if (flat.any() && mask != 0) {
          std::size_t& seen = sample_triangle[pixel];
          if (seen != kNoTriangle && !flat.Same(seen, t)) flat_jump[pixel] = 1;
          seen = t;
        }
      }
    }
  }

  // Fragment stage, once per pixel whose centre is covered, with the winning triangle.
  for (int y = 0; y < height; y += step) {
    for (int x = 0; x < width; x += step) {
      const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
      const std::uint8_t mask = samples_covered[pixel];
      if (mask == 0) continue;
      const std::size_t t = centre_triangle[pixel];
      if (t != kNoTriangle) cheap_check.Add(x, y, t);
      const bool jump = flat.any() && flat_jump[pixel];
      image.coverage[pixel] =
          mask == kAllSamples && !jump ? Coverage::kCovered : Coverage::kUncertain;
    }
  }
}

/// A draw with the depth test (GL_LESS, depth writes on), as the comment above PixelWorlds says.
void DrawDepthTested(const Mesh& mesh, const std::vector<WindowVertex>& window,
                     bool provoking_first, int step, const PixelMask& only,
                     CheapCheckQueue& cheap_check, ReferenceImage& image) {
  const int width = image.width;
  const int height = image.height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  const std::size_t triangle_count = mesh.indices.size() / 3;
  std::vector<std::uint8_t> touched(pixels, 0);
  std::vector<std::size_t> centre_triangle(pixels, kNoTriangle);
  // Uninitialised: only pixels a triangle reaches are set up, and only they are read.
  const auto worlds = std::make_unique_for_overwrite<PixelWorlds[]>(pixels);
  std::array<double, 3> barycentric;
  Triangle triangle;
  for (std::size_t t = 0; t < triangle_count; ++t) {
    if (!SetUpTriangle(window, mesh.indices[3 * t], mesh.indices[3 * t + 1],
                       mesh.indices[3 * t + 2], provoking_first, triangle)) {
      continue;
    }
    const double error = triangle.depth_error;
    const float slope = static_cast<float>(triangle.depth_slope);
    const PixelRange range = Reach(triangle, width, height);
    const RowSlopes slopes = SlopesOf(triangle);
    for (int y = OnStep(range.y_first, step); y <= range.y_last; y += step) {
      const double centre_y = y + kPixelCentre;
      int x_first = range.x_first;
      int x_last = range.x_last;
      NarrowToRow(triangle, slopes, centre_y, x_first, x_last);
      for (int x = OnStep(x_first, step); x <= x_last; x += step) {
        const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
        if (!only.Has(pixel)) continue;
        const double centre_x = x + kPixelCentre;
        const std::uint8_t mask = SampleMask(triangle, centre_x, centre_y, barycentric);
        if (mask == 0) continue;
        PixelWorlds& p = worlds[pixel];
        if (!touched[pixel]) {
          touched[pixel] = 1;
          p.low.fill(image.depth_bounds[pixel].low);
          p.high.fill(image.depth_bounds[pixel].high);
          p.slope.fill(0.0f);
          p.depth = image.depth[pixel];
          p.changed = 0;
          p.tied = 0;
        }
        const double depth = triangle.DepthAt(centre_x, centre_y);
        for (int s = 0; s < kSampleCount; ++s) {
          const auto bit = static_cast<std::uint8_t>(1 << s);
          if (!(mask & bit)) continue;
          if (p.low[s] - (depth + error) > kDepthStep) {  // nearer than anything stored: passes
            p.low[s] = depth - error;
            p.high[s] = depth + error;
            p.slope[s] = slope;
            p.changed = static_cast<std::uint8_t>(p.changed | bit);
            p.tied = static_cast<std::uint8_t>(p.tied & ~bit);
            if (s == 0) {
              centre_triangle[pixel] = t;
              p.depth = depth;
            }
          } else if (!((depth - error) - p.high[s] > kDepthStep)) {  // not surely behind: a tie
            p.low[s] = std::min(p.low[s], depth - error);
            p.changed = static_cast<std::uint8_t>(p.changed | bit);
            p.tied = static_cast<std::uint8_t>(p.tied | bit);
            if (s == 0 && Quantised(depth) < Quantised(p.depth)) {
              centre_triangle[pixel] = t;
              p.depth = depth;
            }
          }
        }
      }
    }
  }

  // Each pixel's outcome; the fragment stage runs once per pixel whose centre world this draw won.
  for (int y = 0; y < height; y += step) {
    for (int x = 0; x < width; x += step) {
      const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
      if (!touched[pixel]) continue;
      const PixelWorlds& p = worlds[pixel];
      if (p.changed == 0) continue;
      const std::size_t t = centre_triangle[pixel];
      if (t != kNoTriangle) cheap_check.Add(x, y, t);
      image.depth[pixel] = p.depth;
      DepthBounds& bounds = image.depth_bounds[pixel];
      bounds.low = *std::min_element(p.low.begin(), p.low.end());
      bounds.high = *std::max_element(p.high.begin(), p.high.end());
      const bool certain = p.tied == 0 && p.changed == kAllSamples && ContinuesOneSurface(p);
      image.coverage[pixel] = certain ? Coverage::kCovered : Coverage::kUncertain;
      if (p.tied != 0) ++image.depth_ties;
    }
  }
}

/// The vertex stage's outputs for every mesh vertex, in window coordinates.
struct VertexStageOutput {
  std::vector<WindowVertex> window;
  std::vector<double> varyings;  // varyings().size() per vertex
  std::vector<Interval> bands;   // the same as bands, when asked for
};

/// Vertex stage, perspective divide, viewport transform; fails on a vertex the reference cannot
/// place (w <= 0, non-finite).
Result<VertexStageOutput> RunVertexStage(const ShaderModel& model, const Mesh& mesh, int width,
                                         int height, bool bands) {
  const std::size_t varying_count = model.varyings().size();
  VertexStageOutput out;
  out.varyings.resize(mesh.vertices.size() * varying_count);
  out.window.resize(mesh.vertices.size());
  const double half_width = 0.5 * width;
  const double half_height = 0.5 * height;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const glm::dvec4 p = model.Vertex(mesh.vertices[v], out.varyings.data() + v * varying_count);
    const double z_ndc = p.z / p.w;
    out.window[v] = WindowVertex{(p.x / p.w + 1) * half_width,
                                 (p.y / p.w + 1) * half_height,
                                 z_ndc,
                                 0.5 * z_ndc + 0.5,
                                 p.w,
                                 1 / p.w};
  }
  const std::size_t triangle_count = mesh.indices.size() / 3;
  for (std::size_t t = 0; t < triangle_count; ++t) {
    for (int k = 0; k < 3; ++k) {
      const WindowVertex& vertex = out.window[mesh.indices[3 * t + k]];
      // A w that is no number (inf - inf, 0 * inf) says nothing about the camera plane.
      if (std::isfinite(vertex.w) && !(vertex.w > 0)) {
        return Fail(TriangleName(t) +
                    " crosses the camera plane (w <= 0); the reference does not clip it");
      }
      if (!std::isfinite(vertex.w) || !std::isfinite(vertex.x) || !std::isfinite(vertex.y) ||
          !std::isfinite(vertex.z_ndc)) {
        return Fail(TriangleName(t) + " has a vertex with a non-finite clip position");
      }
    }
  }
  if (bands) {
    out.bands.resize(mesh.vertices.size() * varying_count);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      model.VertexBand(mesh.vertices[v], out.bands.data() + v * varying_count);
    }
  }
  return out;
}

}  // namespace

Result<void> Draw(const ShaderModel& model, const Mesh& mesh, ReferenceImage& image,
                  const DrawState& state, const DrawQuery& query) {
  const std::size_t image_pixels =
      static_cast<std::size_t>(std::max(image.width, 0)) * std::max(image.height, 0);
  if (image.rgba.size() != image_pixels || image.coverage.size() != image_pixels) {
    return Fail("the reference image is " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " but holds " + std::to_string(image.rgba.size()) +
                " colours and " + std::to_string(image.coverage.size()) + " coverage values");
  }
  if (state.depth_test) {
    if (image.depth.empty()) {
      return Fail(
          "depth test needs an image with a depth buffer (ClearedImage with a clear depth)");
    }
    if (image.depth.size() != image_pixels || image.depth_bounds.size() != image_pixels) {
      return Fail("the reference image is " + std::to_string(image.width) + "x" +
                  std::to_string(image.height) + " but holds " +
                  std::to_string(image.depth.size()) + " depths and " +
                  std::to_string(image.depth_bounds.size()) + " depth bounds");
    }
  }
  if (query.mask != nullptr && query.mask->size() != image_pixels) {
    return Fail("the pixel mask holds " + std::to_string(query.mask->size()) +
                " pixels, the image " + std::to_string(image_pixels));
  }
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

  auto stage = RunVertexStage(model, mesh, image.width, image.height, state.bands);
  if (!stage) return std::unexpected(stage.error());
  const std::vector<Interpolation>& modes = model.varyings();
  if (state.bands) {
    if (image.bands.empty()) {
      // What earlier draws and the clear left is exact: the clear colour is a float.
      image.bands.resize(image_pixels);
      for (std::size_t i = 0; i < image_pixels; ++i) {
        for (int c = 0; c < 4; ++c) {
          const auto value = static_cast<float>(image.rgba[i][c]);
          image.bands[i].lo[static_cast<std::size_t>(c)] = value;
          image.bands[i].hi[static_cast<std::size_t>(c)] = value;
        }
      }
    }
  }
  if (query.regions && image.regions.empty()) image.regions.assign(image_pixels, 0);
  FragmentStage fragments(model, mesh, stage->window, stage->varyings, stage->bands,
                          state.provoking_first, image.width, image.height,
                          query.exact_interpolation);
  CheapCheckQueue cheap_check(fragments, image, state, query.grid);
  // DrawQuery::grid: the pixels off the grid are not drawn at all.
  const int step = state.bands && state.actual == nullptr && query.grid > 1 ? query.grid : 1;
  const PixelMask only(query.mask);
  if (state.depth_test) {
    DrawDepthTested(mesh, stage->window, state.provoking_first, step, only, cheap_check, image);
  } else {
    const FlatValues flat(mesh, modes, stage->varyings, state.provoking_first);
    DrawOverwriting(mesh, stage->window, state.provoking_first, flat, step, only, cheap_check,
                    image);
  }
  cheap_check.Flush();
  only.ExcludeOthers(image);
  image.band_sample = state.actual != nullptr ? cheap_check.sample() : 0;
  return {};
}

Result<std::optional<PixelTrace>> TracePixel(const ShaderModel& model, const Mesh& mesh, int width,
                                             int height, const DrawState& state, int x, int y) {
  auto stage = RunVertexStage(model, mesh, width, height, /*bands=*/true);
  if (!stage) return std::unexpected(stage.error());
  const double centre_x = x + kPixelCentre;
  const double centre_y = y + kPixelCentre;
  // The last triangle covering the centre: the one GL's later overwrite leaves (no depth test).
  std::optional<std::size_t> covering;
  std::array<double, 3> barycentric{};
  Triangle triangle;
  for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    if (!SetUpTriangle(stage->window, mesh.indices[3 * t], mesh.indices[3 * t + 1],
                       mesh.indices[3 * t + 2], state.provoking_first, triangle)) {
      continue;
    }
    if (Covers(triangle, centre_x, centre_y, barycentric)) covering = t;
  }
  if (!covering) return std::optional<PixelTrace>();
  FragmentStage fragments(model, mesh, stage->window, stage->varyings, stage->bands,
                          state.provoking_first, width, height);
  PixelTrace trace;
  trace.triangle = *covering;
  trace.value = fragments.Shade(*covering, x, y);
  trace.band = fragments.ShadeBand(trace.branches);
  trace.barycentric = fragments.barycentric();
  trace.varyings = fragments.varyings();
  trace.varying_bands = fragments.varying_bands();
  FragmentStage arithmetic(model, mesh, stage->window, stage->varyings, stage->bands,
                           state.provoking_first, width, height, /*exact_interpolation=*/true);
  arithmetic.Locate(*covering, x, y);
  std::vector<BranchBand> arithmetic_branches;
  trace.arithmetic_band = arithmetic.ShadeBand(arithmetic_branches);
  return std::optional<PixelTrace>(std::move(trace));
}

}  // namespace shadecheck::reference
