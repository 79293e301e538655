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

TEST(LightingTest, LengthIsTheSquareRootOfTheDot) {
  // sqrt(2·2 + 3·3 + 6·6) = sqrt(49) = 7.
  EXPECT_EQ(Length(glm::dvec3(2, 3, 6)), 7.0);
}

TEST(LightingTest, ReflectMirrorsAboutTheNormal) {
  // I = (1,-1,0), N = (0,1,0): I - 2·(N·I)·N = (1,-1,0) - 2·(-1)·(0,1,0) = (1,1,0).
  EXPECT_EQ(Reflect(glm::dvec3(1, -1, 0), glm::dvec3(0, 1, 0)), glm::dvec3(1, 1, 0));
}

TEST(LightingTest, PhongSpecularRaisesTheReflectedCosineToTheShininess) {
  // R·V = 0.8, 0.8^2 = 0.64.
  EXPECT_NEAR(PhongSpecular(glm::dvec3(0, 0, 1), glm::dvec3(0, 0.6, 0.8), 2.0), 0.64, kTolerance);
}

TEST(LightingTest, PhongSpecularOfAReflectionFacingAwayIsZero) {
  // max(-1, 0) = 0 and pow(0, 128) = 0.
  EXPECT_EQ(PhongSpecular(glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), 128.0), 0.0);
}

TEST(LightingTest, GateSpecularDropsTheSpecularWhereTheDiffuseIsZero) {
  EXPECT_EQ(GateSpecular(0.0, 0.5), 0.0);
}

TEST(LightingTest, GateSpecularKeepsTheSpecularWhereThereIsDiffuse) {
  EXPECT_EQ(GateSpecular(0.25, 0.5), 0.5);
}

TEST(LightingTest, DistanceAttenuationIsTheReciprocalOfTheQuadratic) {
  // d = 2, c = 1, l = 0.5, q = 0.25: 1 / (1 + 0.5·2 + 0.25·2·2) = 1 / 3.
  EXPECT_EQ(DistanceAttenuation(1.0, 0.5, 0.25, 2.0), 1.0 / 3.0);
}

TEST(LightingTest, SpotAttenuationInsideTheConeIsScaledBySpotCosToTheExponent) {
  // 0.8 >= cutoff 0.5: 0.5 · 0.8^2 = 0.32.
  EXPECT_NEAR(SpotAttenuation(0.5, 0.8, 0.5, 2.0), 0.32, kTolerance);
}

TEST(LightingTest, SpotAttenuationOutsideTheConeIsZero) {
  // 0.4 < cutoff 0.5.
  EXPECT_EQ(SpotAttenuation(0.5, 0.4, 0.5, 2.0), 0.0);
}

TEST(LightingTest, SpotAttenuationAtTheCutoffIsInside) {
  // spot_cos = cutoff is not below it: 0.5 · 0.5^1 = 0.25.
  EXPECT_EQ(SpotAttenuation(0.5, 0.5, 0.5, 1.0), 0.25);
}

TEST(LightingTest, SmoothstepIsCubicBetweenTheEdges) {
  // t = (1 - 0) / (4 - 0) = 0.25: 0.25 · 0.25 · (3 - 0.5) = 0.15625.
  EXPECT_EQ(Smoothstep(0.0, 4.0, 1.0), 0.15625);
}

TEST(LightingTest, SmoothstepClampsOutsideTheEdges) {
  EXPECT_EQ(Smoothstep(0.0, 4.0, -1.0), 0.0);
  EXPECT_EQ(Smoothstep(0.0, 4.0, 5.0), 1.0);
}

TEST(LightingTest, FogAtZeroDistanceLeavesTheColour) {
  // exp(-0) = 1: c·1 + fog·(1 - 1) = c.
  const glm::dvec4 color(1, 0.5, 0, 1);
  EXPECT_EQ(Fog(color, glm::dvec4(0.5, 0.5, 0.5, 0), 0.0, -5.0), color);
}

TEST(LightingTest, FogAboveBothLayersLeavesTheColour) {
  // height 2: smoothstep(0, 6, -1) = smoothstep(0, 4, 0) = 0, so both densities are 0.
  const glm::dvec4 color(1, 0.5, 0, 1);
  EXPECT_EQ(Fog(color, glm::dvec4(0.5, 0.5, 0.5, 0), 0.5, 2.0), color);
}

