// Triangle set-up and coverage: orientation, the top-left tie rule along a shared edge, the
// depth plane, the interpolation modes and the pixel reach.
#include "reference/raster/triangle_setup.h"

#include <array>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace shadecheck::reference::raster {
namespace {

// A window vertex at (x, y) of window depth `depth` and clip w `w`.
WindowVertex At(double x, double y, double depth = 0.5, double w = 1.0) {
  return WindowVertex{x, y, 2 * depth - 1, depth, w, 1 / w};
}

// The 4 x 4 pixel square's corners: bottom left, bottom right, top right, top left.
const std::vector<WindowVertex> kSquare = {At(0, 0), At(4, 0), At(4, 4), At(0, 4)};

TEST(SetUpTriangle, AZeroAreaTriangleIsNotDrawn) {
  const std::vector<WindowVertex> line = {At(0, 0), At(1, 1), At(2, 2)};
  Triangle triangle;
  EXPECT_FALSE(SetUpTriangle(line, 0, 1, 2, false, triangle));
}

TEST(SetUpTriangle, AClockwiseTriangleIsTurnedCounterClockwiseKeepingItsProvokingVertex) {
  Triangle counter;
  ASSERT_TRUE(SetUpTriangle(kSquare, 0, 1, 2, false, counter));
  EXPECT_EQ(counter.vertex, (std::array<std::uint32_t, 3>{0, 1, 2}));
  Triangle clockwise;
  ASSERT_TRUE(SetUpTriangle(kSquare, 0, 2, 1, false, clockwise));
  EXPECT_EQ(clockwise.vertex, (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(clockwise.provoking, 1U);  // the last in index order, before the reordering
  Triangle first;
  ASSERT_TRUE(SetUpTriangle(kSquare, 0, 2, 1, true, first));
  EXPECT_EQ(first.provoking, 0U);
}

TEST(Covers, EveryPointOfASharedEdgeBelongsToExactlyOneOfItsTriangles) {
  // The square split along its diagonal from (0, 0) to (4, 4), both halves counter-clockwise.
  Triangle lower, upper;
  ASSERT_TRUE(SetUpTriangle(kSquare, 0, 1, 2, false, lower));
  ASSERT_TRUE(SetUpTriangle(kSquare, 0, 2, 3, false, upper));
  std::array<double, 3> barycentric;
  int on_diagonal = 0;
  for (int i = 0; i <= 16; ++i) {
    for (int j = 0; j <= 16; ++j) {
      const double x = i / 4.0;
      const double y = j / 4.0;
      const bool inside_square = x > 0 && x < 4 && y > 0 && y < 4;
      if (!inside_square) continue;
      const int covering = int{Covers(lower, x, y, barycentric)} + int{Covers(upper, x, y, barycentric)};
      EXPECT_EQ(covering, 1) << x << ", " << y;
      if (x == y) ++on_diagonal;
    }
  }
  EXPECT_EQ(on_diagonal, 15);
}

TEST(Covers, GivesBarycentricCoordinatesThatRebuildThePoint) {
  Triangle triangle;
  ASSERT_TRUE(SetUpTriangle(kSquare, 0, 1, 2, false, triangle));
  std::array<double, 3> b;
  ASSERT_TRUE(Covers(triangle, 3.0, 1.0, b));
  EXPECT_DOUBLE_EQ(b[0] + b[1] + b[2], 1.0);
  double x = 0, y = 0;
  for (int i = 0; i < 3; ++i) {
    x += b[i] * kSquare[triangle.vertex[i]].x;
    y += b[i] * kSquare[triangle.vertex[i]].y;
  }
  EXPECT_DOUBLE_EQ(x, 3.0);
  EXPECT_DOUBLE_EQ(y, 1.0);
  EXPECT_FALSE(Covers(triangle, 1.0, 3.0, b));  // the other half
}

TEST(Covers, APointOutsideTheDepthRangeIsNotCovered) {
  const std::vector<WindowVertex> deep = {At(0, 0, 1.5), At(4, 0, 1.5), At(4, 4, 1.5)};
  Triangle triangle;
  ASSERT_TRUE(SetUpTriangle(deep, 0, 1, 2, false, triangle));
  EXPECT_FALSE(triangle.z_inside);
  std::array<double, 3> b;
  EXPECT_FALSE(Covers(triangle, 3.0, 1.0, b));
  EXPECT_TRUE(InsideEdges(triangle, 3.0, 1.0));
}

TEST(SetUpTriangle, TheDepthPlaneGoesThroughEveryVertex) {
  const std::vector<WindowVertex> slanted = {At(0, 0, 0.25), At(4, 0, 0.5), At(4, 4, 0.75)};
  Triangle triangle;
  ASSERT_TRUE(SetUpTriangle(slanted, 0, 1, 2, false, triangle));
  for (const WindowVertex& v : slanted) EXPECT_DOUBLE_EQ(triangle.DepthAt(v.x, v.y), v.depth);
  EXPECT_DOUBLE_EQ(triangle.depth_dx, 0.0625);
  EXPECT_DOUBLE_EQ(triangle.depth_dy, 0.0625);
  EXPECT_TRUE(triangle.z_inside);
}

TEST(Interpolated, FlatTakesTheProvokingValueSmoothWeighsByOneOverW) {
  const std::array<double, 3> barycentric = {0.5, 0.5, 0.0};
  const std::array<double, 3> a = {0.0, 1.0, 7.0};
  // Vertex 1 at w = 3: its perspective weight is a third of vertex 0's.
  const std::vector<WindowVertex> window = {At(0, 0, 0.5, 1.0), At(4, 0, 0.5, 3.0), At(4, 4)};
  Triangle triangle;
  ASSERT_TRUE(SetUpTriangle(window, 0, 1, 2, false, triangle));
  const std::array<double, 3> perspective = PerspectiveWeights(triangle, barycentric);
  EXPECT_DOUBLE_EQ(perspective[0], 0.75);
  EXPECT_DOUBLE_EQ(perspective[1], 0.25);
  EXPECT_EQ(Interpolated(Interpolation::kFlat, barycentric, perspective, a, 7.0), 7.0);
  EXPECT_DOUBLE_EQ(Interpolated(Interpolation::kNoPerspective, barycentric, perspective, a, 7.0),
                   0.5);
  EXPECT_DOUBLE_EQ(Interpolated(Interpolation::kSmooth, barycentric, perspective, a, 7.0), 0.25);
}

TEST(Interpolate, ReadsEachVertexsVaryingsAndTheProvokingOnesForFlat) {
  Triangle triangle;
  ASSERT_TRUE(SetUpTriangle(kSquare, 0, 1, 2, false, triangle));
  // Two varyings per vertex: a smooth one, the vertex index; a flat one, ten times it.
  const std::vector<Interpolation> modes = {Interpolation::kSmooth, Interpolation::kFlat};
  const std::vector<double> varyings = {0, 0, 1, 10, 2, 20, 3, 30};
  const std::array<double, 3> barycentric = {0.25, 0.25, 0.5};
  double out[2];
  Interpolate(triangle, barycentric, PerspectiveWeights(triangle, barycentric), modes, varyings,
              out);
  EXPECT_DOUBLE_EQ(out[0], 0.25 * 0 + 0.25 * 1 + 0.5 * 2);
  EXPECT_EQ(out[1], 20.0);  // vertex 2 provokes
}

TEST(Reach, CoversThePixelsOfTheBoundingBoxClampedToTheImage) {
  const std::vector<WindowVertex> window = {At(1, 1), At(3, 1), At(3, 6)};
  Triangle triangle;
  ASSERT_TRUE(SetUpTriangle(window, 0, 1, 2, false, triangle));
  const PixelRange range = Reach(triangle, 8, 4);
  // Pixel centres 0.5 .. 2.5 lie in x in [1, 3]; pixel 0's samples reach 0.5 + 1/128, short of 1.
  EXPECT_EQ(range.x_first, 1);
  EXPECT_EQ(range.x_last, 2);
  EXPECT_EQ(range.y_first, 1);
  EXPECT_EQ(range.y_last, 3);  // clamped: the image is 4 rows high
}

}  // namespace
}  // namespace shadecheck::reference::raster
