#include "reference/rasterizer.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::reference {
namespace {

constexpr int kSize = 8;  // image width and height in the tests, pixels
const glm::dvec4 kClearColor(0.0, 0.0, 0.0, 0.0);

// Writes the vertex colour's r (smooth), g (noperspective) and b (flat) as varyings, passes the
// position through as the clip position, and shades a fragment (r, g, b, 1). Counts its calls.
class TestModel final : public ShaderModel {
 public:
  std::string_view name() const override { return "test"; }
  const std::vector<Interpolation>& varyings() const override { return varyings_; }
  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    ++vertex_calls;
    for (int i = 0; i < 3; ++i) varyings_out[i] = in.color[i];
    return glm::dvec4(in.position);
  }
  glm::dvec4 Fragment(const double* varyings) const override {
    ++fragment_calls;
    return {varyings[0], varyings[1], varyings[2], 1.0};
  }
  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    for (int i = 0; i < 3; ++i) varyings_out[i] = Interval::Exact(in.color[i]);
  }
  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* /*log*/) const override {
    return {varyings[0], varyings[1], varyings[2], Interval(1)};
  }

  mutable int vertex_calls = 0;
  mutable int fragment_calls = 0;

 private:
  std::vector<Interpolation> varyings_ = {Interpolation::kSmooth, Interpolation::kNoPerspective,
                                          Interpolation::kFlat};
};

// A vertex landing on window point (x, y) of a kSize x kSize image with clip w `w` and
// normalised depth `z_ndc`: clip x = (2x/kSize - 1)·w. The test values are exact in float.
Vertex AtWindow(double x, double y, double w = 1.0, glm::vec4 color = glm::vec4(0.0f),
                double z_ndc = 0.0) {
  const double x_ndc = 2.0 * x / kSize - 1.0;
  const double y_ndc = 2.0 * y / kSize - 1.0;
  return Vertex{glm::vec4(glm::dvec4(x_ndc * w, y_ndc * w, z_ndc * w, w)), glm::vec3(0.0f), color};
}

// A mesh drawing `vertices` as consecutive triangles.
Mesh Triangles(std::vector<Vertex> vertices) {
  Mesh mesh;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    mesh.indices.push_back(static_cast<std::uint32_t>(i));
  }
  mesh.vertices = std::move(vertices);
  return mesh;
}

// The window quad (0,0)-(kSize,kSize) as two triangles sharing the diagonal, in one colour.
Mesh FullQuad(glm::vec4 color) {
  Mesh mesh;
  mesh.vertices = {AtWindow(0, 0, 1, color), AtWindow(kSize, 0, 1, color),
                   AtWindow(kSize, kSize, 1, color), AtWindow(0, kSize, 1, color)};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

// The window quad (0,0)-(kSize,kSize) at normalised depth `z_ndc`, in one colour.
Mesh DepthQuad(glm::vec4 color, double z_ndc) {
  Mesh mesh = FullQuad(color);
  for (Vertex& vertex : mesh.vertices) vertex.position.z = static_cast<float>(z_ndc);
  return mesh;
}

// The triangle (0,0), (kSize,0), (0,kSize) at normalised depth `z_ndc`: its hypotenuse passes
// through the centres of the pixels with x + y = 7, which it does not cover.
Mesh DepthTriangle(glm::vec4 color, double z_ndc) {
  return Triangles({AtWindow(0, 0, 1, color, z_ndc), AtWindow(kSize, 0, 1, color, z_ndc),
                    AtWindow(0, kSize, 1, color, z_ndc)});
}

constexpr DrawState kDepthTested{/*depth_test=*/true, /*provoking_first=*/false};

// The coverage as a picture, top row first: '#' covered, '?' uncertain, '.' empty.
std::string Picture(const ReferenceImage& image) {
  std::string out;
  for (int y = image.height - 1; y >= 0; --y) {
    for (int x = 0; x < image.width; ++x) {
      switch (image.coverage[static_cast<std::size_t>(y * image.width + x)]) {
        case Coverage::kEmpty:
          out += '.';
          break;
        case Coverage::kCovered:
          out += '#';
          break;
        case Coverage::kUncertain:
          out += '?';
          break;
      }
    }
    out += '\n';
  }
  return out;
}

std::size_t At(int x, int y) { return static_cast<std::size_t>(y * kSize + x); }

TEST(RasterizerTest, ClearedImageIsTheClearColourAndEmpty) {
  const glm::dvec4 clear(0.25, 0.5, 0.75, 1.0);
  const ReferenceImage image = ClearedImage(3, 2, clear);
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.rgba, std::vector<glm::dvec4>(6, clear));
  EXPECT_EQ(image.coverage, std::vector<Coverage>(6, Coverage::kEmpty));
}

TEST(RasterizerTest, ClearedImageHasNoDepthBufferUnlessAsked) {
  const ReferenceImage image = ClearedImage(3, 2, kClearColor);
  EXPECT_TRUE(image.depth.empty());
  EXPECT_TRUE(image.depth_bounds.empty());
}

TEST(RasterizerTest, ClearedImageWithAClearDepthHoldsItEverywhere) {
  const ReferenceImage image = ClearedImage(3, 2, kClearColor, 0.5);
  EXPECT_EQ(image.depth, std::vector<double>(6, 0.5));
  EXPECT_EQ(image.depth_bounds, std::vector<DepthBounds>(6, DepthBounds{0.5, 0.5}));
  EXPECT_EQ(image.depth_ties, 0);
}

