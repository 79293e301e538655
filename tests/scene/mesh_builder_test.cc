#include "harness/scene/mesh_builder.h"

#include <cmath>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(MeshBuilder, GridHasTwoTrianglesPerCell) {
  Quad quad;
  quad.tessellation_x = 3;
  quad.tessellation_y = 2;
  const Mesh mesh = BuildMesh(quad);
  EXPECT_EQ(mesh.vertices.size(), 4u * 3u);
  EXPECT_EQ(mesh.indices.size(), 3u * 2u * 6u);
}

TEST(MeshBuilder, TrianglesAreCounterClockwiseFromFront) {
  const Mesh mesh = BuildMesh(Quad{});
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::vec2 a(mesh.vertices[mesh.indices[t]].position);
    const glm::vec2 b(mesh.vertices[mesh.indices[t + 1]].position);
    const glm::vec2 c(mesh.vertices[mesh.indices[t + 2]].position);
    const float cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    EXPECT_GT(cross, 0.0f) << "triangle " << t / 3;
  }
}

TEST(MeshBuilder, CapNormalsTiltBySineAmplitudeAtCorners) {
  Quad quad;
  quad.normal_field = NormalField::kCap;
  quad.amplitude = 0.5;
  const Mesh mesh = BuildMesh(quad);
  // Corner vertex 0 at (-1, -1): tilted away from +z by asin(0.5), pointing outwards.
  const glm::vec3 n = mesh.vertices[0].normal;
  EXPECT_NEAR(glm::length(glm::dvec3(n)), 1.0, 1e-6);
  EXPECT_NEAR(std::sqrt(n.x * n.x + n.y * n.y), 0.5, 1e-6);
  EXPECT_LT(n.x, 0.0f);
  EXPECT_LT(n.y, 0.0f);
}

TEST(MeshBuilder, CurvedCapVerticesLieOnTheSphereOfTheirNormals) {
  Quad quad;
  quad.normal_field = NormalField::kCap;
  quad.amplitude = 0.5;
  quad.curved = true;
  quad.tessellation_x = 4;
  quad.tessellation_y = 4;
  const Mesh mesh = BuildMesh(quad);
  const double radius = CapRadius(quad);
  EXPECT_DOUBLE_EQ(radius, std::sqrt(2.0) / 0.5);
  const glm::dvec3 centre(0.0, 0.0, -radius);
  for (const Vertex& v : mesh.vertices) {
    const glm::dvec3 p(v.position);
    EXPECT_NEAR(glm::length(p - centre), radius, 1e-6);
    const glm::dvec3 radial = (p - centre) / radius;
    EXPECT_NEAR(glm::length(radial - glm::dvec3(v.normal)), 0.0, 1e-6);
  }
  // The centre vertex (2, 2) stays at the origin; the corners bend back.
  EXPECT_FLOAT_EQ(mesh.vertices[2 * 5 + 2].position.z, 0.0f);
  EXPECT_LT(mesh.vertices[0].position.z, -0.1f);
}

TEST(MeshBuilder, FlatCapKeepsVerticesInThePlane) {
  Quad quad;
  quad.normal_field = NormalField::kCap;
  quad.amplitude = 0.5;
  for (const Vertex& v : BuildMesh(quad).vertices) EXPECT_EQ(v.position.z, 0.0f);
}

TEST(MeshBuilder, GradientRunsFromLeftToRight) {
  Quad quad;
  quad.tessellation_x = 2;
  quad.color_field = ColorField::kGradient;
  quad.color_a = {0, 0, 0, 1};
  quad.color_b = {1, 0.5, 0, 0.5};
  const Mesh mesh = BuildMesh(quad);
  EXPECT_FLOAT_EQ(mesh.vertices[0].color.r, 0.0f);
  EXPECT_FLOAT_EQ(mesh.vertices[1].color.r, 0.5f);
  EXPECT_FLOAT_EQ(mesh.vertices[2].color.r, 1.0f);
  EXPECT_FLOAT_EQ(mesh.vertices[2].color.a, 0.5f);
}

}  // namespace
}  // namespace shadecheck