TEST(LightingTest, FogAtFullDensityExtinguishesAndInScattersAllFourChannels) {
  // height -5: de = 25 · smoothstep(0, 6, 6) = 25, di = 45 · smoothstep(0, 4, 7) = 45; distance
  // 0.02: extinction e^-0.5 = 0.6065306597126334, in-scattering e^-0.9 = 0.4065696597405991.
  // r = 1 · 0.60653 + 0.5 · (1 - 0.40657) = 0.9032458298423338, b = 0 + 0.29671517012970045,
  // a = 1 · 0.60653 + 0 · 0.59343.
  const glm::dvec4 fogged = Fog(glm::dvec4(1, 0.5, 0, 1), glm::dvec4(0.5, 0.5, 0.5, 0), 0.02, -5.0);
  EXPECT_NEAR(fogged.r, 0.9032458298423338, kTolerance);
  EXPECT_NEAR(fogged.b, 0.29671517012970045, kTolerance);
  EXPECT_NEAR(fogged.a, 0.6065306597126334, kTolerance);
}

TEST(LightingTest, FogDensitiesRiseBelowTheirLayersAndAreNotSaturated) {
  // height -1: de = 25 · smoothstep(0, 6, 2) = 25 · (1/3)^2 · (3 - 2/3) = 175/27,
  // di = 45 · smoothstep(0, 4, 3) = 45 · 0.75^2 · 1.5 = 37.96875. Distance 0.1:
  // r = e^-0.648148 + 0.5 · (1 - e^-3.796875) = 0.5230134238924947 + 0.5 · 0.977559210135627
  // = 1.011793028960308, above 1.
  const glm::dvec4 fogged = Fog(glm::dvec4(1, 0.5, 0, 1), glm::dvec4(0.5, 0.5, 0.5, 0), 0.1, -1.0);
  EXPECT_NEAR(fogged.r, 1.011793028960308, kTolerance);
}

TEST(LightingTest, ModulateMultipliesPerComponent) {
  EXPECT_EQ(Modulate(glm::dvec4(0.5, 0.25, 1, 2), glm::dvec4(0.5, 2, 0, 0.5)),
            glm::dvec4(0.25, 0.5, 0, 1));
}

TEST(LightingTest, SaturateClampsAboveOneOnly) {
  EXPECT_EQ(Saturate(glm::dvec3(1.5, 0.5, -0.5)), glm::dvec3(1.0, 0.5, -0.5));
}

TEST(LightingTest, MatVecInDoubleIsGlmsProduct) {
  // The same operations in the same order: bit for bit the product the models always used.
  glm::dmat4 m4;
  glm::dmat3 m3;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) m4[c][r] = 0.1 * (c + 1) + 0.37 * r - 0.05 * c * r;
  }
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) m3[c][r] = 0.3 * (c - 1) + 0.11 * r + 0.01;
  }
  const glm::dvec4 v4(0.7, -1.3, 2.9, 1.0);
  const glm::dvec3 v3(-0.2, 0.9, 1.7);
  EXPECT_EQ(MatVec(m4, v4), m4 * v4);
  EXPECT_EQ(MatVec(m3, v3), m3 * v3);
}

TEST(LightingTest, MatVecOfIntervalsIsEachRowsDotInAnyOrder) {
  // Row 0 of the product is 1 + 2^-24 + 2^-24 - 1, which float sums to 0 from the left
  // ((1 + 2^-24) rounds to 1, twice) and to 2^-23 pairing the small terms first: both are in.
  glm::dmat4 m(0.0);
  m[0][0] = 1.0;
  m[1][0] = 0x1p-24;
  m[2][0] = 0x1p-24;
  m[3][0] = -1.0;
  const glm::vec<4, Interval> product = MatVec(AsInterval(m), AsInterval(glm::dvec4(1.0)));
  EXPECT_LE(product.x.lo(), 0.0);
  EXPECT_GE(product.x.hi(), 0x1p-23);
  EXPECT_EQ(product.y.lo(), 0.0);  // the zero rows are exact
  EXPECT_EQ(product.y.hi(), 0.0);
}