TEST(RasterizerTest, ClearDepthIsClampedToTheDepthRange) {
  EXPECT_EQ(ClearedImage(1, 1, kClearColor, 2.0).depth, std::vector<double>(1, 1.0));
  EXPECT_EQ(ClearedImage(1, 1, kClearColor, -1.0).depth, std::vector<double>(1, 0.0));
}

TEST(RasterizerTest, RightTriangleCoversExactlyThePixelCentresInside) {
  // Legs at x = 1.25 and y = 1.25, hypotenuse x + y = 7.5: centres (x+0.5, y+0.5) inside are
  // x >= 1, y >= 1, x + y <= 6, each at least 0.25 px from an edge, so all certain.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(
      model, Triangles({AtWindow(1.25, 1.25), AtWindow(6.25, 1.25), AtWindow(1.25, 6.25)}), image));
  EXPECT_EQ(Picture(image),
            "........\n"
            "........\n"
            ".#......\n"
            ".##.....\n"
            ".###....\n"
            ".####...\n"
            ".#####..\n"
            "........\n");
}

TEST(RasterizerTest, ClockwiseTriangleIsDrawnToo) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(
      model, Triangles({AtWindow(1.25, 1.25), AtWindow(1.25, 6.25), AtWindow(6.25, 1.25)}), image));
  EXPECT_EQ(Picture(image),
            "........\n"
            "........\n"
            ".#......\n"
            ".##.....\n"
            ".###....\n"
            ".####...\n"
            ".#####..\n"
            "........\n");
}

TEST(RasterizerTest, PixelCentreExactlyOnAnEdgeIsUncertain) {
  // Hypotenuse x + y = 8 passes through the centres of the pixels with x + y = 7.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(
      Draw(model, Triangles({AtWindow(0, 0), AtWindow(kSize, 0), AtWindow(0, kSize)}), image));
  EXPECT_EQ(Picture(image),
            "?.......\n"
            "#?......\n"
            "##?.....\n"
            "###?....\n"
            "####?...\n"
            "#####?..\n"
            "######?.\n"
            "#######?\n");
}

TEST(RasterizerTest, PixelCentreWithinTheMarginOfAnEdgeIsUncertain) {
  // Left edge at x = 3.5 + 1/256: pixel 3's centre is outside by half the margin, its right
  // samples inside; pixel 4's samples are all inside; pixel 2's all outside.
  constexpr double kEdgeX = 3.5 + 1.0 / 256.0;
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(
      Draw(model, Triangles({AtWindow(kEdgeX, 0), AtWindow(16, 0), AtWindow(kEdgeX, 16)}), image));
  EXPECT_EQ(image.coverage[At(2, 1)], Coverage::kEmpty);
  EXPECT_EQ(image.coverage[At(3, 1)], Coverage::kUncertain);
  EXPECT_EQ(image.coverage[At(4, 1)], Coverage::kCovered);
}

TEST(RasterizerTest, UncertainPixelWithUncoveredCentreKeepsItsColour) {
  constexpr double kEdgeX = 3.5 + 1.0 / 256.0;  // as above: pixel 3's centre is just outside
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(
      Draw(model,
           Triangles({AtWindow(kEdgeX, 0, 1, glm::vec4(1.0f)), AtWindow(16, 0, 1, glm::vec4(1.0f)),
                      AtWindow(kEdgeX, 16, 1, glm::vec4(1.0f))}),
           image));
  EXPECT_EQ(image.rgba[At(3, 1)], kClearColor);
}

TEST(RasterizerTest, InteriorEdgeSharedByTwoTrianglesIsCovered) {
  // The diagonal runs through the centres of pixels (i, i); together the triangles cover them.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, FullQuad(glm::vec4(0.5f)), image));
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kCovered));
}

TEST(RasterizerTest, LaterTriangleWinsWhereTwoCoverTheCentre) {
  const glm::vec4 first(0.25f);
  const glm::vec4 second(0.75f);
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model,
                   Triangles({AtWindow(0, 0, 1, first), AtWindow(kSize, 0, 1, first),
                              AtWindow(0, kSize, 1, first), AtWindow(0, 0, 1, second),
                              AtWindow(kSize, 0, 1, second), AtWindow(0, kSize, 1, second)}),
                   image));
  EXPECT_DOUBLE_EQ(image.rgba[At(1, 1)].r, 0.75);
  EXPECT_DOUBLE_EQ(image.rgba[At(1, 1)].g, 0.75);
  EXPECT_DOUBLE_EQ(image.rgba[At(1, 1)].b, 0.75);
}

TEST(RasterizerTest, CentreOnASharedEdgeBelongsToTheTriangleWithTheTopOrLeftEdge) {
  // The diagonal (0,0)-(8,8) is a left edge of the lower-right triangle (interior to its right)
  // and a right edge of the upper-left one, so centre (3.5, 3.5) takes the first's colour
  // although the second is drawn later.
  Mesh mesh = FullQuad(glm::vec4(0.25f));
  mesh.vertices.push_back(AtWindow(0, 0, 1, glm::vec4(0.75f)));
  mesh.vertices.push_back(AtWindow(kSize, kSize, 1, glm::vec4(0.75f)));
  mesh.vertices.push_back(AtWindow(0, kSize, 1, glm::vec4(0.75f)));
  mesh.indices = {0, 1, 2, 4, 5, 6};
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, mesh, image));
  EXPECT_DOUBLE_EQ(image.rgba[At(3, 3)].r, 0.25);
}

