#include "reference/rasterizer.h"

#include <cstddef>
#include <cstdint>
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

}  // namespace
}  // namespace shadecheck::reference
