#include "reference/rasterizer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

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
// |z_ndc| of every vertex at most this: a point's z_ndc, a convex combination computed with a few
// roundings, cannot leave [-1, 1] (Triangle::z_inside).
constexpr double kZInside = 1.0 - 0x1p-20;
constexpr std::size_t kNoTriangle = std::numeric_limits<std::size_t>::max();
/// The largest GL_DEPTH_COMPONENT24 value: a window depth d is stored as round(d * kDepthMax).
constexpr double kDepthMax = 16777215.0;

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
  const double dx = end.x - origin.x;
  const double dy = end.y - origin.y;
  return Edge{
      origin.x, origin.y, dx, dy, flip ? -1.0 : 1.0, inclusive, std::abs(dx) + std::abs(dy)};
}

/// Whether a point with edge-function value `value` is on the inside of `edge`.
bool InsideOf(const Edge& edge, double value) {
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

/// Whether the triangle covers window point (x, y) (inside all edges and the depth range); if
/// so, `barycentric` holds its screen-space barycentric coordinates.
bool Covers(const Triangle& triangle, double x, double y, std::array<double, 3>& barycentric,
            std::array<double, 3>& e) {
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

/// Covers, without the edge values.
bool Covers(const Triangle& triangle, double x, double y, std::array<double, 3>& barycentric) {
  std::array<double, 3> e;
  return Covers(triangle, x, y, barycentric, e);
}

/// Whether (x, y) is inside the three edges of `triangle` (Covers without the depth clip).
bool InsideEdges(const Triangle& triangle, double x, double y) {
  for (int i = 0; i < 3; ++i) {
    if (!InsideOf(triangle.edge[i], triangle.edge[i](x, y))) return false;
  }
  return true;
}

/// The perspective-correct weights of the vertices at screen-space `barycentric`.
std::array<double, 3> PerspectiveWeights(const Triangle& triangle,
                                         const std::array<double, 3>& barycentric) {
  std::array<double, 3> perspective;
  for (int i = 0; i < 3; ++i) perspective[i] = barycentric[i] * triangle.inverse_w[i];
  const double perspective_sum = perspective[0] + perspective[1] + perspective[2];
  for (int i = 0; i < 3; ++i) perspective[i] /= perspective_sum;
  return perspective;
}

/// Interpolates the varyings at screen-space `barycentric` (perspective-correct weights
/// `perspective`) into `out`.
void Interpolate(const Triangle& triangle, const std::array<double, 3>& barycentric,
                 const std::array<double, 3>& perspective, const std::vector<Interpolation>& modes,
                 const std::vector<double>& vertex_varyings, double* out) {
  const std::size_t count = modes.size();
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

/// Runs the fragment stage at pixel centres, setting each winning triangle up once per run.
class FragmentStage {
 public:
  FragmentStage(const ShaderModel& model, const Mesh& mesh, const std::vector<WindowVertex>& window,
                const std::vector<double>& vertex_varyings,
                const std::vector<Interval>& vertex_bands, bool provoking_first, int width,
                int height, bool exact_interpolation = false)
      : model_(model),
        modes_(model.varyings()),
        mesh_(mesh),
        window_(window),
        vertex_varyings_(vertex_varyings),
        vertex_bands_(vertex_bands),
        provoking_first_(provoking_first),
        exact_interpolation_(exact_interpolation),
        width_(static_cast<std::size_t>(width)),
        position_error_(kWindowPositionUlps * 0x1p-24 * std::max(width, height)),
        snap_step_(kSnapPixels + position_error_),
        fragment_varyings_(modes_.size()),
        fragment_bands_(modes_.size()),
        raw_lo_(modes_.size()),
        raw_hi_(modes_.size()),
        kind_(modes_.size()),
        gradient_(modes_.size()) {}

  /// The colour triangle `t` shades at the centre of `pixel`, which it covers.
  glm::dvec4 Shade(std::size_t t, std::size_t pixel) {
    if (t != set_up_) {
      SetUpTriangle(window_, mesh_.indices[3 * t], mesh_.indices[3 * t + 1],
                    mesh_.indices[3 * t + 2], provoking_first_, triangle_);
      set_up_ = t;
    }
    const double centre_x = static_cast<double>(pixel % width_) + kPixelCentre;
    const double centre_y = static_cast<double>(pixel / width_) + kPixelCentre;
    Covers(triangle_, centre_x, centre_y, barycentric_, centre_edges_);
    centre_x_ = centre_x;
    centre_y_ = centre_y;
    perspective_ = PerspectiveWeights(triangle_, barycentric_);
    Interpolate(triangle_, barycentric_, perspective_, modes_, vertex_varyings_,
                fragment_varyings_.data());
    return model_.Fragment(fragment_varyings_.data());
  }

  /// Scalar varying components per fragment.
  std::size_t varying_count() const { return modes_.size(); }

  /// The screen-space barycentrics of the last Shade().
  const std::array<double, 3>& barycentric() const { return barycentric_; }
  /// The interpolated varyings of the last Shade().
  const std::vector<double>& varyings() const { return fragment_varyings_; }
  /// The interpolated varying bands of the last ShadeBand().
  const std::vector<Interval>& varying_bands() const { return fragment_bands_; }

  /// The band of the pixel Shade(t, pixel) just shaded (same triangle, same barycentrics); at an
  /// ambiguous pixel its branch combinations' bands go to `branches` (BandWithBranches).
  PixelBand ShadeBand(std::vector<BranchBand>& branches) {
    return BandWithBranches(ShadeBoxes().data(), branches);
  }

  /// The varying bands of the pixel Shade(t, pixel) just shaded (its inputs' boxes).
  const std::vector<Interval>& ShadeBoxes() {
    PrepareBands();
    InterpolateBands(raw_lo_.data(), raw_hi_.data());
    const std::size_t count = modes_.size();
    for (std::size_t k = 0; k < count; ++k) {
      switch (kind_[k]) {
        case BoxKind::kBounds:
          fragment_bands_[k] = Interval::Bounds(raw_lo_[k], raw_hi_[k]);
          break;
        case BoxKind::kFlat:
          fragment_bands_[k] = vertex_bands_[triangle_.provoking * count + k];
          break;
        case BoxKind::kUndefined:
          fragment_bands_[k] = Interval::Undefined();
          break;
        case BoxKind::kUnbounded:
          fragment_bands_[k] = Interval::Bounds(-INFINITY, INFINITY);
          break;
      }
    }
    return fragment_bands_;
  }

  /// The boxes of ShadeBoxes before their ends are rounded outward to floats (so inside them),
  /// into `lo` and `hi` (varying_count() each); false, leaving them unspecified, if some box is
  /// undefined, may be NaN or is unbounded.
  bool ShadeRawBoxes(double* lo, double* hi) {
    PrepareBands();
    return InterpolateBands(lo, hi);
  }

  /// The fragment stage's value at varyings `varyings` (any point of some pixel's boxes).
  glm::dvec4 ValueAt(const double* varyings) const { return model_.Fragment(varyings); }

  /// Whether the band over every box a pixel of the triangle of the last Shade() may get decides
  /// every comparison and holds nothing undefined or NaN: then so does each of its pixels' bands
  /// (their boxes lie inside). Computed once per triangle and draw.
  bool TriangleDecided() {
    if (decided_.empty()) decided_.assign(mesh_.indices.size() / 3, kUnknown);
    std::int8_t& decided = decided_[set_up_];
    if (decided == kUnknown) decided = TriangleBoxes() && BandDecides(triangle_boxes_) ? 1 : 0;
    return decided == 1;
  }

  /// The fragment stage's band over the varying boxes `boxes`, with its flags. Where it is
  /// ambiguous, the stage is evaluated again per combination of branches of its undecided selects
  /// (ForcedBranches, depth first in order of appearance, if_true first), their bands go to
  /// `branches` (cleared first) and the result is their hull with their flags, the GPU's colour
  /// to lie in one of them. More than kMaxForcedSelects undecided selects on some path: the hull
  /// of both branches at each, PixelBand::hulled, `branches` empty. Anything else: BandOf.
  PixelBand BandWithBranches(const Interval* boxes, std::vector<BranchBand>& branches) const {
    branches.clear();
    PixelBand hull = BandOf(boxes);
    if (!hull.ambiguous) return hull;
    if (!ForceBranches(boxes, BranchChoices{}, branches)) {
      branches.clear();
      hull.hulled = true;
      return hull;
    }
    PixelBand out;
    out.ambiguous = true;
    out.lo.fill(INFINITY);
    out.hi.fill(-INFINITY);
    for (const BranchBand& branch : branches) {
      for (std::size_t c = 0; c < 4; ++c) {
        out.lo[c] = std::min(out.lo[c], branch.band.lo[c]);
        out.hi[c] = std::max(out.hi[c], branch.band.hi[c]);
      }
      out.undefined = out.undefined || branch.band.undefined;
      out.may_be_nan = out.may_be_nan || branch.band.may_be_nan;
    }
    return out;
  }

  /// The fragment stage's band over the varying boxes `boxes`, with its flags.
  PixelBand BandOf(const Interval* boxes) const {
    t_undecided_selects = 0;
    const IntervalVec4 band = model_.FragmentBand(boxes);
    PixelBand out;
    out.ambiguous = t_undecided_selects != 0;
    for (int c = 0; c < 4; ++c) {
      out.lo[static_cast<std::size_t>(c)] = static_cast<float>(band[c].lo());
      out.hi[static_cast<std::size_t>(c)] = static_cast<float>(band[c].hi());
      out.undefined = out.undefined || band[c].undefined();
      out.may_be_nan = out.may_be_nan || band[c].may_be_nan();
    }
    return out;
  }

 private:
  const ShaderModel& model_;
  const std::vector<Interpolation>& modes_;
  const Mesh& mesh_;
  const std::vector<WindowVertex>& window_;
  // How far, in pixels, the GPU's float window position of a vertex may lie from the reference's
  // double one: the float MVP product, the divide by w and the viewport each lose a few ULPs of
  // the clip coordinates; 8 ULPs of the larger image dimension bounds their sum (and the
  // roundings of llvmpipe's plane evaluation from the framebuffer origin, a few ULPs of x and y).
  static constexpr double kWindowPositionUlps = 8.0;
  // llvmpipe snaps window positions to 1/256 pixel for coverage only (half a step per coordinate
  // at most); its attribute planes come from the unsnapped float vertices (lp_setup_tri.c passes
  // them to the setup function). So snapping matters only where it can move a triangle's edge
  // across a pixel centre: there the neighbouring triangle's plane may shade the pixel.
  static constexpr double kSnapPixels = 1.0 / 512.0;
  // Euclidean length of a per-coordinate displacement bound: how far a point moves at most.
  static constexpr double kDiagonal = 1.4142135623730951;

  // Per varying of triangle `t` (set up into `triangle`): its screen gradient |da/dx| + |da/dy|
  // times the perspective's stretch, into `gradient`.
  void TriangleGradients(const Triangle& triangle, double* gradient) const {
    std::array<const WindowVertex*, 3> p;
    for (int i = 0; i < 3; ++i) p[i] = &window_[triangle.vertex[i]];
    const double det =
        (p[1]->x - p[0]->x) * (p[2]->y - p[0]->y) - (p[2]->x - p[0]->x) * (p[1]->y - p[0]->y);
    const double w_min = std::min({p[0]->w, p[1]->w, p[2]->w});
    const double w_max = std::max({p[0]->w, p[1]->w, p[2]->w});
    const double stretch = w_max / w_min;  // perspective-correct gradients differ by at most this
    const double scale = stretch / std::abs(det);
    const std::size_t count = modes_.size();
    for (std::size_t k = 0; k < count; ++k) {
      if (modes_[k] == Interpolation::kFlat) {
        gradient[k] = 0.0;
        continue;
      }
      std::array<double, 3> v;
      for (int i = 0; i < 3; ++i) v[i] = vertex_varyings_[triangle.vertex[i] * count + k];
      const double dx = (v[1] - v[0]) * (p[2]->y - p[0]->y) - (v[2] - v[0]) * (p[1]->y - p[0]->y);
      const double dy = (v[2] - v[0]) * (p[1]->x - p[0]->x) - (v[1] - v[0]) * (p[2]->x - p[0]->x);
      gradient[k] = (std::abs(dx) + std::abs(dy)) * scale;
    }
  }

  // The largest magnitude of varying `k` in the bands of `triangle`'s vertices.
  double LargestVertexValue(const Triangle& triangle, std::size_t k) const {
    const std::size_t count = modes_.size();
    double largest = 0.0;
    for (int i = 0; i < 3; ++i) {
      const Interval& band = vertex_bands_[triangle.vertex[i] * count + k];
      largest = std::max({largest, std::abs(band.lo()), std::abs(band.hi())});
    }
    return largest;
  }

  // Per varying, the largest gradient and vertex value over the draw's triangles (computed once
  // per draw): a bound for any triangle that llvmpipe's snapping may let shade a pixel of the
  // current one.
  void SetUpDrawMaxima() {
    const std::size_t count = modes_.size();
    draw_gradient_.assign(count, 0.0);
    draw_largest_.assign(count, 0.0);
    std::vector<double> gradient(count);
    // Only the vertices matter for the gradients; a triangle of zero area is not drawn.
    Triangle triangle{};
    for (std::size_t t = 0; t < mesh_.indices.size() / 3; ++t) {
      for (std::size_t i = 0; i < 3; ++i) triangle.vertex[i] = mesh_.indices[3 * t + i];
      const WindowVertex& a = window_[triangle.vertex[0]];
      const WindowVertex& b = window_[triangle.vertex[1]];
      const WindowVertex& c = window_[triangle.vertex[2]];
      if (!((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y) != 0)) continue;
      TriangleGradients(triangle, gradient.data());
      for (std::size_t k = 0; k < count; ++k) {
        draw_gradient_[k] = std::max(draw_gradient_[k], gradient[k]);
        draw_largest_[k] = std::max(draw_largest_[k], LargestVertexValue(triangle, k));
      }
    }
    draw_maxima_ready_ = true;
  }

  // Per varying of the current triangle: how much its interpolated value may move when the
  // vertices move by position_error_ (its screen gradient, times the perspective's stretch),
  // plus llvmpipe's interpolation error; and, for pixels SnapDistance finds near an edge, how much
  // more a neighbouring triangle's plane may differ there (both planes agree on the shared edge,
  // so by at most the sum of their gradients times the distance). Kept in widening_cache_, a
  // direct-mapped cache of kWideningCacheSlots triangles: the pixel loop returns to the
  // triangles of the row below every row.
  void SetUpWidening() {
    if (!draw_maxima_ready_) SetUpDrawMaxima();
    const std::size_t count = modes_.size();
    for (int i = 0; i < 3; ++i) {
      const Edge& edge = triangle_.edge[static_cast<std::size_t>(i)];
      // Each end moves by at most snap_step_ per coordinate, so the edge moves by at most
      // (|nx| + |ny|) snap_step_ across itself, n its unit normal: (|dx| + |dy|) / length.
      edge_reach_[static_cast<std::size_t>(i)] =
          (std::abs(edge.dx) + std::abs(edge.dy)) * snap_step_;
    }
    if (widening_tags_.empty()) {
      widening_tags_.assign(kWideningCacheSlots, kNoTriangle);
      widening_cache_.resize(kWideningCacheSlots * 3 * count);
      planes_cache_.resize(kWideningCacheSlots * count);
      planes_ordinary_cache_.resize(kWideningCacheSlots);
    }
    const std::size_t slot = set_up_ % kWideningCacheSlots;
    widening_ = widening_cache_.data() + slot * 3 * count;
    edge_widening_ = widening_ + count;
    edge_gradient_ = edge_widening_ + count;
    planes_ = planes_cache_.data() + slot * count;
    if (widening_tags_[slot] == set_up_) {
      planes_ordinary_ = planes_ordinary_cache_[slot] != 0;
      return;
    }
    widening_tags_[slot] = set_up_;
    SetUpPlanes();
    planes_ordinary_cache_[slot] = planes_ordinary_ ? 1 : 0;
    TriangleGradients(triangle_, gradient_.data());
    for (std::size_t k = 0; k < count; ++k) {
      if (modes_[k] == Interpolation::kFlat || exact_interpolation_) {
        widening_[k] = 0.0;
        edge_widening_[k] = 0.0;
        edge_gradient_[k] = 0.0;
        continue;
      }
      const double largest = LargestVertexValue(triangle_, k);
      const double around = draw_gradient_[k];
      const double around_largest = draw_largest_[k];
      const double interpolation =
          (modes_[k] == Interpolation::kSmooth ? kPerspectiveInterpolationError
                                               : kAffineInterpolationError) *
          0x1p-24;
      widening_[k] = gradient_[k] * position_error_ + interpolation * largest;
      // A neighbour's value: ours plus both gradients times the distance to the shared edge,
      // with the neighbour's own widening (its gradient and its vertices' largest value).
      edge_gradient_[k] = gradient_[k] + around;
      edge_widening_[k] = around * position_error_ + interpolation * around_largest;
    }
  }

  // Every drawn triangle's edges with the triangle, sorted by EdgeKey (once per draw, at the
  // first pixel near an edge).
  void SetUpEdgeTriangles() {
    Triangle triangle;
    edge_triangles_.reserve(mesh_.indices.size());
    for (std::size_t t = 0; t < mesh_.indices.size() / 3; ++t) {
      if (!SetUpTriangle(window_, mesh_.indices[3 * t], mesh_.indices[3 * t + 1],
                         mesh_.indices[3 * t + 2], provoking_first_, triangle)) {
        continue;
      }
      for (std::size_t i = 0; i < 3; ++i) {
        edge_triangles_.emplace_back(
            EdgeKey(mesh_.indices[3 * t + i], mesh_.indices[3 * t + (i + 1) % 3]), t);
      }
    }
    std::sort(edge_triangles_.begin(), edge_triangles_.end());
  }

  // The key of the mesh edge between vertices `a` and `b`, either way round.
  static std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
  }

  // The distance from (x, y) to the line through window vertices `a` and `b`, in pixels.
  double LineDistance(std::uint32_t a, std::uint32_t b, double x, double y) const {
    const WindowVertex& p = window_[a];
    const WindowVertex& q = window_[b];
    const double dx = q.x - p.x;
    const double dy = q.y - p.y;
    return std::abs(dx * (y - p.y) - dy * (x - p.x)) / std::hypot(dx, dy);
  }

  // Whether the disc of radius `radius` around (x, y) meets triangle `t`'s edge lines other than
  // the one between `a` and `b`, or holds one of its vertices.
  bool DiscMeetsOtherEdges(std::size_t t, std::uint32_t a, std::uint32_t b, double x, double y,
                           double radius) const {
    const std::uint32_t* v = &mesh_.indices[3 * t];
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t u = v[i];
      const std::uint32_t w = v[(i + 1) % 3];
      if (std::hypot(window_[u].x - x, window_[u].y - y) <= radius) return true;
      if (EdgeKey(u, w) == EdgeKey(a, b)) continue;
      if (!(LineDistance(u, w, x, y) > radius)) return true;
    }
    return false;
  }

  // How far, in pixels, the varyings of the pixel centre (x, y) may be extrapolated from another
  // triangle's plane (the distance to where that plane agrees with the current one), or 0 if
  // no other triangle can shade it. It can where the centre lies within an edge's reach
  // (|edge(x, y)| <= reach times the length): llvmpipe's snapped edge may cross it. If the disc of
  // radius reach_max (how far any point of a triangle may move) around it meets only the current
  // triangle and the one across that edge, only that one can, and its plane agrees with ours on
  // the edge's line: the distance to it. Otherwise any triangle within reach_max may: reach_max.
  // `edges` holds the edge functions' values at (x, y), as Covers computes them.
  double SnapDistance(double x, double y, const std::array<double, 3>& edges) {
    const double reach_max = kDiagonal * snap_step_ * (1 + 0x1p-40);
    int near = 0;
    int near_edge = 0;
    for (int i = 0; i < 3; ++i) {
      const auto e = static_cast<std::size_t>(i);
      // The slack covers the rounding of the comparison itself (relative 2^-50 of pixel sizes).
      if (!(std::abs(edges[e]) > edge_reach_[e] * (1 + 0x1p-40))) {
        ++near;
        near_edge = i;
      }
    }
    if (near == 0) return 0.0;
    if (near > 1) return reach_max;
    if (edge_triangles_.empty()) SetUpEdgeTriangles();
    const std::uint32_t a = triangle_.vertex[static_cast<std::size_t>(near_edge + 1) % 3];
    const std::uint32_t b = triangle_.vertex[static_cast<std::size_t>(near_edge + 2) % 3];
    const auto [first, last] =
        std::equal_range(edge_triangles_.begin(), edge_triangles_.end(),
                         std::pair<std::uint64_t, std::size_t>(EdgeKey(a, b), 0),
                         [](const auto& l, const auto& r) { return l.first < r.first; });
    if (last - first != 2) return reach_max;  // a boundary or non-manifold edge
    const std::size_t other = first->second == set_up_ ? (first + 1)->second : first->second;
    if (DiscMeetsOtherEdges(set_up_, a, b, x, y, reach_max) ||
        DiscMeetsOtherEdges(other, a, b, x, y, reach_max)) {
      return reach_max;
    }
    return LineDistance(a, b, x, y) * (1 + 0x1p-40);
  }

  static constexpr std::int8_t kUnknown = -1;

  // Both branches of the undecided select after the `forced` ones (which an evaluation with
  // `forced` met): each evaluated with it forced too; one that meets no further undecided select
  // is a combination (into `out`), one that does is branched again. False when a path needs more
  // than kMaxForcedSelects. An evaluation forcing a prefix of choices meets at least as many
  // undecided selects as it forces: up to the last forced one it computes what its parent did.
  bool ForceBranches(const Interval* boxes, BranchChoices forced,
                     std::vector<BranchBand>& out) const {
    if (forced.count == kMaxForcedSelects) return false;
    for (const std::uint32_t branch : {1u, 0u}) {
      const BranchChoices next{forced.choices | (branch << forced.count), forced.count + 1};
      PixelBand band;
      long met = 0;
      {
        const ForcedBranches scope(next);
        band = BandOf(boxes);
        met = t_undecided_selects;
      }
      if (met > next.count) {
        if (!ForceBranches(boxes, next, out)) return false;
      } else {
        out.push_back(BranchBand{next, band});
      }
    }
    return true;
  }

  // Whether the band over `boxes` decides every comparison and holds nothing undefined or NaN.
  bool BandDecides(const std::vector<Interval>& boxes) const {
    const PixelBand band = BandOf(boxes.data());
    return !band.ambiguous && !band.undefined && !band.may_be_nan;
  }

  // Into triangle_boxes_, per varying, a box holding the box InterpolateBands gives any pixel the
  // current triangle shades: its weights are convex, so the interpolated ends lie between the
  // vertices' (to within the double rounding of the weights and sums, far below 2^-44 of the
  // largest magnitude), and the slack is at most the near-edge one at the greatest snap
  // distance. False if some box is not ordinary or not finite.
  bool TriangleBoxes() {
    PrepareBands();
    if (!planes_ordinary_) return false;
    const std::size_t count = modes_.size();
    triangle_boxes_.resize(count);
    const double reach_max = kDiagonal * snap_step_ * (1 + 0x1p-30);
    for (std::size_t k = 0; k < count; ++k) {
      const VaryingPlane& plane = planes_[k];
      if (plane.kind == BoxKind::kFlat) {
        triangle_boxes_[k] = Interval::Bounds(plane.lo[0], plane.hi[0]);
        continue;
      }
      const double lo = std::min({plane.lo[0], plane.lo[1], plane.lo[2]});
      const double hi = std::max({plane.hi[0], plane.hi[1], plane.hi[2]});
      const double largest = std::max(std::abs(lo), std::abs(hi));
      if (!(largest <= 0x1p1000)) return false;
      const double slack = widening_[k] + (edge_gradient_[k] * reach_max + edge_widening_[k]) +
                           largest * (0x1p-49 + 0x1p-44);
      triangle_boxes_[k] = Interval::Bounds(lo - slack, hi + slack);
    }
    return true;
  }

  // How InterpolateBands found a varying's box.
  enum class BoxKind : std::uint8_t {
    kBounds,     // [lo, hi], to be rounded outward to floats
    kFlat,       // the provoking vertex's band as it is
    kUndefined,  // some vertex band is undefined
    kUnbounded,  // some vertex band may be NaN, or the sum overflowed
  };

  // One varying's vertex band ends, for InterpolateBands.
  struct VaryingPlane {
    std::array<double, 3> lo;  // per vertex (kFlat: the provoking vertex's, first)
    std::array<double, 3> hi;
    BoxKind kind;  // kBounds, kFlat, kUndefined or kUnbounded (before the sums overflow)
    bool smooth;   // perspective-correct weights, else screen-space ones
  };

  void PrepareBands() {
    if (band_set_up_ != set_up_) {
      SetUpWidening();
      band_set_up_ = set_up_;
    }
  }

  // The varying bands at the current barycentrics: the exact weights applied to the vertex
  // bands, widened as SetUpWidening says, into lo and hi and kind_ (BoxKind; for kFlat lo and hi
  // are the vertex band's ends). True if every box is kBounds or a kFlat one that is finite and
  // cannot be NaN.
  bool InterpolateBands(double* lo_out, double* hi_out) {
    bool ordinary = planes_ordinary_;
    const std::size_t count = modes_.size();
    const double snap_distance = SnapDistance(centre_x_, centre_y_, centre_edges_);
    for (std::size_t k = 0; k < count; ++k) {
      const VaryingPlane& plane = planes_[k];
      kind_[k] = plane.kind;
      if (plane.kind == BoxKind::kFlat) {
        lo_out[k] = plane.lo[0];
        hi_out[k] = plane.hi[0];
        continue;
      }
      if (plane.kind != BoxKind::kBounds) continue;
      const std::array<double, 3>& w = plane.smooth ? perspective_ : barycentric_;
      const double lo = ((0.0 + w[0] * plane.lo[0]) + w[1] * plane.lo[1]) + w[2] * plane.lo[2];
      const double hi = ((0.0 + w[0] * plane.hi[0]) + w[1] * plane.hi[1]) + w[2] * plane.hi[2];
      const double magnitude = std::abs(lo) + std::abs(hi);
      if (!(magnitude <= std::numeric_limits<double>::max())) {  // overflowed, or NaN
        kind_[k] = BoxKind::kUnbounded;
        ordinary = false;
        continue;
      }
      // The double sums themselves round: a relative 2^-50 covers them.
      const double slack =
          (snap_distance > 0
               ? widening_[k] + (edge_gradient_[k] * snap_distance + edge_widening_[k])
               : widening_[k]) +
          magnitude * 0x1p-50;
      lo_out[k] = lo - slack;
      hi_out[k] = hi + slack;
    }
    return ordinary;
  }

  // Per varying of the current triangle, its vertex bands' ends and what InterpolateBands makes
  // of them, into planes_ (set up with the widening, cached with it).
  void SetUpPlanes() {
    const std::size_t count = modes_.size();
    planes_ordinary_ = true;
    for (std::size_t k = 0; k < count; ++k) {
      VaryingPlane& plane = planes_[k];
      plane.smooth = modes_[k] == Interpolation::kSmooth;
      if (modes_[k] == Interpolation::kFlat) {
        const Interval& band = vertex_bands_[triangle_.provoking * count + k];
        plane.kind = BoxKind::kFlat;
        plane.lo[0] = band.lo();
        plane.hi[0] = band.hi();
        planes_ordinary_ = planes_ordinary_ && !band.may_be_nan() && std::isfinite(band.lo()) &&
                           std::isfinite(band.hi());
        continue;
      }
      bool undefined = false, nan = false;
      for (std::size_t i = 0; i < 3; ++i) {
        const Interval& band = vertex_bands_[triangle_.vertex[i] * count + k];
        undefined = undefined || band.undefined();
        nan = nan || band.may_be_nan();
        plane.lo[i] = band.lo();
        plane.hi[i] = band.hi();
      }
      plane.kind = undefined ? BoxKind::kUndefined : nan ? BoxKind::kUnbounded : BoxKind::kBounds;
      planes_ordinary_ = planes_ordinary_ && plane.kind == BoxKind::kBounds;
    }
  }

  const std::vector<double>& vertex_varyings_;
  const std::vector<Interval>& vertex_bands_;
  bool provoking_first_;
  bool exact_interpolation_;  // DrawState::exact_interpolation
  std::size_t width_;
  double position_error_;  // pixels
  double snap_step_;  // pixels: how far a vertex llvmpipe rasterises may lie from ours, per axis
  std::vector<double> fragment_varyings_;
  std::vector<Interval> fragment_bands_;
  std::vector<double> raw_lo_, raw_hi_;              // ShadeBoxes' boxes before rounding
  std::vector<BoxKind> kind_;                        // per varying, of the last InterpolateBands
  std::vector<Interval> triangle_boxes_;             // per varying, see TriangleBoxes
  std::vector<std::int8_t> decided_;                 // per triangle: TriangleDecided, or kUnknown
  std::vector<VaryingPlane> planes_cache_;           // per slot and varying (SetUpPlanes)
  std::vector<std::uint8_t> planes_ordinary_cache_;  // per slot
  VaryingPlane* planes_ = nullptr;                   // per varying, of the current triangle
  bool planes_ordinary_ = true;  // every plane kBounds, or kFlat finite and not NaN
  // Triangles whose widening SetUpWidening keeps at once (a slot is triangle % this).
  static constexpr std::size_t kWideningCacheSlots = 256;
  std::vector<double> widening_cache_;      // per slot: widening_, edge_widening_, edge_gradient_
  std::vector<std::size_t> widening_tags_;  // per slot: its triangle, or kNoTriangle
  double* widening_ = nullptr;              // per varying, everywhere in the current triangle
  double* edge_widening_ = nullptr;    // per varying, the neighbour's own widening near an edge
  double* edge_gradient_ = nullptr;    // per varying, both gradients (times the reach near an edge)
  std::vector<double> gradient_;       // per varying, the current triangle's
  std::vector<double> draw_gradient_;  // per varying, see SetUpDrawMaxima
  std::vector<double> draw_largest_;   // per varying, see SetUpDrawMaxima
  bool draw_maxima_ready_ = false;
  // Per drawn triangle's edge: its EdgeKey and the triangle, sorted (see SnapDistance).
  std::vector<std::pair<std::uint64_t, std::size_t>> edge_triangles_;
  std::array<double, 3> edge_reach_{};    // per edge: how far it may move, times its length
  double centre_x_ = 0.0;                 // the pixel centre of the last Shade()
  std::array<double, 3> centre_edges_{};  // the edge functions there
  double centre_y_ = 0.0;
  std::array<double, 3> barycentric_{};
  std::array<double, 3> perspective_{};  // PerspectiveWeights of barycentric_
  Triangle triangle_{};
  std::size_t set_up_ = kNoTriangle;
  std::size_t band_set_up_ = kNoTriangle;
};

/// Pixels from (x_first, y_first) to (x_last, y_last) inclusive.
struct PixelRange {
  int x_first, x_last, y_first, y_last;
};

/// The pixels whose samples may fall inside `triangle`, clamped to the image.
PixelRange Reach(const Triangle& triangle, int width, int height) {
  return {FirstPixel(triangle.min_x, width), LastPixel(triangle.max_x, width),
          FirstPixel(triangle.min_y, height), LastPixel(triangle.max_y, height)};
}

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

/// Runs the fragment stage for the pixels a draw's winning triangles shade, and their bands. With
/// the GPU's image (DrawState::actual) a pixel's band is first tried cheaply: the band holds the
/// floats either side of the pixel's value, and of its value at two corners of its varying boxes
/// (each corner is an input the band covers), and where the GPU's colour lies among those the
/// pixel passes without its band being computed. Only pixels whose flags are proven by a band over
/// a box holding theirs are eligible: their triangle's (TriangleDecided), or else their run's of
/// up to kRun pixels, settled by halves (Settle). If no comparison in that band is undecided and
/// nothing in it undefined, the same holds for each pixel's smaller boxes (interval evaluation is
/// inclusion-isotone), so the cleared pixels' ambiguous and undefined flags are exact too.
class PixelShader {
 public:
  PixelShader(FragmentStage& fragments, ReferenceImage& image, const DrawState& state)
      : fragments_(fragments),
        image_(image),
        actual_(state.actual != nullptr && state.actual->size() == image.rgba.size() * 4 &&
                        !image.bands.empty()
                    ? state.actual->data()
                    : nullptr),
        sample_(state.band_sample > 0 ? state.band_sample
                                      : BandSampleFor(image.width, image.height)),
        grid_(state.band_grid) {}

  /// ReferenceImage::band_sample of the draw.
  int sample() const { return sample_; }

  /// Queues `pixel`, shaded by triangle `t`.
  void Add(std::size_t pixel, std::size_t t) {
    jobs_.push_back({pixel, t});
    if (jobs_.size() == kRun) Flush();
  }

  /// Shades the queued pixels.
  void Flush() {
    if (jobs_.empty()) return;
    if (image_.bands.empty()) {
      for (const Job& job : jobs_)
        image_.rgba[job.pixel] = fragments_.Shade(job.triangle, job.pixel);
    } else if (actual_ == nullptr) {
      for (const Job& job : jobs_) {
        if (!OnGrid(job.pixel)) continue;
        image_.rgba[job.pixel] = fragments_.Shade(job.triangle, job.pixel);
        StoreBand(job.pixel);
      }
    } else {
      FlushChecked();
    }
    jobs_.clear();
  }

 private:
  // Pixels whose boxes are joined for the flags; a compromise between the joined band's cost
  // per pixel and how much of the image a straddled decision sends to the full band.
  static constexpr std::size_t kRun = 32;
  // The fewest jobs Settle splits further.
  static constexpr std::size_t kMinRun = 4;
  // The double evaluation's own error, relative: far below a float's 2^-24 (the corner values
  // approximate the exact values the band contains).
  static constexpr double kDoubleSlack = 0x1p-30;

  struct Job {
    std::size_t pixel;
    std::size_t triangle;
  };

  // The run's pixels: values first; a pixel of a triangle whose whole band decides everything
  // (TriangleDecided) is cleared from its value if it can be, without its boxes; the other pixels
  // get their boxes, and those in such triangles go to the corners, the rest to Settle.
  void FlushChecked() {
    const std::size_t count = fragments_.varying_count();
    const std::size_t n = jobs_.size();
    box_lo_.resize(n * count);
    box_hi_.resize(n * count);
    centres_.resize(n * count);
    pending_.clear();
    directions_ready_ = false;
    bool ordinary = true;  // every box of the pending jobs bounded, defined and free of NaN
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t pixel = jobs_[j].pixel;
      const glm::dvec4 value = fragments_.Shade(jobs_[j].triangle, pixel);
      image_.rgba[pixel] = value;
      const bool sampled = Sampled(pixel);
      const bool in_decided = !sampled && fragments_.TriangleDecided();
      if (in_decided && WithinHull(actual_ + pixel * 4, value, value)) {
        MarkCleared(j);
        continue;
      }
      if (sampled) {
        StoreBand(pixel);
        continue;
      }
      const bool boxes_ordinary =
          fragments_.ShadeRawBoxes(box_lo_.data() + j * count, box_hi_.data() + j * count);
      std::copy(fragments_.varyings().begin(), fragments_.varyings().end(),
                centres_.begin() + static_cast<std::ptrdiff_t>(j * count));
      if (in_decided) {
        if (!CornersClear(j, count)) ComputeBand(j);
        continue;
      }
      ordinary = ordinary && boxes_ordinary;
      pending_.push_back(j);
    }
    if (pending_.empty()) return;
    if (ordinary) {
      Settle(0, pending_.size(), count);
    } else {
      for (const std::size_t j : pending_) ComputeBand(j);
    }
  }

  // Pending jobs [first, last) (indices into pending_): if the band of their joined boxes decides
  // every comparison and holds nothing undefined, each one that the cheap check clears is
  // cleared and the others get their bands; if not, each half is settled alike down to kMinRun
  // jobs (a straddled decision, such as the spot cone's edge, is usually a pixel or two of the
  // run), and below that every job gets its band.
  void Settle(std::size_t first, std::size_t last, std::size_t count) {
    joined_lo_.assign(count, INFINITY);
    joined_hi_.assign(count, -INFINITY);
    for (std::size_t p = first; p < last; ++p) {
      const double* lo = box_lo_.data() + pending_[p] * count;
      const double* hi = box_hi_.data() + pending_[p] * count;
      for (std::size_t k = 0; k < count; ++k) {
        joined_lo_[k] = std::min(joined_lo_[k], lo[k]);
        joined_hi_[k] = std::max(joined_hi_[k], hi[k]);
      }
    }
    // Rounding outward is monotone: the joined box rounded is the join of the rounded boxes.
    joined_.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
      joined_[k] = Interval::Bounds(joined_lo_[k], joined_hi_[k]);
    }
    const PixelBand band = fragments_.BandOf(joined_.data());
    if (!band.ambiguous && !band.undefined && !band.may_be_nan) {
      for (std::size_t p = first; p < last; ++p) {
        const std::size_t j = pending_[p];
        const std::size_t pixel = jobs_[j].pixel;
        if (WithinHull(actual_ + pixel * 4, image_.rgba[pixel], image_.rgba[pixel])) {
          MarkCleared(j);
        } else if (!CornersClear(j, count)) {
          ComputeBand(j);
        }
      }
    } else if (last - first > kMinRun) {
      const std::size_t middle = first + (last - first) / 2;
      Settle(first, middle, count);
      Settle(middle, last, count);
    } else {
      for (std::size_t p = first; p < last; ++p) ComputeBand(pending_[p]);
    }
  }

  // Job j's band as the GPU's colour, marked cleared.
  void MarkCleared(std::size_t j) {
    const std::size_t pixel = jobs_[j].pixel;
    const float* gpu = actual_ + pixel * 4;
    PixelBand band;
    for (std::size_t c = 0; c < 4; ++c) band.lo[c] = band.hi[c] = gpu[c];
    band.cleared = true;
    image_.bands[pixel] = band;
  }

  // Job j's full band.
  void ComputeBand(std::size_t j) {
    fragments_.Shade(jobs_[j].triangle, jobs_[j].pixel);
    StoreBand(jobs_[j].pixel);
  }

  // The band of `pixel`, just shaded, into the image, its branch bands (if any) beside it.
  void StoreBand(std::size_t pixel) {
    PixelBand band = fragments_.ShadeBand(branches_);
    if (!branches_.empty()) {
      image_.branch_bands.push_back(branches_);
      band.branches = static_cast<std::uint32_t>(image_.branch_bands.size());
    }
    image_.bands[pixel] = band;
  }

  // Whether `pixel` is shaded at all (DrawState::band_grid).
  bool OnGrid(std::size_t pixel) const {
    if (grid_ <= 1) return true;
    const auto width = static_cast<std::size_t>(image_.width);
    const auto step = static_cast<std::size_t>(grid_);
    return (pixel % width) % step == 0 && (pixel / width) % step == 0;
  }

  // Pixels whose full band is always computed, for the band statistics (every band_sample-th
  // pixel in x and y).
  bool Sampled(std::size_t pixel) const {
    if (sample_ <= 1) return sample_ == 1;
    const auto width = static_cast<std::size_t>(image_.width);
    return (pixel % width) % static_cast<std::size_t>(sample_) == 0 &&
           (pixel / width) % static_cast<std::size_t>(sample_) == 0;
  }

  // For each varying, which end of its box raises the colour (the sum of R, G and B) at job j,
  // against its value: +1 the upper end, -1 the lower, 0 neither.
  void Directions(std::size_t j, std::size_t count) {
    direction_.assign(count, 0);
    const double* centre = centres_.data() + j * count;
    const double* lo = box_lo_.data() + j * count;
    const double* hi = box_hi_.data() + j * count;
    corner_.assign(centre, centre + count);
    const glm::dvec4 value = image_.rgba[jobs_[j].pixel];
    const double level = value.r + value.g + value.b;
    for (std::size_t k = 0; k < count; ++k) {
      if (!(hi[k] > lo[k])) continue;
      corner_[k] = hi[k];
      const glm::dvec4 up = fragments_.ValueAt(corner_.data());
      double rise = (up.r + up.g + up.b) - level;
      if (rise == 0) {
        corner_[k] = lo[k];
        const glm::dvec4 down = fragments_.ValueAt(corner_.data());
        rise = level - (down.r + down.g + down.b);
      }
      corner_[k] = centre[k];
      direction_[k] = rise > 0 ? 1 : rise < 0 ? -1 : 0;
    }
  }

  // Whether every channel of the GPU's colour `gpu` lies in the floats the band must hold given
  // that it holds the exact values approximated by [low, high] (each to kDoubleSlack): the band's
  // ends are floats, so below the exact low end it reaches at least the float under it.
  static bool WithinHull(const float* gpu, const glm::dvec4& low, const glm::dvec4& high) {
    const double* lows = glm::value_ptr(low);  // glm's [] is a switch
    const double* highs = glm::value_ptr(high);
    for (int c = 0; c < 4; ++c) {
      const float g = gpu[c];
      const double l = lows[c];
      const double h = highs[c];
      if (!std::isfinite(g) || !std::isfinite(l) || !std::isfinite(h)) return false;
      const double slack = kDoubleSlack * std::max(std::abs(l), std::abs(h));
      // g >= FloatDown(x) exactly when the float after g exceeds x (no float lies between g and
      // it), and g <= FloatUp(y) when the float before g is below y.
      if (!(FloatAfter(g) > l + slack && -FloatAfter(-g) < h - slack)) return false;
    }
    return true;
  }

  // The smallest float above finite `g` (-0 counts as +0; above the largest float, +inf).
  static double FloatAfter(float g) {
    const auto bits = std::bit_cast<std::int32_t>(g + 0.0f);
    return std::bit_cast<float>(bits >= 0 ? bits + 1 : bits - 1);
  }

  // Whether the GPU's colour at job j (with its boxes set) lies in the floats around its value and
  // two corner values of its boxes; if so, marks it cleared. The corners' directions are kept
  // from pixel to pixel (the colour's slopes change slowly across a draw), and found afresh at a
  // pixel whose corners do not clear it.
  bool CornersClear(std::size_t j, std::size_t count) {
    const std::size_t pixel = jobs_[j].pixel;
    const float* gpu = actual_ + pixel * 4;
    const glm::dvec4 value = image_.rgba[pixel];
    const bool fresh = directions_ready_ || !directions_found_;
    if (fresh && !directions_ready_) FindDirections(j, count);
    bool inside = CornersHold(j, count, gpu, value);
    if (!inside && !fresh) {
      FindDirections(j, count);
      inside = CornersHold(j, count, gpu, value);
    }
    if (inside) MarkCleared(j);
    return inside;
  }

  void FindDirections(std::size_t j, std::size_t count) {
    Directions(j, count);
    directions_ready_ = true;
    directions_found_ = true;
  }

  // Whether the GPU's colour `gpu` at job j, of value `value`, lies in the floats around the value
  // and the corners of its boxes that direction_ gives, the one toward the GPU's colour first.
  bool CornersHold(std::size_t j, std::size_t count, const float* gpu, const glm::dvec4& value) {
    const double* lo = box_lo_.data() + j * count;
    const double* hi = box_hi_.data() + j * count;
    high_.resize(count);
    low_.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
      const bool up = direction_[k] >= 0;
      high_[k] = up ? hi[k] : lo[k];
      low_[k] = up ? lo[k] : hi[k];
    }
    // Often the corner toward the GPU's colour alone holds every channel.
    const bool below = (gpu[0] - value.r) + (gpu[1] - value.g) + (gpu[2] - value.b) < 0;
    const glm::dvec4 first = fragments_.ValueAt(below ? low_.data() : high_.data());
    if (WithinHull(gpu, glm::min(value, first), glm::max(value, first))) return true;
    const glm::dvec4 second = fragments_.ValueAt(below ? high_.data() : low_.data());
    return WithinHull(gpu, glm::min(glm::min(value, first), second),
                      glm::max(glm::max(value, first), second));
  }

  FragmentStage& fragments_;
  ReferenceImage& image_;
  const float* actual_;  // the GPU's image, or null: every band computed
  int sample_;
  int grid_;  // DrawState::band_grid
  std::vector<Job> jobs_;
  std::vector<double> box_lo_, box_hi_;        // the unrounded boxes, kRun x varyings
  std::vector<double> centres_;                // the interpolated varyings, kRun x varyings
  std::vector<double> joined_lo_, joined_hi_;  // the run's boxes joined
  std::vector<std::size_t> pending_;           // the jobs Settle takes
  std::vector<Interval> joined_;               // and rounded
  std::vector<int> direction_;
  bool directions_ready_ = false;  // direction_ was found in the current run
  bool directions_found_ = false;  // direction_ was found in this draw
  std::vector<double> corner_, high_, low_;
  std::vector<BranchBand> branches_;  // StoreBand's, reused
};