TEST(RasterizerTest, LaterDrawOverwritesAndLeavesItsSilhouetteUncertain) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, FullQuad(glm::vec4(0.25f)), image));
  ASSERT_TRUE(
      Draw(model,
           Triangles({AtWindow(0, 0, 1, glm::vec4(0.75f)), AtWindow(kSize, 0, 1, glm::vec4(0.75f)),
                      AtWindow(0, kSize, 1, glm::vec4(0.75f))}),
           image));
  EXPECT_EQ(image.coverage[At(1, 1)], Coverage::kCovered);
  EXPECT_DOUBLE_EQ(image.rgba[At(1, 1)].r, 0.75);
  EXPECT_EQ(image.coverage[At(3, 4)], Coverage::kUncertain);  // centre on the new hypotenuse
  EXPECT_EQ(image.coverage[At(6, 6)], Coverage::kCovered);
  EXPECT_DOUBLE_EQ(image.rgba[At(6, 6)].r, 0.25);
}

// The triangle for the interpolation tests: window (0,0), (8,0), (0,8) with clip w 1, 4, 1. At
// pixel (3,1), centre (3.5, 1.5), the screen barycentrics are b1 = 3.5/8 = 7/16,
// b2 = 1.5/8 = 3/16, b0 = 1 - 10/16 = 6/16.
Mesh InterpolationTriangle() {
  return Triangles({AtWindow(0, 0, 1, glm::vec4(0.0f, 0.0f, 0.25f, 1.0f)),
                    AtWindow(kSize, 0, 4, glm::vec4(1.0f, 1.0f, 0.5f, 1.0f)),
                    AtWindow(0, kSize, 1, glm::vec4(0.0f, 0.0f, 0.75f, 1.0f))});
}

TEST(RasterizerTest, SmoothVaryingIsPerspectiveCorrect) {
  // r = 0, 1, 0: (b1/w1) / (b0/w0 + b1/w1 + b2/w2) = (7/64) / (24/64 + 7/64 + 12/64) = 7/43.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, InterpolationTriangle(), image));
  EXPECT_DOUBLE_EQ(image.rgba[At(3, 1)].r, 7.0 / 43.0);
}

TEST(RasterizerTest, NoPerspectiveVaryingIsScreenLinear) {
  // g = 0, 1, 0: b1 = 7/16, whatever the w.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, InterpolationTriangle(), image));
  EXPECT_DOUBLE_EQ(image.rgba[At(3, 1)].g, 7.0 / 16.0);
}

// The window quad as two triangles sharing the near-diagonal from (0, 1/1024) to (8, 8): r rises
// from 0 to 1 toward (8, 0) in the lower-right one (|dr/dx| + |dr/dy| about 1/4) and is 0 in the
// upper-left one.
Mesh CreasedQuad() {
  Mesh mesh;
  mesh.vertices = {AtWindow(0, 1.0 / 1024),
                   AtWindow(kSize, 0, 1, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)), AtWindow(kSize, kSize),
                   AtWindow(0, kSize)};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

TEST(RasterizerTest, SnappingWidensTheBandOnlyNearAnEdgeByTheDistanceToIt) {
  // Pixel (3, 3)'s centre lies 4.5 / 1024 / |(8, 8 - 1/1024)| = 3.9e-4 px below the shared edge,
  // within llvmpipe's snap reach: the upper triangle may shade it, its plane agreeing with ours
  // on the edge, so the band holds both extrapolated over that distance: (1/4 + 1/4) times it
  // each side (not times the whole reach, 2.8e-3 px). Pixel (6, 1), 1 px and more from every
  // edge, keeps the float-position and interpolation error alone (under 1e-5).
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, CreasedQuad(), image, DrawState{.bands = true}));
  const double distance = 4.5 / 1024 / std::hypot(8.0, 8.0 - 1.0 / 1024);
  const PixelBand& edge = image.bands[At(3, 3)];
  const PixelBand& inside = image.bands[At(6, 1)];
  EXPECT_GE(edge.hi[0] - edge.lo[0], 0.99 * 2 * 0.5 * distance);
  EXPECT_LE(edge.hi[0] - edge.lo[0], 1.01 * 2 * 0.5 * distance + 1e-5);
  EXPECT_LT(inside.hi[0] - inside.lo[0], 1e-5);
  EXPECT_LE(inside.lo[0], image.rgba[At(6, 1)].r);
  EXPECT_GE(inside.hi[0], image.rgba[At(6, 1)].r);
}

TEST(RasterizerTest, ExactInterpolationLeavesTheVaryingsAsTheirVertexBandsGive) {
  // A diagnostic: without interpolation and position error, r at (6, 1) is known to the double
  // sums' rounding, within the floats either side of it.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  DrawQuery query;
  query.exact_interpolation = true;
  ASSERT_TRUE(Draw(model, CreasedQuad(), image, DrawState{.bands = true}, query));
  const PixelBand& inside = image.bands[At(6, 1)];
  EXPECT_LE(inside.lo[0], image.rgba[At(6, 1)].r);
  EXPECT_GE(inside.hi[0], image.rgba[At(6, 1)].r);
  EXPECT_LE(inside.hi[0] - inside.lo[0], 2 * 0x1p-24);
}