TEST(LightingTest, MatVecOfIntervalsIsExactWhereTheProductIs) {
  // A translation of a float point: every product and sum is exact.
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(1.0, 2.0, 3.0, 1.0);
  const glm::vec<4, Interval> moved =
      MatVec(AsInterval(m), AsInterval(glm::dvec4(0.5, 0.25, -1.0, 1.0)));
  const glm::dvec4 expected(1.5, 2.25, 2.0, 1.0);
  for (glm::length_t i = 0; i < 4; ++i) {
    EXPECT_EQ(moved[i].lo(), expected[i]) << i;
    EXPECT_EQ(moved[i].hi(), expected[i]) << i;
  }
  const glm::vec<3, Interval> scaled =
      MatVec(AsInterval(glm::dmat3(2.0)), AsInterval(glm::dvec3(0.0, 0.5, 1.0)));
  EXPECT_EQ(scaled.z.lo(), 2.0);
  EXPECT_EQ(scaled.z.hi(), 2.0);
}

TEST(LightingTest, SumOfFourInAnyOrderHoldsEveryOrder) {
  // 2^24 + 1 + 1 + ... : from the left each 1 is lost to rounding; (1 + 1) + 2^24 is exact.
  const Interval big(0x1p24);
  const Interval one(1.0);
  const Interval sum = SumInAnyOrder(big, one, one, -big);
  EXPECT_LE(sum.lo(), 0.0);
  EXPECT_GE(sum.hi(), 2.0);
  EXPECT_TRUE(SumInAnyOrder(one, one, one, Interval::Undefined()).undefined());
}

TEST(LightingTest, GateSpecularOfADecidedZeroDiffuseIsExactlyZero) {
  // The pow(0, 0) of a back-facing half vector is undefined, but not taken.
  SelectLog log;
  const Interval gated = GateSpecular(Interval(0), Interval::Undefined(), &log);
  EXPECT_EQ(log.met(), 0);
  EXPECT_FALSE(gated.undecided());
  EXPECT_FALSE(gated.undefined());
  EXPECT_EQ(gated.lo(), 0.0);
  EXPECT_EQ(gated.hi(), 0.0);
}

TEST(LightingTest, GateSpecularOfAPositiveDiffuseIsTheSpecular) {
  const Interval specular = Interval::Bounds(0.25, 0.5);
  const Interval gated = GateSpecular(Interval::Bounds(0.5, 0.75), specular);
  EXPECT_EQ(gated.lo(), 0.25);
  EXPECT_EQ(gated.hi(), 0.5);
}

TEST(LightingTest, GateSpecularOfADiffuseThatMayBeZeroTakesBothBranches) {
  SelectLog log;
  const Interval gated = GateSpecular(Interval::Bounds(0.0, 0x1p-20), Interval(0.5), &log);
  EXPECT_EQ(log.met(), 1);
  EXPECT_TRUE(gated.undecided());
  EXPECT_EQ(gated.lo(), 0.0);
  EXPECT_EQ(gated.hi(), 0.5);
}

TEST(LightingTest, SpotAttenuationOfADecidedOutsideIgnoresAnUndefinedPow) {
  // spot_cos -1 is below the cutoff 0: the lit branch's pow (of -1 or of the cutoff 0, to the
  // exponent 0) is undefined, but the shader never evaluates it.
  const Interval outside = SpotAttenuation(Interval(1), Interval(-1), Interval(0), Interval(0));
  EXPECT_FALSE(outside.undefined());
  EXPECT_EQ(outside.lo(), 0.0);
  EXPECT_EQ(outside.hi(), 0.0);
}

TEST(LightingTest, SpotAttenuationAtTheCutoffTakesBothBranches) {
  // spot_cos within a few ULPs of the cutoff 1: inside (about 1) and outside (0) are both allowed.
  SelectLog log;
  const Interval edge = SpotAttenuation(Interval(1), Interval::Bounds(1 - 0x1p-23, 1 + 0x1p-22),
                                        Interval(1), Interval(1), &log);
  EXPECT_EQ(log.met(), 1);
  EXPECT_TRUE(edge.undecided());
  EXPECT_EQ(edge.lo(), 0.0);
  EXPECT_GE(edge.hi(), 1.0);
}

}  // namespace

