#include "reference/lighting.h"

#include <cmath>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::reference {
namespace {

constexpr double kTolerance = 1e-15;  // a few ULP of values near 1

TEST(LightingTest, DotSumsTheProducts) {
  // 1·4 + 2·5 + 3·6 = 32.
  EXPECT_EQ(Dot(glm::dvec3(1, 2, 3), glm::dvec3(4, 5, 6)), 32.0);
}

TEST(LightingTest, NormalizeDividesByTheLength) {
  // |(3, 0, 4)| = 5.
  EXPECT_EQ(Normalize(glm::dvec3(3, 0, 4)), glm::dvec3(0.6, 0.0, 0.8));
}

TEST(LightingTest, LambertDiffuseIsTheCosineBetweenNormalAndLight) {
  // (0,0,1)·(0,0.6,0.8) = 0.8.
  EXPECT_EQ(LambertDiffuse(glm::dvec3(0, 0, 1), glm::dvec3(0, 0.6, 0.8)), 0.8);
}

TEST(LightingTest, LambertDiffuseIsZeroBehindTheSurface) {
  // (0,0,1)·(0,-0.6,-0.8) = -0.8, clamped.
  EXPECT_EQ(LambertDiffuse(glm::dvec3(0, 0, 1), glm::dvec3(0, -0.6, -0.8)), 0.0);
}

TEST(LightingTest, BlinnPhongSpecularRaisesTheCosineToTheShininess) {
  // 0.8^2 = 0.64.
  EXPECT_NEAR(BlinnPhongSpecular(glm::dvec3(0, 0, 1), glm::dvec3(0, 0.6, 0.8), 2.0), 0.64,
              kTolerance);
}

TEST(LightingTest, BlinnPhongSpecularOfAHalfVectorFacingAwayIsZero) {
  // max(0, -1) = 0 and pow(0, 16) = 0.
  EXPECT_EQ(BlinnPhongSpecular(glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), 16.0), 0.0);
}

TEST(LightingTest, ModulateMultipliesPerComponent) {
  EXPECT_EQ(Modulate(glm::dvec4(0.5, 0.25, 1, 2), glm::dvec4(0.5, 2, 0, 0.5)),
            glm::dvec4(0.25, 0.5, 0, 1));
}

TEST(LightingTest, SaturateClampsAboveOneOnly) {
  EXPECT_EQ(Saturate(glm::dvec3(1.5, 0.5, -0.5)), glm::dvec3(1.0, 0.5, -0.5));
}

}  // namespace

// A scalar that is not a built-in type, standing in for the interval type: the terms must find
// its sqrt, pow, min and max by argument-dependent lookup.
namespace other_scalar {

struct Scalar {
  Scalar() = default;
  explicit Scalar(double x) : v(x) {}
  double v = 0;
};

Scalar operator+(Scalar a, Scalar b) { return Scalar(a.v + b.v); }
Scalar operator-(Scalar a, Scalar b) { return Scalar(a.v - b.v); }
Scalar operator*(Scalar a, Scalar b) { return Scalar(a.v * b.v); }
Scalar operator/(Scalar a, Scalar b) { return Scalar(a.v / b.v); }
Scalar sqrt(Scalar a) { return Scalar(std::sqrt(a.v)); }
Scalar pow(Scalar a, Scalar b) { return Scalar(std::pow(a.v, b.v)); }
Scalar min(Scalar a, Scalar b) { return Scalar(std::fmin(a.v, b.v)); }
Scalar max(Scalar a, Scalar b) { return Scalar(std::fmax(a.v, b.v)); }

}  // namespace other_scalar

namespace {

TEST(LightingTest, TermsEvaluateInAnotherScalarType) {
  using other_scalar::Scalar;
  using Vec3 = glm::vec<3, Scalar>;
  const Vec3 normal = Normalize(Vec3(Scalar(0), Scalar(0), Scalar(2)));
  const Vec3 light(Scalar(0), Scalar(0.6), Scalar(0.8));
  // Same values as the double tests: diffuse 0.8, specular 0.8^2 = 0.64, min(1.5, 1) = 1.
  EXPECT_EQ(LambertDiffuse(normal, light).v, 0.8);
  EXPECT_NEAR(BlinnPhongSpecular(normal, light, Scalar(2)).v, 0.64, kTolerance);
  EXPECT_EQ(Saturate(Modulate(Vec3(Scalar(3)), Vec3(Scalar(0.5)))).x.v, 1.0);
}

}  // namespace
}  // namespace shadecheck::reference