TEST(RasterizerTest, TheTraceCarriesTheArithmeticsBandInsideTheBand) {
  // `explain`'s "of which the arithmetic alone": the draw's exact-interpolation band at the pixel.
  TestModel model;
  auto trace = TracePixel(model, CreasedQuad(), kSize, kSize, DrawState{}, 6, 1);
  ASSERT_TRUE(trace);
  ASSERT_TRUE(*trace);
  const PixelTrace& t = **trace;
  const PixelBand& arithmetic = t.arithmetic_band;
  EXPECT_LE(arithmetic.lo[0], t.value.r);
  EXPECT_GE(arithmetic.hi[0], t.value.r);
  EXPECT_LE(arithmetic.hi[0] - arithmetic.lo[0], 2 * 0x1p-24);
  EXPECT_GE(arithmetic.lo[0], t.band.lo[0]);
  EXPECT_LE(arithmetic.hi[0], t.band.hi[0]);
  EXPECT_GT(t.band.hi[0] - t.band.lo[0], arithmetic.hi[0] - arithmetic.lo[0]);
}

TEST(RasterizerTest, FlatVaryingTakesTheLastVertexOfTheTriangle) {
  // Clockwise on screen, so the rasteriser reorders it; the provoking vertex is still the third
  // in index order, whose b is 0.75.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model,
                   Triangles({AtWindow(0, 0, 1, glm::vec4(0.0f, 0.0f, 0.25f, 1.0f)),
                              AtWindow(0, kSize, 1, glm::vec4(0.0f, 0.0f, 0.5f, 1.0f)),
                              AtWindow(kSize, 0, 4, glm::vec4(0.0f, 0.0f, 0.75f, 1.0f))}),
                   image));
  EXPECT_EQ(image.rgba[At(3, 1)].b, 0.75);
}

// Vertices 0, 1, 2 at window (0,0), (8,0), (0,8) with flat b = 0.25, 0.5, 0.75, drawn in index
// order 2, 1, 0: clockwise, so the rasteriser reorders it; the first vertex in index order is
// mesh vertex 2 and the last is mesh vertex 0, neither of which is first or last by vertex
// number, position or the counter-clockwise order.
Mesh ReversedTriangle() {
  Mesh mesh = Triangles({AtWindow(0, 0, 1, glm::vec4(0.0f, 0.0f, 0.25f, 1.0f)),
                         AtWindow(kSize, 0, 1, glm::vec4(0.0f, 0.0f, 0.5f, 1.0f)),
                         AtWindow(0, kSize, 1, glm::vec4(0.0f, 0.0f, 0.75f, 1.0f))});
  mesh.indices = {2, 1, 0};
  return mesh;
}

TEST(RasterizerTest, ProvokingVertexLastByDefault) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, ReversedTriangle(), image));
  EXPECT_EQ(image.rgba[At(3, 1)].b, 0.25);
}

TEST(RasterizerTest, ProvokingVertexFirstWhenAsked) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, ReversedTriangle(), image,
                   DrawState{/*depth_test=*/false, /*provoking_first=*/true}));
  EXPECT_EQ(image.rgba[At(3, 1)].b, 0.75);
}

// A pixel mask: the pixels on it are drawn exactly as without it (colour, band, coverage, depth),
// the fragment stage runs for them alone, and every other pixel is excluded, covered or not.
TEST(RasterizerTest, APixelMaskDrawsItsPixelsAsTheWholeDrawAndExcludesTheRest) {
  // Half the window: the triangle (0,0), (8,0), (0,8) in three colours, over a depth quad.
  const Mesh triangle = Triangles({AtWindow(0, 0, 1, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f), -0.5),
                                   AtWindow(kSize, 0, 1, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f), -0.5),
                                   AtWindow(0, kSize, 1, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f), -0.5)});
  std::vector<std::uint8_t> mask(kSize * kSize, 0);
  for (const std::size_t pixel : {At(0, 0), At(3, 1), At(6, 0), At(2, 4), At(7, 7), At(5, 5)}) {
    mask[pixel] = 1;
  }
  for (const bool depth_test : {false, true}) {
    SCOPED_TRACE(depth_test ? "depth-tested" : "overwriting");
    TestModel whole_model;
    TestModel masked_model;
    ReferenceImage whole =
        ClearedImage(kSize, kSize, kClearColor, depth_test ? std::optional(1.0) : std::nullopt);
    ReferenceImage masked = whole;
    const DrawState state{.depth_test = depth_test, .bands = true};
    ASSERT_TRUE(Draw(whole_model, triangle, whole, state));
    DrawQuery on_mask;
    on_mask.mask = &mask;
    ASSERT_TRUE(Draw(masked_model, triangle, masked, state, on_mask));
    int covered_on_mask = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
      if (mask[i] == 0) {
        EXPECT_EQ(masked.coverage[i], Coverage::kUncertain) << i;
        continue;
      }
      EXPECT_EQ(masked.coverage[i], whole.coverage[i]) << i;
      EXPECT_EQ(masked.rgba[i], whole.rgba[i]) << i;
      EXPECT_EQ(masked.bands[i].lo, whole.bands[i].lo) << i;
      EXPECT_EQ(masked.bands[i].hi, whole.bands[i].hi) << i;
      if (depth_test) {
        EXPECT_EQ(masked.depth[i], whole.depth[i]) << i;
      }
      if (whole.coverage[i] != Coverage::kEmpty) ++covered_on_mask;
    }
    // (7, 7) and (5, 5) lie beyond the hypotenuse; the other four are inside it.
    EXPECT_EQ(covered_on_mask, 4);
    EXPECT_EQ(masked_model.fragment_calls, 4);
    EXPECT_GT(whole_model.fragment_calls, 20);
  }
}

