// Internal to the rasteriser (reference/rasterizer.cc): the fragment stage at the pixel centres a
// draw's winning triangles cover, its value in double and its band, and the widening of the
// interpolated varying bands for llvmpipe's vertex position error, interpolation error and
// snapping (where a neighbouring triangle's plane may shade a pixel).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh.h"
#include "reference/image.h"
#include "reference/interval.h"
#include "reference/model.h"
#include "reference/raster/triangle_setup.h"

namespace shadecheck::reference::raster {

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
        position_error_(kWindowPositionUlps * 0x1p-24 * std::max(width, height)),
        snap_step_(kSnapPixels + position_error_),
        fragment_varyings_(modes_.size()),
        fragment_bands_(modes_.size()),
        raw_lo_(modes_.size()),
        raw_hi_(modes_.size()),
        kind_(modes_.size()),
        gradient_(modes_.size()) {}

  /// The colour triangle `t` shades at the centre of pixel (x, y), which it covers.
  glm::dvec4 Shade(std::size_t t, int x, int y) {
    Locate(t, x, y);
    return ShadeLocated();
  }

  /// Shade without the value: the triangle, barycentrics and weights of pixel (x, y) that
  /// ShadeBand, ShadeBoxes and ShadeRawBoxes read (varyings() is left as it was).
  void Locate(std::size_t t, int x, int y) {
    if (t != set_up_) {
      SetUpTriangle(window_, mesh_.indices[3 * t], mesh_.indices[3 * t + 1],
                    mesh_.indices[3 * t + 2], provoking_first_, triangle_);
      set_up_ = t;
    }
    centre_x_ = static_cast<double>(x) + kPixelCentre;
    centre_y_ = static_cast<double>(y) + kPixelCentre;
    Covers(triangle_, centre_x_, centre_y_, barycentric_, centre_edges_);
    perspective_ = PerspectiveWeights(triangle_, barycentric_);
  }

  /// Where a pixel centre lies in the current triangle: what Locate keeps of it.
  struct Location {
    std::array<double, 3> barycentric;
    std::array<double, 3> perspective;  // PerspectiveWeights of barycentric
    std::array<double, 3> edges;        // the edge functions there
    double centre_x;
    double centre_y;
  };

  /// Sets triangle `t` up (if it is not the current one) and puts where the centres of the `n`
  /// pixels (x[i], y[i]) it covers lie in it into `out[i]` (what Locate finds, for Use), and
  /// their interpolated varyings into `varyings + i * varying_count()`: Locate's and
  /// ShadeLocated's doubles, reference/lanes.h's kLanes pixels per pass.
  void LocateAll(std::size_t t, const int* x, const int* y, std::size_t n, Location* out,
                 double* varyings);

  /// Makes `location`, which LocateAll found in the current triangle, the current pixel, as
  /// Locate would.
  void Use(const Location& location) {
    barycentric_ = location.barycentric;
    perspective_ = location.perspective;
    centre_edges_ = location.edges;
    centre_x_ = location.centre_x;
    centre_y_ = location.centre_y;
  }

  /// The colour at the current pixel (of the last Locate or Use).
  glm::dvec4 ShadeLocated() {
    Interpolate(triangle_, barycentric_, perspective_, modes_, vertex_varyings_,
                fragment_varyings_.data());
    return model_.Fragment(fragment_varyings_.data());
  }

  /// The Region bits at interpolated varyings `varyings`.
  std::uint8_t RegionsAt(const double* varyings) const { return model_.Regions(varyings); }

  /// ValueAt of `count` points, point i at `varyings + i * varying_count()`, into `out`
  /// (ShaderModel::FragmentLanes: the same doubles, several pixels per pass).
  void ValuesAt(const double* varyings, std::size_t count, glm::dvec4* out) const {
    model_.FragmentLanes(varyings, modes_.size(), count, out);
  }

  /// Scalar varying components per fragment.
  std::size_t varying_count() const { return modes_.size(); }

  /// The screen-space barycentrics of the last Shade().
  const std::array<double, 3>& barycentric() const { return barycentric_; }
  /// The interpolated varyings of the last Shade().
  const std::vector<double>& varyings() const { return fragment_varyings_; }
  /// The interpolated varying bands of the last ShadeBand().
  const std::vector<Interval>& varying_bands() const { return fragment_bands_; }

  /// The band of the pixel Shade(t, x, y) just shaded (same triangle, same barycentrics); at an
  /// ambiguous pixel its branch combinations' bands go to `branches` (BandWithBranches).
  PixelBand ShadeBand(std::vector<BranchBand>& branches);

  /// The varying bands of the pixel Shade(t, x, y) just shaded (its inputs' boxes).
  const std::vector<Interval>& ShadeBoxes();

  /// The boxes of ShadeBoxes before their ends are rounded outward to floats (so inside them),
  /// into `lo` and `hi` (varying_count() each); false, leaving them unspecified, if some box is
  /// undefined, may be NaN or is unbounded.
  bool ShadeRawBoxes(double* lo, double* hi);

  /// The fragment stage's value at varyings `varyings` (any point of some pixel's boxes).
  glm::dvec4 ValueAt(const double* varyings) const { return model_.Fragment(varyings); }

  /// Whether the band over every box a pixel of the triangle of the last Shade() may get decides
  /// every comparison and holds nothing undefined or NaN: then so does each of its pixels' bands
  /// (their boxes lie inside). Computed once per triangle and draw.
  bool TriangleDecided();

  /// The fragment stage's band over the varying boxes `boxes`, with its flags. Where it is
  /// ambiguous, the stage is evaluated again per combination of branches of its undecided selects
  /// (SelectLog, depth first in order of appearance, if_true first), their bands go to
  /// `branches` (cleared first) and the result is their hull with their flags, the GPU's colour
  /// to lie in one of them. More than kMaxForcedSelects undecided selects on some path: the hull
  /// of both branches at each, PixelBand::hulled, `branches` empty. Anything else: BandOf.
  PixelBand BandWithBranches(const Interval* boxes, std::vector<BranchBand>& branches) const;

  /// The fragment stage's band over the varying boxes `boxes`, with its flags (ambiguous: some
  /// channel is undecided); its undecided selects counted and forced by `log`, if not null.
  PixelBand BandOf(const Interval* boxes, SelectLog* log = nullptr) const;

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

  // The helpers below are described where fragment_stage.cc defines them.
  void TriangleGradients(const Triangle& triangle, double* gradient) const;
  double LargestVertexValue(const Triangle& triangle, std::size_t k) const;
  void SetUpDrawMaxima();
  void SetUpWidening();
  void SetUpEdgeTriangles();
  static std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b);
  double LineDistance(std::uint32_t a, std::uint32_t b, double x, double y) const;
  bool DiscMeetsOtherEdges(std::size_t t, std::uint32_t a, std::uint32_t b, double x, double y,
                           double radius) const;
  double SnapDistance(double x, double y, const std::array<double, 3>& edges);

  static constexpr std::int8_t kUnknown = -1;

  bool ForceBranches(const Interval* boxes, BranchChoices forced,
                     std::vector<BranchBand>& out) const;
  bool BandDecides(const std::vector<Interval>& boxes) const;
  bool TriangleBoxes();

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

  void PrepareBands();
  bool InterpolateBands(double* lo_out, double* hi_out);
  void SetUpPlanes();

  const std::vector<double>& vertex_varyings_;
  const std::vector<Interval>& vertex_bands_;
  bool provoking_first_;
  bool exact_interpolation_;  // DrawQuery::exact_interpolation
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

}  // namespace shadecheck::reference::raster
