#include "reference/raster/fragment_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/lanes.h"

namespace shadecheck::reference::raster {

// The helpers used only in this file are defined `inline`, as they were when the class
// body held them, so that the compiler weighs inlining them into their callers as it did
// then (the cheap check's cost depends on it: docs/performance.md measures it).

namespace {

// FragmentStage::LocateAll's arithmetic in lanes: Covers' edge functions and barycentrics,
// PerspectiveWeights and Interpolate, the same templates as Locate's (every pixel is known to be
// covered, so no edge is tested). Flattened and cloned for AVX2 as FragmentLanesKernel is
// (reference/composed_model.cc).
SHADECHECK_LANES_KERNEL void LocateKernel(const Triangle& triangle,
                                          const std::vector<Interpolation>& modes,
                                          const double* vertex_varyings, const int* xs,
                                          const int* ys, std::size_t n,
                                          FragmentStage::Location* out, double* varyings) {
  static_assert(kLanes == 4);
  const std::size_t count = modes.size();
  const double* at[3];
  for (int i = 0; i < 3; ++i) at[i] = vertex_varyings + triangle.vertex[i] * count;
  const double* provoking = vertex_varyings + triangle.provoking * count;
  for (std::size_t first = 0; first < n; first += kLanes) {
    const std::size_t lanes = std::min(kLanes, n - first);
    double x[kLanes], y[kLanes];
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      const std::size_t pixel = first + std::min(lane, lanes - 1);
      x[lane] = static_cast<double>(xs[pixel]) + kPixelCentre;
      y[lane] = static_cast<double>(ys[pixel]) + kPixelCentre;
    }
    const Lanes centre_x(LaneDoubles{x[0], x[1], x[2], x[3]});
    const Lanes centre_y(LaneDoubles{y[0], y[1], y[2], y[3]});
    const std::array<Lanes, 3> e = {triangle.edge[0](centre_x, centre_y),
                                    triangle.edge[1](centre_x, centre_y),
                                    triangle.edge[2](centre_x, centre_y)};
    const std::array<Lanes, 3> barycentric = BarycentricOf(e);
    const std::array<Lanes, 3> perspective = PerspectiveWeights(triangle, barycentric);
    for (std::size_t lane = 0; lane < lanes; ++lane) {
      FragmentStage::Location& location = out[first + lane];
      for (std::size_t i = 0; i < 3; ++i) {
        location.barycentric[i] = barycentric[i][lane];
        location.perspective[i] = perspective[i][lane];
        location.edges[i] = e[i][lane];
      }
      location.centre_x = x[lane];
      location.centre_y = y[lane];
    }
    for (std::size_t k = 0; k < count; ++k) {
      const Lanes value = Interpolated(modes[k], barycentric, perspective,
                                       {at[0][k], at[1][k], at[2][k]}, provoking[k]);
      for (std::size_t lane = 0; lane < lanes; ++lane) {
        varyings[(first + lane) * count + k] = value[lane];
      }
    }
  }
}

}  // namespace

void FragmentStage::LocateAll(std::size_t t, const int* x, const int* y, std::size_t n,
                              Location* out, double* varyings) {
  if (t != set_up_) {
    SetUpTriangle(window_, mesh_.indices[3 * t], mesh_.indices[3 * t + 1], mesh_.indices[3 * t + 2],
                  provoking_first_, triangle_);
    set_up_ = t;
  }
  LocateKernel(triangle_, modes_, vertex_varyings_.data(), x, y, n, out, varyings);
}

PixelBand FragmentStage::ShadeBand(std::vector<BranchBand>& branches) {
  return BandWithBranches(ShadeBoxes().data(), branches);
}