TEST(RasterizerTest, APixelMaskOfAnotherSizeFails) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  const std::vector<std::uint8_t> mask(kSize * kSize - 1, 1);
  DrawQuery on_mask;
  on_mask.mask = &mask;
  const Result<void> drawn =
      Draw(model, FullQuad(glm::vec4(0.0f)), image, DrawState{.bands = true}, on_mask);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message, "the pixel mask holds 63 pixels, the image 64");
}

TEST(RasterizerTest, FragmentsOutsideTheDepthRangeAreDiscarded) {
  // z_ndc = -2, 2, -2 at window (0,0), (8,0), (0,8): z_ndc = -2 + x/2 is in [-1, 1] for
  // x in [2, 6], so on row 0 the pixels 2..5 are covered and 1 and 6 are clipped.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model,
                   Triangles({AtWindow(0, 0, 1, glm::vec4(0.0f), -2.0),
                              AtWindow(kSize, 0, 1, glm::vec4(0.0f), 2.0),
                              AtWindow(0, kSize, 1, glm::vec4(0.0f), -2.0)}),
                   image));
  EXPECT_EQ(image.coverage[At(1, 0)], Coverage::kEmpty);
  EXPECT_EQ(image.coverage[At(2, 0)], Coverage::kCovered);
  EXPECT_EQ(image.coverage[At(5, 0)], Coverage::kCovered);
  EXPECT_EQ(image.coverage[At(6, 0)], Coverage::kEmpty);
}

TEST(RasterizerTest, DepthClipIsInClipSpaceWhateverTheW) {
  // As above with every clip coordinate scaled by w = 4 (z_clip = 4·z_ndc): the same pixels.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model,
                   Triangles({AtWindow(0, 0, 4, glm::vec4(0.0f), -2.0),
                              AtWindow(kSize, 0, 4, glm::vec4(0.0f), 2.0),
                              AtWindow(0, kSize, 4, glm::vec4(0.0f), -2.0)}),
                   image));
  EXPECT_EQ(image.coverage[At(1, 0)], Coverage::kEmpty);
  EXPECT_EQ(image.coverage[At(2, 0)], Coverage::kCovered);
  EXPECT_EQ(image.coverage[At(5, 0)], Coverage::kCovered);
  EXPECT_EQ(image.coverage[At(6, 0)], Coverage::kEmpty);
}

TEST(RasterizerTest, NearerDrawWinsWhicheverOrder) {
  // Window depths 0.25 (near) and 0.75 (far).
  const Mesh near = DepthQuad(glm::vec4(0.25f), -0.5);
  const Mesh far = DepthQuad(glm::vec4(0.75f), 0.5);
  TestModel model;
  ReferenceImage near_first = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, near, near_first, kDepthTested));
  ASSERT_TRUE(Draw(model, far, near_first, kDepthTested));
  ReferenceImage far_first = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, far, far_first, kDepthTested));
  ASSERT_TRUE(Draw(model, near, far_first, kDepthTested));
  EXPECT_EQ(near_first.rgba,
            std::vector<glm::dvec4>(kSize * kSize, glm::dvec4(0.25, 0.25, 0.25, 1)));
  EXPECT_EQ(near_first.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kCovered));
  EXPECT_EQ(near_first.depth, std::vector<double>(kSize * kSize, 0.25));
  EXPECT_EQ(far_first.rgba, near_first.rgba);
  EXPECT_EQ(far_first.coverage, near_first.coverage);
  EXPECT_EQ(far_first.depth, near_first.depth);
  EXPECT_EQ(far_first.depth_bounds, near_first.depth_bounds);
  EXPECT_EQ(far_first.depth_ties, 0);
  EXPECT_EQ(near_first.depth_ties, 0);
}

TEST(RasterizerTest, WithoutTheDepthTestTheLaterDrawWins) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.25f), -0.5), image));
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.75f), 0.5), image));
  EXPECT_EQ(image.rgba, std::vector<glm::dvec4>(kSize * kSize, glm::dvec4(0.75, 0.75, 0.75, 1)));
}

TEST(RasterizerTest, WithoutTheDepthTestNoDepthIsWritten) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.25f), -0.5), image));
  EXPECT_EQ(image.depth, std::vector<double>(kSize * kSize, 1.0));
  EXPECT_EQ(image.depth_bounds, std::vector<DepthBounds>(kSize * kSize, DepthBounds{1.0, 1.0}));
}

TEST(RasterizerTest, ClearDepthRejectsFartherFragments) {
  TestModel model;
  ReferenceImage farther = ClearedImage(kSize, kSize, kClearColor, 0.5);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.75f), 0.5), farther, kDepthTested));
  EXPECT_EQ(farther.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kEmpty));
  EXPECT_EQ(farther.rgba, std::vector<glm::dvec4>(kSize * kSize, kClearColor));
  EXPECT_EQ(farther.depth, std::vector<double>(kSize * kSize, 0.5));
  ReferenceImage nearer = ClearedImage(kSize, kSize, kClearColor, 0.5);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.75f), -0.5), nearer, kDepthTested));
  EXPECT_EQ(nearer.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kCovered));
  EXPECT_EQ(nearer.rgba, std::vector<glm::dvec4>(kSize * kSize, glm::dvec4(0.75, 0.75, 0.75, 1)));
  EXPECT_EQ(nearer.depth, std::vector<double>(kSize * kSize, 0.25));
}