// A scalar that is not a built-in type, standing in for the interval type: the terms must find
// its sqrt, pow, exp, min, max, abs and its branches Less, Equal and Select by argument-dependent
// lookup.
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
Scalar operator-(Scalar a) { return Scalar(-a.v); }
bool Less(Scalar a, Scalar b) { return a.v < b.v; }
bool Equal(Scalar a, Scalar b) { return a.v == b.v; }
Scalar Select(bool condition, Scalar if_true, Scalar if_false) {
  return condition ? if_true : if_false;
}
Scalar sqrt(Scalar a) { return Scalar(std::sqrt(a.v)); }
Scalar pow(Scalar a, Scalar b) { return Scalar(std::pow(a.v, b.v)); }
Scalar exp(Scalar a) { return Scalar(std::exp(a.v)); }
Scalar min(Scalar a, Scalar b) { return Scalar(std::fmin(a.v, b.v)); }
Scalar max(Scalar a, Scalar b) { return Scalar(std::fmax(a.v, b.v)); }
Scalar abs(Scalar a) { return Scalar(std::fabs(a.v)); }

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

TEST(LightingTest, LaterTermsEvaluateInAnotherScalarType) {
  using other_scalar::Scalar;
  using Vec3 = glm::vec<3, Scalar>;
  using Vec4 = glm::vec<4, Scalar>;
  const Vec3 up(Scalar(0), Scalar(0), Scalar(1));
  // Same values as the double tests above.
  EXPECT_EQ(Length(Vec3(Scalar(2), Scalar(3), Scalar(6))).v, 7.0);
  EXPECT_EQ(
      Reflect(Vec3(Scalar(1), Scalar(-1), Scalar(0)), Vec3(Scalar(0), Scalar(1), Scalar(0))).y.v,
      1.0);
  EXPECT_NEAR(PhongSpecular(up, Vec3(Scalar(0), Scalar(0.6), Scalar(0.8)), Scalar(2)).v, 0.64,
              kTolerance);
  EXPECT_EQ(GateSpecular(Scalar(0), Scalar(0.5)).v, 0.0);
  EXPECT_EQ(DistanceAttenuation(Scalar(1), Scalar(0.5), Scalar(0.25), Scalar(2)).v, 1.0 / 3.0);
  EXPECT_EQ(SpotAttenuation(Scalar(0.5), Scalar(0.4), Scalar(0.5), Scalar(2)).v, 0.0);
  EXPECT_EQ(Smoothstep(Scalar(0), Scalar(4), Scalar(1)).v, 0.15625);
  const Vec4 fogged = Fog(Vec4(Scalar(1), Scalar(0.5), Scalar(0), Scalar(1)), Vec4(Scalar(0.5)),
                          Scalar(0.02), Scalar(-5));
  EXPECT_NEAR(fogged.x.v, 0.9032458298423338, kTolerance);
}

TEST(LightingTest, LinearFogKeepsTheColourBeforeStartAndFadesToNothingAtEnd) {
  EXPECT_EQ(LinearFogFactor(2.0, 4.0, 1.0), 1.0);  // clamped nearer than start
  EXPECT_EQ(LinearFogFactor(2.0, 4.0, 3.0), 0.5);
  EXPECT_EQ(LinearFogFactor(2.0, 4.0, 5.0), 0.0);  // clamped beyond end
}

TEST(LightingTest, ExponentialFogsDecayWithTheDistanceAndItsSquare) {
  EXPECT_DOUBLE_EQ(ExpFogFactor(0.5, 2.0), std::exp(-1.0));
  EXPECT_DOUBLE_EQ(Exp2FogFactor(0.5, 4.0), std::exp(-4.0));
}

TEST(LightingTest, ClassicFogMixesTheRgbTowardTheFogColourAndKeepsAlpha) {
  const glm::dvec4 fogged =
      ClassicFog(glm::dvec4(1.0, 0.0, 0.5, 0.25), glm::dvec4(0.0, 1.0, 0.5, 1.0), 0.75);
  EXPECT_EQ(fogged, glm::dvec4(0.75, 0.25, 0.5, 0.25));
}

TEST(LightingTest, FogBandsHoldTheirValues) {
  const Interval factor = LinearFogFactor(Interval(2.0), Interval(4.0), Interval(3.0));
  EXPECT_LE(factor.lo(), 0.5);
  EXPECT_GE(factor.hi(), 0.5);
  const Interval e = Exp2FogFactor(Interval(0.5), Interval(4.0));
  EXPECT_LE(e.lo(), std::exp(-4.0));
  EXPECT_GE(e.hi(), std::exp(-4.0));
}

}  // namespace
}  // namespace shadecheck::reference