/// A draw without the depth test: later triangles overwrite; a pixel is kCovered where the
/// draw's triangles together cover all its samples, kUncertain where they cover some, or where
/// its samples fall in triangles whose flat varyings differ.
void DrawOverwriting(const Mesh& mesh, const std::vector<WindowVertex>& window,
                     bool provoking_first, const FlatValues& flat, PixelShader& shader,
                     ReferenceImage& image) {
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
    for (int y = range.y_first; y <= range.y_last; ++y) {
      const double centre_y = y + kPixelCentre;
      for (int x = range.x_first; x <= range.x_last; ++x) {
        const std::uint8_t mask = SampleMask(triangle, x + kPixelCentre, centre_y, barycentric);
        const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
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
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    const std::uint8_t mask = samples_covered[pixel];
    if (mask == 0) continue;
    const std::size_t t = centre_triangle[pixel];
    if (t != kNoTriangle) shader.Add(pixel, t);
    const bool jump = flat.any() && flat_jump[pixel];
    image.coverage[pixel] =
        mask == kAllSamples && !jump ? Coverage::kCovered : Coverage::kUncertain;
  }
}

/// A draw with the depth test (GL_LESS, depth writes on), as the comment above PixelWorlds says.
void DrawDepthTested(const Mesh& mesh, const std::vector<WindowVertex>& window,
                     bool provoking_first, PixelShader& shader, ReferenceImage& image) {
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
    for (int y = range.y_first; y <= range.y_last; ++y) {
      const double centre_y = y + kPixelCentre;
      for (int x = range.x_first; x <= range.x_last; ++x) {
        const double centre_x = x + kPixelCentre;
        const std::uint8_t mask = SampleMask(triangle, centre_x, centre_y, barycentric);
        if (mask == 0) continue;
        const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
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
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    if (!touched[pixel]) continue;
    const PixelWorlds& p = worlds[pixel];
    if (p.changed == 0) continue;
    const std::size_t t = centre_triangle[pixel];
    if (t != kNoTriangle) shader.Add(pixel, t);
    image.depth[pixel] = p.depth;
    DepthBounds& bounds = image.depth_bounds[pixel];
    bounds.low = *std::min_element(p.low.begin(), p.low.end());
    bounds.high = *std::max_element(p.high.begin(), p.high.end());
    const bool certain = p.tied == 0 && p.changed == kAllSamples && ContinuesOneSurface(p);
    image.coverage[pixel] = certain ? Coverage::kCovered : Coverage::kUncertain;
    if (p.tied != 0) ++image.depth_ties;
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
      if (!(vertex.w > 0)) {
        return Fail(TriangleName(t) +
                    " crosses the camera plane (w <= 0); the reference does not clip it");
      }
      if (!std::isfinite(vertex.x) || !std::isfinite(vertex.y) || !std::isfinite(vertex.z_ndc)) {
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
                  const DrawState& state) {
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
  FragmentStage fragments(model, mesh, stage->window, stage->varyings, stage->bands,
                          state.provoking_first, image.width, image.height,
                          state.exact_interpolation);
  PixelShader shader(fragments, image, state);
  if (state.depth_test) {
    DrawDepthTested(mesh, stage->window, state.provoking_first, shader, image);
  } else {
    const FlatValues flat(mesh, modes, stage->varyings, state.provoking_first);
    DrawOverwriting(mesh, stage->window, state.provoking_first, flat, shader, image);
  }
  shader.Flush();
  image.band_sample = state.actual != nullptr ? shader.sample() : 0;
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
  const std::size_t pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x;
  PixelTrace trace;
  trace.triangle = *covering;
  trace.value = fragments.Shade(*covering, pixel);
  trace.band = fragments.ShadeBand(trace.branches);
  trace.barycentric = fragments.barycentric();
  trace.varyings = fragments.varyings();
  trace.varying_bands = fragments.varying_bands();
  return std::optional<PixelTrace>(std::move(trace));
}

}  // namespace shadecheck::reference