TEST(RasterizerTest, EqualDepthsAreUncertainAndCounted) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.25f), 0.0), image, kDepthTested));
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.75f), 0.0), image, kDepthTested));
  EXPECT_EQ(image.depth_ties, kSize * kSize);
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kUncertain));
  EXPECT_EQ(image.depth, std::vector<double>(kSize * kSize, 0.5));
}

TEST(RasterizerTest, DepthWithinUncertaintyIsTie) {
  // Window depth 0.5 - 0.9·kDepthUncertainty against a cleared 0.5: z_ndc = 2·depth - 1.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 0.5);
  ASSERT_TRUE(
      Draw(model, DepthQuad(glm::vec4(0.75f), -1.8 * kDepthUncertainty), image, kDepthTested));
  EXPECT_EQ(image.depth_ties, kSize * kSize);
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kUncertain));
}

TEST(RasterizerTest, JustBeyondUncertaintyIsDecided) {
  // Window depths 0.5 ∓ 1.1·kDepthUncertainty against a cleared 0.5: the nearer is drawn, the
  // farther rejected.
  TestModel model;
  ReferenceImage nearer = ClearedImage(kSize, kSize, kClearColor, 0.5);
  ASSERT_TRUE(
      Draw(model, DepthQuad(glm::vec4(0.75f), -2.2 * kDepthUncertainty), nearer, kDepthTested));
  EXPECT_EQ(nearer.depth_ties, 0);
  EXPECT_EQ(nearer.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kCovered));
  ReferenceImage farther = ClearedImage(kSize, kSize, kClearColor, 0.5);
  ASSERT_TRUE(
      Draw(model, DepthQuad(glm::vec4(0.75f), 2.2 * kDepthUncertainty), farther, kDepthTested));
  EXPECT_EQ(farther.depth_ties, 0);
  EXPECT_EQ(farther.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kEmpty));
}

TEST(RasterizerTest, BetweenTwoFragmentsTheBandHoldsTheErrorOfBoth) {
  // A quad at window depth 0.5, then one nearer by kDepthUncertainty + kFragmentDepthError / 2:
  // beyond the band against a cleared depth, within the band against another fragment.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.25f), 0.0), image, kDepthTested));
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.75f), -2 * kDepthUncertainty - kFragmentDepthError),
                   image, kDepthTested));
  EXPECT_EQ(image.depth_ties, kSize * kSize);
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kUncertain));
}

TEST(RasterizerTest, DepthIsScreenLinearNotPerspective) {
  // Window (0,0), (8,0), (0,8) with clip w 1, 4, 1 and window depth 0.25, 0.75, 0.5. At pixel
  // (3,1) the screen barycentrics are 6/16, 7/16, 3/16: depth (1.5 + 5.25 + 1.5) / 16 = 0.515625
  // (perspective-correct interpolation would give 17.25/43).
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model,
                   Triangles({AtWindow(0, 0, 1, glm::vec4(0.5f), -0.5),
                              AtWindow(kSize, 0, 4, glm::vec4(0.5f), 0.5),
                              AtWindow(0, kSize, 1, glm::vec4(0.5f), 0.0)}),
                   image, kDepthTested));
  EXPECT_EQ(image.coverage[At(3, 1)], Coverage::kCovered);
  EXPECT_EQ(image.depth[At(3, 1)], 0.515625);
}

TEST(RasterizerTest, HiddenSilhouetteChangesNothing) {
  // A farther triangle whose hypotenuse runs through pixel centres, behind a nearer quad.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.25f), -0.5), image, kDepthTested));
  ASSERT_TRUE(Draw(model, DepthTriangle(glm::vec4(0.75f), 0.5), image, kDepthTested));
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kCovered));
  EXPECT_EQ(image.rgba, std::vector<glm::dvec4>(kSize * kSize, glm::dvec4(0.25, 0.25, 0.25, 1)));
}

TEST(RasterizerTest, VisibleSilhouetteIsUncertain) {
  // As above with the triangle in front: its hypotenuse's pixels may show either.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.25f), 0.5), image, kDepthTested));
  ASSERT_TRUE(Draw(model, DepthTriangle(glm::vec4(0.75f), -0.5), image, kDepthTested));
  EXPECT_EQ(Picture(image),
            "?#######\n"
            "#?######\n"
            "##?#####\n"
            "###?####\n"
            "####?###\n"
            "#####?##\n"
            "######?#\n"
            "#######?\n");
  EXPECT_EQ(image.rgba[At(1, 1)].r, 0.75);
  EXPECT_EQ(image.rgba[At(6, 6)].r, 0.25);
  EXPECT_EQ(image.depth_ties, 0);
}

TEST(RasterizerTest, UncertainSilhouetteBoundsTheDepthOfEitherOutcome) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, DepthQuad(glm::vec4(0.25f), 0.5), image, kDepthTested));
  ASSERT_TRUE(Draw(model, DepthTriangle(glm::vec4(0.75f), -0.5), image, kDepthTested));
  EXPECT_EQ(image.depth[At(3, 4)], 0.75);  // the centre is outside the triangle
  EXPECT_EQ(image.depth_bounds[At(3, 4)].low, 0.25 - kFragmentDepthError);
  EXPECT_EQ(image.depth_bounds[At(3, 4)].high, 0.75 + kFragmentDepthError);
}