const std::vector<Interval>& FragmentStage::ShadeBoxes() {
  PrepareBands();
  InterpolateBands(raw_lo_.data(), raw_hi_.data());
  const std::size_t count = modes_.size();
  for (std::size_t k = 0; k < count; ++k) {
    switch (kind_[k]) {
      case BoxKind::kBounds:
        fragment_bands_[k] = Interval::Bounds(raw_lo_[k], raw_hi_[k]);
        break;
      case BoxKind::kFlat:
        // The vertex stage's undecided comparisons are not the pixel's (docs/numerics.md).
        fragment_bands_[k] = WithoutUndecided(vertex_bands_[triangle_.provoking * count + k]);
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

bool FragmentStage::ShadeRawBoxes(double* lo, double* hi) {
  PrepareBands();
  return InterpolateBands(lo, hi);
}

bool FragmentStage::TriangleDecided() {
  if (decided_.empty()) decided_.assign(mesh_.indices.size() / 3, kUnknown);
  std::int8_t& decided = decided_[set_up_];
  if (decided == kUnknown) decided = TriangleBoxes() && BandDecides(triangle_boxes_) ? 1 : 0;
  return decided == 1;
}

PixelBand FragmentStage::BandWithBranches(const Interval* boxes,
                                          std::vector<BranchBand>& branches) const {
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

PixelBand FragmentStage::BandOf(const Interval* boxes, SelectLog* log) const {
  const IntervalVec4 band = model_.FragmentBand(boxes, log);
  PixelBand out;
  for (int c = 0; c < 4; ++c) {
    out.lo[static_cast<std::size_t>(c)] = static_cast<float>(band[c].lo());
    out.hi[static_cast<std::size_t>(c)] = static_cast<float>(band[c].hi());
    out.ambiguous = out.ambiguous || band[c].undecided();
    out.undefined = out.undefined || band[c].undefined();
    out.may_be_nan = out.may_be_nan || band[c].may_be_nan();
  }
  return out;
}

// Per varying of triangle `t` (set up into `triangle`): its screen gradient |da/dx| + |da/dy|
// times the perspective's stretch, into `gradient`.
inline void FragmentStage::TriangleGradients(const Triangle& triangle, double* gradient) const {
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
inline double FragmentStage::LargestVertexValue(const Triangle& triangle, std::size_t k) const {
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
inline void FragmentStage::SetUpDrawMaxima() {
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
inline void FragmentStage::SetUpWidening() {
  if (!draw_maxima_ready_) SetUpDrawMaxima();
  const std::size_t count = modes_.size();
  for (int i = 0; i < 3; ++i) {
    const Edge& edge = triangle_.edge[static_cast<std::size_t>(i)];
    // Each end moves by at most snap_step_ per coordinate, so the edge moves by at most
    // (|nx| + |ny|) snap_step_ across itself, n its unit normal: (|dx| + |dy|) / length.
    edge_reach_[static_cast<std::size_t>(i)] = (std::abs(edge.dx) + std::abs(edge.dy)) * snap_step_;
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
inline void FragmentStage::SetUpEdgeTriangles() {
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
inline std::uint64_t FragmentStage::EdgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// The distance from (x, y) to the line through window vertices `a` and `b`, in pixels.
inline double FragmentStage::LineDistance(std::uint32_t a, std::uint32_t b, double x,
                                          double y) const {
  const WindowVertex& p = window_[a];
  const WindowVertex& q = window_[b];
  const double dx = q.x - p.x;
  const double dy = q.y - p.y;
  return std::abs(dx * (y - p.y) - dy * (x - p.x)) / std::hypot(dx, dy);
}

// Whether the disc of radius `radius` around (x, y) meets triangle `t`'s edge lines other than
// the one between `a` and `b`, or holds one of its vertices.
inline bool FragmentStage::DiscMeetsOtherEdges(std::size_t t, std::uint32_t a, std::uint32_t b,
                                               double x, double y, double radius) const {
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
inline double FragmentStage::SnapDistance(double x, double y, const std::array<double, 3>& edges) {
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

// Both branches of the undecided select after the `forced` ones (which an evaluation with
// `forced` met): each evaluated with it forced too; one that meets no further undecided select
// is a combination (into `out`), one that does is branched again. False when a path needs more
// than kMaxForcedSelects. An evaluation forcing a prefix of choices meets at least as many
// undecided selects as it forces: up to the last forced one it computes what its parent did.
inline bool FragmentStage::ForceBranches(const Interval* boxes, BranchChoices forced,
                                         std::vector<BranchBand>& out) const {
  if (forced.count == kMaxForcedSelects) return false;
  for (const std::uint32_t branch : {1u, 0u}) {
    const BranchChoices next{forced.choices | (branch << forced.count), forced.count + 1};
    SelectLog log(next);
    const PixelBand band = BandOf(boxes, &log);
    if (log.met() > next.count) {
      if (!ForceBranches(boxes, next, out)) return false;
    } else {
      out.push_back(BranchBand{next, band});
    }
  }
  return true;
}

// Whether the band over `boxes` decides every comparison and holds nothing undefined or NaN.
inline bool FragmentStage::BandDecides(const std::vector<Interval>& boxes) const {
  const PixelBand band = BandOf(boxes.data());
  return !band.ambiguous && !band.undefined && !band.may_be_nan;
}

// Into triangle_boxes_, per varying, a box holding the box InterpolateBands gives any pixel the
// current triangle shades: its weights are convex, so the interpolated ends lie between the
// vertices' (to within the double rounding of the weights and sums, far below 2^-44 of the
// largest magnitude), and the slack is at most the near-edge one at the greatest snap
// distance. False if some box is not ordinary or not finite.
inline bool FragmentStage::TriangleBoxes() {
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

inline void FragmentStage::PrepareBands() {
  if (band_set_up_ != set_up_) {
    SetUpWidening();
    band_set_up_ = set_up_;
  }
}

// The varying bands at the current barycentrics: the exact weights applied to the vertex
// bands, widened as SetUpWidening says, into lo and hi and kind_ (BoxKind; for kFlat lo and hi
// are the vertex band's ends). True if every box is kBounds or a kFlat one that is finite and
// cannot be NaN.
inline bool FragmentStage::InterpolateBands(double* lo_out, double* hi_out) {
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
        (snap_distance > 0 ? widening_[k] + (edge_gradient_[k] * snap_distance + edge_widening_[k])
                           : widening_[k]) +
        magnitude * 0x1p-50;
    lo_out[k] = lo - slack;
    hi_out[k] = hi + slack;
  }
  return ordinary;
}

// Per varying of the current triangle, its vertex bands' ends and what InterpolateBands makes
// of them, into planes_ (set up with the widening, cached with it).
inline void FragmentStage::SetUpPlanes() {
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

}  // namespace shadecheck::reference::raster
