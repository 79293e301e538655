#include "harness/tradeoff/ideal_reference.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "harness/scene/mesh_builder.h"
#include "harness/tradeoff/sweep.h"

namespace shadecheck::tradeoff {
namespace {

Quad CurvedCap() {
  Quad quad;
  quad.normal_field = NormalField::kCap;
  quad.amplitude = kCapAmplitude;
  quad.curved = true;
  return quad;
}

TEST(IdealReference, AnalyticNormalIsPerpendicularToFiniteDifferenceTangents) {
  const Quad quad = CurvedCap();
  const glm::dmat4 identity(1.0);
  constexpr double kStep = 1e-6;
  for (const double x : {-0.9, -0.3, 0.0, 0.5, 0.95}) {
    for (const double y : {-0.8, 0.0, 0.4, 0.99}) {
      const SurfacePoint p = CapSurfacePoint(quad, identity, x, y);
      const glm::dvec3 along_x = CapSurfacePoint(quad, identity, x + kStep, y).position -
                                 CapSurfacePoint(quad, identity, x - kStep, y).position;
      const glm::dvec3 along_y = CapSurfacePoint(quad, identity, x, y + kStep).position -
                                 CapSurfacePoint(quad, identity, x, y - kStep).position;
      const glm::dvec3 numeric = glm::normalize(glm::cross(along_x, along_y));
      EXPECT_NEAR(glm::length(p.normal), 1.0, 1e-12);
      EXPECT_NEAR(glm::length(numeric - p.normal), 0.0, 1e-8) << "at " << x << ", " << y;
    }
  }
}

TEST(IdealReference, SurfacePointMatchesTheMeshVertices) {
  Quad quad = CurvedCap();
  quad.tessellation_x = 2;
  quad.tessellation_y = 2;
  const Mesh mesh = BuildMesh(quad);
  const glm::dmat4 identity(1.0);
  for (const Vertex& v : mesh.vertices) {
    const SurfacePoint p = CapSurfacePoint(quad, identity, v.position.x, v.position.y);
    EXPECT_NEAR(glm::length(p.position - glm::dvec3(v.position)), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(p.normal - glm::dvec3(v.normal)), 0.0, 1e-6);
  }
}

TEST(IdealReference, PixelCentreRayHitsTheCapBelowIt) {
  const Scene scene = TradeoffScene(128, 1);
  // Orthographic, half-height 1.2, head-on from z = 3: pixel centre 64.5 is at x = 0.009375.
  const auto hit = CastPixel(scene, 64, 70);
  ASSERT_TRUE(hit.has_value());
  const double x = (64.5 / 128.0 * 2.0 - 1.0) * 1.2;
  const double y = (70.5 / 128.0 * 2.0 - 1.0) * 1.2;
  const double radius = CapRadius(scene.objects.front().quad);
  EXPECT_NEAR(hit->position.x, x, 1e-12);
  EXPECT_NEAR(hit->position.y, y, 1e-12);
  EXPECT_NEAR(hit->position.z, CapHeight(x, y, radius) - 3.0, 1e-12);
  EXPECT_NEAR(hit->normal.x, x / radius, 1e-12);
  EXPECT_FALSE(CastPixel(scene, 2, 64).has_value());  // x = -1.16: beside the quad
}

TEST(IdealReference, CoversThePixelsWhoseCentresLieOverTheQuad) {
  const Scene scene = TradeoffScene(128, 1);
  const auto ideal = RenderIdeal(scene, PointLighting{});
  ASSERT_TRUE(ideal) << ideal.error().message;
  int covered = 0;
  for (const auto c : ideal->covered) covered += c;
  // |x| <= 1 of the 2.4 units across: centres 10.67 ... 117.33, pixels 11 to 116 per side.
  EXPECT_EQ(covered, 106 * 106);
}

TEST(IdealReference, PointFormulaHasTheExactValueHeadOn) {
  PointLighting l;
  l.ambient = glm::dvec3(0.2);
  l.light_position = {0.0, 0.0, 2.0};
  l.attenuation = {1.0, 0.0, 0.25};  // at distance 2: 1 / (1 + 1)
  l.shininess = 16.0;
  l.color = {0.5, 0.5, 0.5, 0.75};
  const glm::dvec4 rgba = Shade(l, glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 1.0));
  // 0.5 * (0.2 + 1 * 0.5) + 1 * 0.5 = 0.85.
  EXPECT_DOUBLE_EQ(rgba.r, 0.85);
  EXPECT_DOUBLE_EQ(rgba.a, 0.75);
}

TEST(IdealReference, PointFormulaClampsAndGatesTheHighlight) {
  PointLighting l;
  l.light_position = {0.0, 0.0, -1.0};  // behind the surface: no diffuse, so no specular
  l.ambient = glm::dvec3(0.25);
  l.color = glm::dvec4(1.0);
  EXPECT_DOUBLE_EQ(Shade(l, glm::dvec3(0.0), {0.0, 0.0, 1.0}).g, 0.25);
  l.light_position = {0.0, 0.0, 1.0};
  l.strength = 3.0;
  EXPECT_DOUBLE_EQ(Shade(l, glm::dvec3(0.0), {0.0, 0.0, 1.0}).g, 1.0);
}

TEST(IdealReference, SuperBibleFormulaHasTheExactValueHeadOn) {
  SuperBibleLighting l;
  l.light_position = glm::dvec3(0.0);  // at the eye: L = V = N
  l.diffuse_albedo = {0.5, 0.2, 0.7};
  l.specular_albedo = glm::dvec3(0.25);
  l.specular_power = 128.0;
  l.ambient = glm::dvec3(0.1);
  const glm::dvec4 rgba = Shade(l, {0.0, 0.0, -2.0}, {0.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(rgba.r, 0.1 + 0.5 + 0.25);
  EXPECT_DOUBLE_EQ(rgba.g, 0.1 + 0.2 + 0.25);
  EXPECT_DOUBLE_EQ(rgba.a, 1.0);
}

TEST(IdealReference, RejectsAPlanarQuad) {
  Scene scene = TradeoffScene(16, 1);
  scene.objects.front().quad.curved = false;
  const auto ideal = RenderIdeal(scene, PointLighting{});
  ASSERT_FALSE(ideal);
  EXPECT_EQ(ideal.error().message,
            "ideal reference: the scene must hold one curved cap (normal_field cap, amplitude in "
            "(0, 1), curved)");
}

TEST(IdealReference, ErrorStatsOfAUniformOffset) {
  IdealImage ideal;
  ideal.width = 2;
  ideal.height = 1;
  ideal.rgba = {glm::dvec4(0.5), glm::dvec4(0.25)};
  ideal.covered = {1, 0};
  const std::vector<float> same = {0.5f, 0.5f, 0.5f, 0.5f, 9.0f, 9.0f, 9.0f, 9.0f};
  EXPECT_EQ(ErrorAgainstIdeal(ideal, same).max_abs, 0.0);  // the uncovered pixel does not count
  EXPECT_TRUE(std::isinf(ErrorAgainstIdeal(ideal, same).psnr));
  const std::vector<float> off = {0.51f, 0.49f, 0.51f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  const ErrorStats stats = ErrorAgainstIdeal(ideal, off);
  EXPECT_EQ(stats.pixels, 1);
  EXPECT_NEAR(stats.max_abs, 0.01, 1e-6);
  EXPECT_NEAR(stats.rmse, 0.01, 1e-6);
  EXPECT_NEAR(stats.psnr, 40.0, 1e-3);
  EXPECT_EQ(stats.fraction_over, 1.0);  // 0.01 > 1/255
}

}  // namespace
}  // namespace shadecheck::tradeoff