TEST(RasterizerTest, SilhouetteOverAnEarlierTriangleOfTheSameDrawIsUncertain) {
  // One mesh: the far quad, then the near triangle.
  Mesh mesh = DepthQuad(glm::vec4(0.25f), 0.5);
  const Mesh near = DepthTriangle(glm::vec4(0.75f), -0.5);
  for (const Vertex& vertex : near.vertices) {
    mesh.indices.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
    mesh.vertices.push_back(vertex);
  }
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, mesh, image, kDepthTested));
  EXPECT_EQ(Picture(image),
            "?#######\n"
            "#?######\n"
            "##?#####\n"
            "###?####\n"
            "####?###\n"
            "#####?##\n"
            "######?#\n"
            "#######?\n");
}

TEST(RasterizerTest, CreaseThroughThePixelSamplesIsCovered) {
  // Two triangles share the vertical edge x = 4.5 + 1/256, just right of pixel 4's centre and
  // left of its right samples, with depth slopes 0.25 / 20.5 and -0.25 / 11.5 per pixel (a
  // ridge): their depths extrapolated to the centre differ by about 1.3e-4, far beyond the depth
  // band but within what the slopes allow across the samples.
  constexpr double kRidgeX = 4.5 + 1.0 / 256.0;
  const glm::vec4 grey(0.5f);
  Mesh mesh;
  mesh.vertices = {AtWindow(-16, 4, 1, grey, -0.5), AtWindow(kRidgeX, -8, 1, grey, 0.0),
                   AtWindow(kRidgeX, 16, 1, grey, 0.0), AtWindow(16, 4, 1, grey, -0.5)};
  mesh.indices = {0, 1, 2, 1, 3, 2};
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  ASSERT_TRUE(Draw(model, mesh, image, kDepthTested));
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kCovered));
  EXPECT_EQ(image.depth_ties, 0);
}

TEST(RasterizerTest, DepthTestWithoutDepthBufferIsAnError) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  const auto drawn = Draw(model, FullQuad(glm::vec4(0.5f)), image, kDepthTested);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message,
            "depth test needs an image with a depth buffer (ClearedImage with a clear depth)");
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kEmpty));
}

TEST(RasterizerTest, DepthBufferWhoseSizeDoesNotMatchIsAnError) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor, 1.0);
  image.depth_bounds.pop_back();
  const auto drawn = Draw(model, FullQuad(glm::vec4(0.5f)), image, kDepthTested);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message,
            "the reference image is 8x8 but holds 64 depths and 63 depth bounds");
}

TEST(RasterizerTest, TriangleCrossingTheCameraPlaneIsAnError) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  const auto drawn = Draw(model,
                          Triangles({AtWindow(0, 0), AtWindow(kSize, 0), AtWindow(0, kSize),
                                     AtWindow(0, 0), AtWindow(kSize, 0, -1), AtWindow(0, kSize)}),
                          image);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message,
            "triangle 1 crosses the camera plane (w <= 0); the reference does not clip it");
}

TEST(RasterizerTest, VertexWithZeroWIsAnError) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  Mesh mesh = Triangles({AtWindow(0, 0), AtWindow(kSize, 0), AtWindow(0, kSize)});
  mesh.vertices[2].position = glm::vec4(0.0f);
  const auto drawn = Draw(model, mesh, image);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message,
            "triangle 0 crosses the camera plane (w <= 0); the reference does not clip it");
}

// An orthographic w of inf * 0 is no number: the vertex is not behind the camera, its position is
// not finite, and the message says that.
TEST(RasterizerTest, VertexWithAWThatIsNoNumberIsNotSaidToCrossTheCameraPlane) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  Mesh mesh = Triangles({AtWindow(0, 0), AtWindow(kSize, 0), AtWindow(0, kSize)});
  mesh.vertices[2].position.w = std::numeric_limits<float>::quiet_NaN();
  const auto drawn = Draw(model, mesh, image);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message, "triangle 0 has a vertex with a non-finite clip position");
}

TEST(RasterizerTest, FailedDrawLeavesTheImageUnchanged) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_FALSE(Draw(model,
                    Triangles({AtWindow(0, 0), AtWindow(kSize, 0), AtWindow(0, kSize),
                               AtWindow(0, 0), AtWindow(kSize, 0, -1), AtWindow(0, kSize)}),
                    image));
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kEmpty));
}

TEST(RasterizerTest, IndexBeyondTheVerticesIsAnError) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  Mesh mesh = Triangles({AtWindow(0, 0), AtWindow(kSize, 0), AtWindow(0, kSize)});
  mesh.indices[1] = 3;
  const auto drawn = Draw(model, mesh, image);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message, "triangle 0 uses vertex 3, but the mesh has 3 vertices");
}

TEST(RasterizerTest, IndexCountNotAMultipleOfThreeIsAnError) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  Mesh mesh = Triangles({AtWindow(0, 0), AtWindow(kSize, 0), AtWindow(0, kSize)});
  mesh.indices.push_back(0);
  const auto drawn = Draw(model, mesh, image);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message, "the mesh has 4 indices, not a multiple of 3");
}

TEST(RasterizerTest, ImageWhoseBuffersDoNotMatchItsSizeIsAnError) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  image.coverage.pop_back();
  const auto drawn =
      Draw(model, Triangles({AtWindow(0, 0), AtWindow(kSize, 0), AtWindow(0, kSize)}), image);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message,
            "the reference image is 8x8 but holds 64 colours and 63 coverage values");
}

TEST(RasterizerTest, ZeroAreaTriangleCoversNothing) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(
      Draw(model, Triangles({AtWindow(0, 0), AtWindow(4, 4), AtWindow(kSize, kSize)}), image));
  EXPECT_EQ(image.coverage, std::vector<Coverage>(kSize * kSize, Coverage::kEmpty));
}

TEST(RasterizerTest, VertexStageRunsOncePerMeshVertex) {
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, FullQuad(glm::vec4(0.5f)), image));
  EXPECT_EQ(model.vertex_calls, 4);
}

TEST(RasterizerTest, FragmentStageRunsOncePerCoveredPixel) {
  // Two triangles share the diagonal's pixel centres, but only the winner is shaded.
  TestModel model;
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  ASSERT_TRUE(Draw(model, FullQuad(glm::vec4(0.5f)), image));
  EXPECT_EQ(model.fragment_calls, kSize * kSize);
}

namespace union_bands {

// r is 0.5 at every vertex (smooth: interpolation widens it a little either way), and each of the
// first `selects` channels of a fragment is `r < 0.5 ? 0 : 1`, an undecided comparison at every
// pixel; the other channels are 0, alpha 1.
class StepModel final : public ShaderModel {
 public:
  explicit StepModel(int selects) : selects_(selects) {}
  std::string_view name() const override { return "step"; }
  const std::vector<Interpolation>& varyings() const override { return varyings_; }
  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    varyings_out[0] = 0.5;
    return glm::dvec4(in.position);
  }
  glm::dvec4 Fragment(const double* varyings) const override {
    glm::dvec4 out(0.0, 0.0, 0.0, 1.0);
    for (int c = 0; c < selects_; ++c) out[c % 3] = varyings[0] < 0.5 ? 0.0 : 1.0;
    return out;
  }
  void VertexBand(const shadecheck::Vertex&, Interval* varyings_out) const override {
    varyings_out[0] = Interval::Exact(0.5);
  }
  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* log) const override {
    IntervalVec4 out{Interval(0), Interval(0), Interval(0), Interval(1)};
    for (int c = 0; c < selects_; ++c) {
      out[c % 3] = Select(Less(varyings[0], Interval(0.5)), Interval(0), Interval(1), log);
    }
    return out;
  }

 private:
  int selects_;
  std::vector<Interpolation> varyings_ = {Interpolation::kSmooth};
};

ReferenceImage DrawSteps(int selects) {
  StepModel model(selects);
  ReferenceImage image = ClearedImage(kSize, kSize, kClearColor);
  EXPECT_TRUE(Draw(model, FullQuad(glm::vec4(0.0f)), image, DrawState{.bands = true}));
  return image;
}

TEST(RasterizerUnionBandTest, AnAmbiguousPixelsBandIsTheUnionOfItsBranchesNotTheirHull) {
  const ReferenceImage image = DrawSteps(1);
  const PixelBand& band = image.bands[At(6, 1)];
  ASSERT_TRUE(band.ambiguous);
  EXPECT_FALSE(band.hulled);
  EXPECT_EQ(band.lo[0], 0.0f);  // lo and hi: the branches' hull
  EXPECT_EQ(band.hi[0], 1.0f);
  const std::vector<BranchBand>& branches = BranchBandsOf(image, band);
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].choices.count, 1);
  EXPECT_EQ(branches[0].choices.choices, 1u);  // the true branch first: r < 0.5, so 0
  EXPECT_EQ(branches[0].band.hi[0], 0.0f);
  EXPECT_EQ(branches[1].band.lo[0], 1.0f);
  const float lit[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  const float unlit[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const float between[4] = {0.5f, 0.0f, 0.0f, 1.0f};
  EXPECT_TRUE(BandHolds(image, band, lit));
  EXPECT_TRUE(BandHolds(image, band, unlit));
  EXPECT_FALSE(BandHolds(image, band, between));
}

TEST(RasterizerUnionBandTest, EveryChannelMustLieInTheSameBranchCombination) {
  // Two comparisons: four combinations, (r, g) in {0, 1}^2; each is a colour some GPU may give.
  const ReferenceImage image = DrawSteps(2);
  const PixelBand& band = image.bands[At(2, 5)];
  EXPECT_EQ(BranchBandsOf(image, band).size(), 4u);
  const float mixed[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  const float half[4] = {1.0f, 0.5f, 0.0f, 1.0f};
  EXPECT_TRUE(BandHolds(image, band, mixed));
  EXPECT_FALSE(BandHolds(image, band, half));
}

TEST(RasterizerUnionBandTest, BeyondTheForcedSelectsTheBandFallsBackToTheHullFlagged) {
  const ReferenceImage image = DrawSteps(kMaxForcedSelects + 1);
  const PixelBand& band = image.bands[At(6, 1)];
  EXPECT_TRUE(band.ambiguous);
  EXPECT_TRUE(band.hulled);
  EXPECT_EQ(band.branches, 0u);
  const float between[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  EXPECT_TRUE(BandHolds(image, band, between));
}

TEST(RasterizerUnionBandTest, TheTraceCarriesTheBranches) {
  StepModel model(1);
  auto trace = TracePixel(model, FullQuad(glm::vec4(0.0f)), kSize, kSize, DrawState{}, 3, 3);
  ASSERT_TRUE(trace);
  ASSERT_TRUE(*trace);
  EXPECT_TRUE((*trace)->band.ambiguous);
  EXPECT_EQ((*trace)->branches.size(), 2u);
}

}  // namespace union_bands

}  // namespace
}  // namespace shadecheck::reference
