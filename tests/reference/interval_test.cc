#include "reference/interval.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>
#include <limits>
#include <random>
#include <type_traits>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "reference/lighting.h"

namespace shadecheck::reference {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMaxFloat = std::numeric_limits<float>::max();
constexpr double kMinNormal = 0x1p-126;
constexpr double kUlpOfOne = 0x1p-23;  // the float gap in [1, 2)

Interval Of(double low, double high) { return Interval::Bounds(low, high); }

// ---- Construction, flags, Contains ------------------------------------------------------------

TEST(IntervalTest, IsATriviallyCopyableValueOfTwoDoublesAndFlags) {
  static_assert(std::is_trivially_copyable_v<Interval>);
  static_assert(std::is_trivially_default_constructible_v<Interval>);
  EXPECT_LE(sizeof(Interval), 3 * sizeof(double));
}

TEST(IntervalTest, ExactHoldsAFloatAsAPoint) {
  const Interval x = Interval::Exact(0.75);
  EXPECT_EQ(x.lo(), 0.75);
  EXPECT_EQ(x.hi(), 0.75);
  EXPECT_EQ(x.Width(), 0.0);
  EXPECT_FALSE(x.undefined());
  EXPECT_FALSE(x.may_be_nan());
}

TEST(IntervalTest, ValueInitialisedIsZero) {
  const Interval x{};
  EXPECT_EQ(x.lo(), 0.0);
  EXPECT_EQ(x.hi(), 0.0);
  EXPECT_FALSE(x.undefined());
}

TEST(IntervalTest, RoundedToFloatIsTheTwoNeighbouringFloats) {
  // 0.1 lies between the floats 0.099999994039535522 and 0.10000000149011612 (= 0.1f), one float
  // gap of [2^-4, 2^-3) apart: 2^-27, half an ULP each side of the float GLSL would store.
  const Interval x = Interval::RoundedToFloat(0.1);
  EXPECT_EQ(x.lo(), 0.099999994039535522);
  EXPECT_EQ(x.hi(), static_cast<double>(0.1f));
  EXPECT_EQ(x.Width(), 0x1p-27);
}

TEST(IntervalTest, RoundedToFloatMatchesNextafterOnRandomDoubles) {
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-160, 130);
  for (int i = 0; i < 100000; ++i) {
    const double value = std::ldexp(mantissa(random), exponent(random));
    float below = static_cast<float>(value);
    if (below > value) below = std::nextafter(below, -std::numeric_limits<float>::infinity());
    float above = static_cast<float>(value);
    if (above < value) above = std::nextafter(above, std::numeric_limits<float>::infinity());
    const Interval x = Interval::RoundedToFloat(value);
    // A band reaching into the denormal range also holds 0.
    const bool flushes = below < kMinNormal && above > -kMinNormal;
    ASSERT_EQ(x.lo(), flushes ? std::min<double>(below, 0) : below) << value;
    ASSERT_EQ(x.hi(), flushes ? std::max<double>(above, 0) : above) << value;
  }
}

/// Doubles over the whole range with the edges mixed in: 0, -0, denormals of float and double,
/// floats, the ends of FloatDown's fast range, the largest float, infinities and NaN.
double EdgeOrRandomDouble(std::mt19937_64& random) {
  static constexpr double kEdges[] = {0.0,
                                      -0.0,
                                      0x1p-149,
                                      0x1p-140,
                                      0x1p-1074,
                                      kMinNormal,
                                      0x1p-125,
                                      0x1p-125 - 0x1p-180,
                                      1.0,
                                      0.1,
                                      kMaxFloat,
                                      kMaxFloat - 0x1p80,
                                      kMaxFloat + 0x1p80,
                                      0x1p128,
                                      1e300,
                                      kInfinity,
                                      std::numeric_limits<double>::quiet_NaN()};
  std::uniform_int_distribution<int> pick(0, 3);
  std::uniform_int_distribution<std::size_t> edge(0, std::size(kEdges) - 1);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-160, 132);
  const double sign = pick(random) < 2 ? 1.0 : -1.0;
  switch (pick(random)) {
    case 0:
      return sign * kEdges[edge(random)];
    case 1:  // a float: products and sums of floats are often floats
      return static_cast<float>(std::ldexp(mantissa(random), exponent(random) % 120));
    default:
      return std::ldexp(mantissa(random), exponent(random));
  }
}

TEST(IntervalTest, FloatDownFastPathMatchesTheGeneralPath) {
  std::mt19937_64 random(20261213);
  for (int i = 0; i < 400000; ++i) {
    const double a = EdgeOrRandomDouble(random);
    const double b = i % 3 == 0 ? 0.0 : EdgeOrRandomDouble(random) * 0x1p-30;
    const internal::ExactSum sum = internal::TwoSum(a, b);
    for (const auto& [s, e] :
         {std::pair(sum.s, sum.e), std::pair(a, 0.0), std::pair(-sum.s, -sum.e)}) {
      const double fast = internal::FloatDown(s, e);
      const double general = internal::FloatDownGeneral(s, e);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(fast), std::bit_cast<std::uint64_t>(general))
          << std::hexfloat << s << " + " << e;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(internal::FloatUp(s, e)),
                std::bit_cast<std::uint64_t>(-internal::FloatDownGeneral(-s, -e)))
          << std::hexfloat << s << " + " << e;
    }
  }
}

TEST(IntervalTest, ADenormalAlsoHoldsZero) {
  // 1e-40 is below 2^-126: the GPU may flush it to 0.
  const Interval x = Interval::Exact(1e-40f);
  EXPECT_EQ(x.lo(), 0.0);
  EXPECT_EQ(x.hi(), static_cast<double>(1e-40f));
}

TEST(IntervalTest, ADenormalInputActsAsZero) {
  EXPECT_TRUE((Interval(1) / Interval::Exact(1e-40f)).undefined());
}

TEST(IntervalTest, ContainsItsEndsAndNothingBeyond) {
  const Interval x = Of(0.5, 0.75);
  EXPECT_TRUE(Contains(x, 0.5f));
  EXPECT_TRUE(Contains(x, 0.75f));
  EXPECT_FALSE(Contains(x, std::nextafter(0.5f, 0.0f)));
  EXPECT_FALSE(Contains(x, std::nextafter(0.75f, 1.0f)));
}

TEST(IntervalTest, ContainsNanOnlyWhereItMayBeNan) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(Contains(Interval(1), nan));
  EXPECT_TRUE(Contains(Interval::Undefined(), nan));
  EXPECT_TRUE(Contains(Interval::Undefined(), 12345.0f));
  EXPECT_TRUE(Contains(Of(1, kInfinity) - Of(1, kInfinity), nan));
}

TEST(IntervalTest, WidthAndMid) {
  const Interval x = Of(0.5, 1.5);
  EXPECT_EQ(x.Width(), 1.0);
  EXPECT_EQ(x.Mid(), 1.0);
  EXPECT_EQ(Interval::Undefined().Width(), kInfinity);
}

TEST(IntervalTest, UndefinedStaysUndefinedThroughLaterOperations) {
  const Interval undefined = Interval::Undefined();
  EXPECT_TRUE((undefined * Interval(0)).undefined());
  EXPECT_TRUE(Max(Interval(0), undefined).undefined());
  EXPECT_TRUE(Exp(-undefined).undefined());
  EXPECT_TRUE(Hull(Interval(1), undefined).undefined());
}

// ---- Arithmetic -------------------------------------------------------------------------------

/// Whether `a` and `b` are the same interval bit for bit (ends, -0 included, and flags).
bool SameInterval(const Interval& a, const Interval& b) {
  return std::bit_cast<std::uint64_t>(a.lo()) == std::bit_cast<std::uint64_t>(b.lo()) &&
         std::bit_cast<std::uint64_t>(a.hi()) == std::bit_cast<std::uint64_t>(b.hi()) &&
         a.undefined() == b.undefined() && a.may_be_nan() == b.may_be_nan();
}

/// An interval of two edge-or-random ends (NaN ends replaced by 1), half of them positive.
Interval EdgeOrRandomInterval(std::mt19937_64& random) {
  double low = EdgeOrRandomDouble(random);
  double high = EdgeOrRandomDouble(random);
  if (std::isnan(low)) low = 1;
  if (std::isnan(high)) high = 1;
  if (random() % 2 == 0) {
    low = std::fabs(low);
    high = std::fabs(high);
  }
  if (random() % 8 == 0) high = low;  // a point
  return Interval::Bounds(std::min(low, high), std::max(low, high));
}

TEST(IntervalArithmeticTest, ProductFastPathMatchesTheGeneralPath) {
  std::mt19937_64 random(31);
  int positive = 0;
  for (int i = 0; i < 200000; ++i) {
    const Interval a = EdgeOrRandomInterval(random);
    const Interval b = EdgeOrRandomInterval(random);
    if (a.lo() > 0 && b.lo() > 0) ++positive;
    ASSERT_TRUE(SameInterval(a * b, internal::ProductOfUnflagged(a, b)))
        << std::hexfloat << "[" << a.lo() << ", " << a.hi() << "] * [" << b.lo() << ", " << b.hi()
        << "]";
  }
  EXPECT_GT(positive, 20000);  // the fast path was exercised
}

TEST(IntervalArithmeticTest, AdditionWithAFloatSumIsExact) {
  const Interval sum = Interval(0.5) + Interval(0.25);
  EXPECT_EQ(sum.lo(), 0.75);
  EXPECT_EQ(sum.hi(), 0.75);
}

TEST(IntervalArithmeticTest, AdditionRoundsOutwardToTheNeighbouringFloats) {
  // 1 + 2^-30 lies between the floats 1 and 1 + 2^-23: one ULP, half an ULP each way.
  const Interval sum = Interval(1) + Interval(0x1p-30);
  EXPECT_EQ(sum.lo(), 1.0);
  EXPECT_EQ(sum.hi(), 1.0 + kUlpOfOne);
  EXPECT_EQ(sum.Width(), 2 * kCorrectlyRoundedUlps * kUlpOfOne);
}

TEST(IntervalArithmeticTest, SubtractionJustBelowAFloatRoundsDownPastIt) {
  // 1 - 2^-60 rounds to 1.0 in double, yet lies below 1: the floats around it are 1 - 2^-24, 1.
  const Interval difference = Interval(1) - Interval(0x1p-60);
  EXPECT_EQ(difference.lo(), 1.0 - 0x1p-24);
  EXPECT_EQ(difference.hi(), 1.0);
}

TEST(IntervalArithmeticTest, MultiplicationTakesTheExtremeCorners) {
  // [-1, 2] * [-3, 1]: corners 3, -1, -6, 2.
  const Interval product = Of(-1, 2) * Of(-3, 1);
  EXPECT_EQ(product.lo(), -6.0);
  EXPECT_EQ(product.hi(), 3.0);
}

TEST(IntervalArithmeticTest, SquareOfAnIntervalAcrossZeroIsNotNegative) {
  // x = [-1, 2]: x^2 = [0, 4], while x * x of two independent operands is [-2, 4].
  const Interval x = Of(-1, 2);
  EXPECT_EQ(Square(x).lo(), 0.0);
  EXPECT_EQ(Square(x).hi(), 4.0);
  EXPECT_EQ((x * x).lo(), -2.0);
  EXPECT_EQ((x * x).hi(), 4.0);
}

TEST(IntervalArithmeticTest, ProductOverflowReachesInfinity) {
  // 2^100 * 2^100 = 2^200: the largest float rounded toward zero, inf to nearest.
  const Interval product = Interval(0x1p100) * Interval(0x1p100);
  EXPECT_EQ(product.lo(), kMaxFloat);
  EXPECT_EQ(product.hi(), kInfinity);
  EXPECT_FALSE(product.undefined());
}

TEST(IntervalArithmeticTest, ProductInTheDenormalRangeAlsoHoldsZero) {
  // 1e-20 * 1e-20 = 1e-40 < 2^-126: flushed or not.
  const Interval product = Interval::Exact(1e-20f) * Interval::Exact(1e-20f);
  EXPECT_EQ(product.lo(), 0.0);
  EXPECT_GE(product.hi(), 1e-40);
}

TEST(IntervalArithmeticTest, InfinityMinusInfinityMayBeNanButIsDefined) {
  const Interval difference = Of(1, kInfinity) - Of(1, kInfinity);
  EXPECT_TRUE(difference.may_be_nan());
  EXPECT_FALSE(difference.undefined());
}

TEST(IntervalArithmeticTest, ZeroTimesInfinityMayBeNan) {
  EXPECT_TRUE((Of(0, 1) * Of(1, kInfinity)).may_be_nan());
}

TEST(IntervalArithmeticTest, DivisionOfOneByThreeSpansTwoAndAHalfUlpsEachSide) {
  // 1/3 in [2^-2, 2^-1), ULP u = 2^-25; floats there sit at 1/3 + (k + 1/3)u. Within 2.5u: from
  // k = -2 (1/3 - 5u/3 = 0.33333328366279602) to k = 2 (1/3 + 7u/3 = 0.33333340287208557), 4u wide.
  const double u = 0x1p-25;
  const Interval quotient = Interval(1) / Interval(3);
  EXPECT_EQ(quotient.lo(), 0.33333328366279602);
  EXPECT_EQ(quotient.hi(), 0.33333340287208557);
  EXPECT_GE(quotient.lo(), 1.0 / 3 - kDivisionUlps * u);
  EXPECT_LE(quotient.hi(), 1.0 / 3 + kDivisionUlps * u);
  EXPECT_EQ(quotient.Width(), 4 * u);
  EXPECT_TRUE(Contains(quotient, 1.0f / 3.0f));
}

TEST(IntervalArithmeticTest, DivisionByAnIntervalHoldingZeroIsUndefined) {
  EXPECT_TRUE((Interval(1) / Of(-1, 1)).undefined());
  EXPECT_TRUE((Interval(1) / Interval(0)).undefined());
}

TEST(IntervalArithmeticTest, DivisionByAHugeDivisorIsUnboundedButDefined) {
  // |b| = 2^127 > 2^126: GLSL requires nothing of the quotient.
  const Interval quotient = Interval(1) / Interval(0x1p127);
  EXPECT_FALSE(quotient.undefined());
  EXPECT_EQ(quotient.lo(), -kInfinity);
  EXPECT_EQ(quotient.hi(), kInfinity);
}

TEST(IntervalArithmeticTest, NegationAndAbsAreExact) {
  EXPECT_EQ((-Of(-1, 2)).lo(), -2.0);
  EXPECT_EQ((-Of(-1, 2)).hi(), 1.0);
  EXPECT_EQ(Abs(Of(-3, 2)).lo(), 0.0);
  EXPECT_EQ(Abs(Of(-3, 2)).hi(), 3.0);
  EXPECT_EQ(Abs(Of(-3, -2)).lo(), 2.0);
}

TEST(IntervalArithmeticTest, MinAndMaxAreExact) {
  // min([0, 2], [1, 3]) = [0, 2]; max = [1, 3].
  EXPECT_EQ(Min(Of(0, 2), Of(1, 3)).lo(), 0.0);
  EXPECT_EQ(Min(Of(0, 2), Of(1, 3)).hi(), 2.0);
  EXPECT_EQ(Max(Of(0, 2), Of(1, 3)).lo(), 1.0);
  EXPECT_EQ(Max(Of(0, 2), Of(1, 3)).hi(), 3.0);
}

TEST(IntervalArithmeticTest, ClampLimitsBothEnds) {
  const Interval clamped = Clamp(Of(-1, 2), Interval(0), Interval(1));
  EXPECT_EQ(clamped.lo(), 0.0);
  EXPECT_EQ(clamped.hi(), 1.0);
}

TEST(IntervalArithmeticTest, ClampWithMinAboveMaxIsUndefined) {
  EXPECT_TRUE(Clamp(Interval(0.5), Interval(1), Interval(0)).undefined());
  EXPECT_TRUE(Clamp(Interval(0.5), Of(0, 1), Of(0.5, 2)).undefined());  // min may exceed max
}

TEST(IntervalArithmeticTest, MixIsTheWeightedSum) {
  // mix(0, 4, 0.25) = 0 * 0.75 + 4 * 0.25 = 1, every step exact.
  const Interval mixed = Mix(Interval(0), Interval(4), Interval(0.25));
  EXPECT_EQ(mixed.lo(), 1.0);
  EXPECT_EQ(mixed.hi(), 1.0);
}

// ---- Functions with an error in ULPs ----------------------------------------------------------

TEST(IntervalFunctionTest, Exp2OfOneIsTwoWithinItsBound) {
  // 3 + 2|1| ULP plus llvmpipe's 0.5: 5.5 ULP of 2 (2^-22) = 11 floats below 2 (2^-23 apart),
  // 5 whole floats above.
  const Interval power = Exp2(Interval(1));
  EXPECT_EQ(power.lo(), 2.0 - 11 * 0x1p-23);
  EXPECT_EQ(power.hi(), 2.0 + 5 * 0x1p-22);
}

TEST(IntervalFunctionTest, ExpAdmitsLlvmpipesMeasuredErrorNearMinusPoint055) {
  // exp is exp2(x * log2(e)): at x = -0.055, |x log2 e| = 0.0793, so 3.66 ULP (2^-24 near 0.946)
  // besides the product's rounding, where exp's literal bound 3 + 2|x| is 3.11.
  const float x = -0.055f;
  const double exact = std::exp(static_cast<double>(x));
  const Interval band = Exp(Interval::Exact(x));
  for (float f = static_cast<float>(exact); f - exact <= 3.2 * 0x1p-24;
       f = std::nextafter(f, 2.0f)) {
    EXPECT_TRUE(Contains(band, f)) << f;
  }
  for (float f = static_cast<float>(exact); exact - f <= 3.2 * 0x1p-24;
       f = std::nextafter(f, 0.0f)) {
    EXPECT_TRUE(Contains(band, f)) << f;
  }
  // llvmpipe (Mesa 22.3.6, LLVM 15) returned 0.946485281 (2.23 ULP above).
  EXPECT_TRUE(Contains(band, 0.946485281f));
}

TEST(IntervalFunctionTest, ExpAndExp2AdmitLlvmpipesWorstMeasuredOutputs) {
  // Measured on llvmpipe (Mesa 22.3.6, LLVM 15): exp(-0.0505123138) = 0.950742424, 3.39 ULP off
  // (exp's literal bound 3.10); exp2(-0.0662597716) = 0.955111146, 3.39 ULP off (bound 3.13).
  EXPECT_TRUE(Contains(Exp(Interval::Exact(-0.0505123138f)), 0.950742424f));
  EXPECT_TRUE(Contains(Exp2(Interval::Exact(-0.0662597716f)), 0.955111146f));
}

TEST(IntervalFunctionTest, ExpUnderflowAdmitsZero) {
  // exp(-88) = 6.05e-39 < 2^-126; exp(-1e4 * 0.05) = exp(-500) far below any float.
  EXPECT_EQ(Exp(Interval(-88)).lo(), 0.0);
  EXPECT_EQ(Exp(Interval(-500)).lo(), 0.0);
  EXPECT_LT(Exp(Interval(-500)).hi(), kMinNormal);
}

TEST(IntervalFunctionTest, ExpOverflowReachesInfinityWithoutBeingUndefined) {
  // exp(100) = 2.7e43 > the largest float.
  const Interval power = Exp(Interval(100));
  EXPECT_EQ(power.hi(), kInfinity);
  EXPECT_FALSE(power.undefined());
}

TEST(IntervalFunctionTest, Log2InsideHalfToTwoHasAnAbsoluteError) {
  // log2(1) = 0 within 2^-21.
  const Interval logarithm = Log2(Interval(1));
  EXPECT_EQ(logarithm.lo(), -kLogAbsoluteError);
  EXPECT_EQ(logarithm.hi(), kLogAbsoluteError);
}

TEST(IntervalFunctionTest, Log2OutsideHalfToTwoHasThreeUlps) {
  // log2(8) = 3 within 3 ULP of 3 (2^-22).
  const Interval logarithm = Log2(Interval(8));
  EXPECT_EQ(logarithm.lo(), 3.0 - 3 * 0x1p-22);
  EXPECT_EQ(logarithm.hi(), 3.0 + 3 * 0x1p-22);
}

TEST(IntervalFunctionTest, LogHasTheBoundsOfLog2) {
  EXPECT_EQ(Log(Interval(1)).hi(), kLogAbsoluteError);
  EXPECT_TRUE(Contains(Log(Interval(4)), static_cast<float>(std::log(4.0))));
}

TEST(IntervalFunctionTest, LogOfZeroOrLessIsUndefined) {
  EXPECT_TRUE(Log2(Interval(0)).undefined());
  EXPECT_TRUE(Log2(Of(-1, 1)).undefined());
  EXPECT_TRUE(Log(Interval(-2)).undefined());
}

TEST(IntervalFunctionTest, InverseSqrtHasTwoUlps) {
  // inversesqrt(4) = 0.5 within 2 ULP of 0.5 (2 * 2^-24).
  const Interval root = InverseSqrt(Interval(4));
  EXPECT_EQ(root.lo(), 0.5 - 0x1p-23);
  EXPECT_EQ(root.hi(), 0.5 + 0x1p-23);
  EXPECT_TRUE(InverseSqrt(Interval(0)).undefined());
}

TEST(IntervalFunctionTest, SqrtInheritsFromTheReciprocalOfInverseSqrt) {
  // inversesqrt(4) = [0.5 - 2^-23, 0.5 + 2^-23]; 1 / that = [2 - 2^-21 + 2^-43, 2 + 2^-21 + ...],
  // then 2.5 ULP of 2 (2^-22): 2 -/+ 4.5 * 2^-22; the floats inside: 2 -/+ 2^-20.
  const Interval root = Sqrt(Interval(4));
  EXPECT_EQ(root.lo(), 2.0 - 0x1p-20);
  EXPECT_EQ(root.hi(), 2.0 + 0x1p-20);
}

TEST(IntervalFunctionTest, SqrtOfZeroIsZero) {
  EXPECT_EQ(Sqrt(Interval(0)).lo(), 0.0);
  EXPECT_EQ(Sqrt(Interval(0)).hi(), 0.0);
  EXPECT_FALSE(Sqrt(Interval(0)).undefined());
}

TEST(IntervalFunctionTest, SqrtOfANegativeValueIsUndefined) {
  EXPECT_TRUE(Sqrt(Interval(-1)).undefined());
  EXPECT_TRUE(Sqrt(Of(-0x1p-20, 1)).undefined());
}

TEST(IntervalFunctionTest, PowOfZeroToZeroIsUndefined) {
  // Shininess 0 where N.H clamps to 0: llvmpipe gives 0, other drivers 1.
  EXPECT_TRUE(Pow(Interval(0), Interval(0)).undefined());
}

TEST(IntervalFunctionTest, PowOfZeroTo128IsZero) {
  const Interval power = Pow(Max(Interval(0), Interval(-0.5)), Interval(128));
  EXPECT_FALSE(power.undefined());
  EXPECT_EQ(power.lo(), 0.0);
  EXPECT_EQ(power.hi(), 0.0);
}

TEST(IntervalFunctionTest, PowOfANegativeBaseIsUndefined) {
  EXPECT_TRUE(Pow(Interval(-0.5), Interval(2)).undefined());
  EXPECT_TRUE(Pow(Of(-0x1p-20, 1), Interval(2)).undefined());  // may be negative
}

TEST(IntervalFunctionTest, PowOfHalfTo200UnderflowsToZero) {
  // 0.5^200 = 6.2e-61: the float result is 0 or a denormal.
  const Interval power = Pow(Interval(0.5), Interval(200));
  EXPECT_FALSE(power.undefined());
  EXPECT_EQ(power.lo(), 0.0);
  EXPECT_LT(power.hi(), kMinNormal);
}

TEST(IntervalFunctionTest, PowOfAlmostOneToAMillionIsIllConditioned) {
  // x = 1 - 2^-23: log2 x = -1.7198e-7, known only within 2^-21 = 4.77e-7 (x in [0.5, 2]); times
  // 1e6: [-0.6488, 0.3049], so exp2 of it: [0.6378, 1.2353] around the exact 2^-0.17198 = 0.8876,
  // -28% / +39%.
  const Interval power = Pow(Interval::Exact(0.99999988f), Interval(1e6));
  EXPECT_FALSE(power.undefined());
  EXPECT_NEAR(power.lo(), 0.6378, 0.001);
  EXPECT_NEAR(power.hi(), 1.2353, 0.001);
  EXPECT_TRUE(Contains(power, static_cast<float>(std::pow(1.0 - 0x1p-23, 1e6))));
}

TEST(IntervalFunctionTest, PowBandGrowsWithTheExponent) {
  // A highlight cosine of 0.9 with shininess 1, 128, 2048: relative widths grow.
  const Interval x = Interval::Exact(0.9f);
  const auto relative_width = [&](double shininess) {
    const Interval power = Pow(x, Interval(shininess));
    return power.Width() / power.Mid();
  };
  EXPECT_LT(relative_width(1), relative_width(128));
  EXPECT_LT(relative_width(128), relative_width(2048));
}

TEST(IntervalFunctionTest, SmoothstepIsTheCubicBetweenTheEdges) {
  // t = 1/4: 0.25 * 0.25 * (3 - 0.5) = 0.15625.
  const Interval step = Smoothstep(Interval(0), Interval(4), Interval(1));
  EXPECT_TRUE(Contains(step, 0.15625f));
  EXPECT_LT(step.Width(), 1e-6);
}

TEST(IntervalFunctionTest, SmoothstepWithEqualEdgesIsUndefined) {
  EXPECT_TRUE(Smoothstep(Interval(1), Interval(1), Interval(0.5)).undefined());
  EXPECT_TRUE(Smoothstep(Interval(2), Interval(1), Interval(0.5)).undefined());
}

// ---- Vectors ----------------------------------------------------------------------------------

TEST(IntervalVectorTest, DotContainsTheFloatResultOfEverySummationOrder) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
  std::uniform_int_distribution<int> exponent(-12, 12);
  const auto draw = [&] { return std::ldexp(mantissa(random), exponent(random)); };
  for (int i = 0; i < 10000; ++i) {
    const glm::vec3 a(draw(), draw(), draw());
    const glm::vec3 b(draw(), draw(), draw());
    const IntervalVec3 ia(Interval::Exact(a.x), Interval::Exact(a.y), Interval::Exact(a.z));
    const IntervalVec3 ib(Interval::Exact(b.x), Interval::Exact(b.y), Interval::Exact(b.z));
    const Interval dot = Dot(ia, ib);
    const float p0 = a.x * b.x, p1 = a.y * b.y, p2 = a.z * b.z;
    const float orders[] = {(p0 + p1) + p2,
                            (p0 + p2) + p1,
                            (p1 + p2) + p0,
                            std::fma(a.z, b.z, std::fma(a.y, b.y, p0)),
                            std::fma(a.x, b.x, std::fma(a.y, b.y, p2)),
                            std::fma(a.y, b.y, std::fma(a.x, b.x, p2))};
    for (const float result : orders) ASSERT_TRUE(Contains(dot, result)) << i << " " << result;
    const double exact = static_cast<double>(a.x) * b.x + static_cast<double>(a.y) * b.y +
                         static_cast<double>(a.z) * b.z;
    ASSERT_LE(dot.lo(), exact);
    ASSERT_GE(dot.hi(), exact);
  }
}

TEST(IntervalVectorTest, DotOfAVectorWithItselfIsASumOfSquares) {
  // v = ([-1, 1], 0, 0): dot(v, v) = [0, 1]; with an independent copy it is [-1, 1].
  const IntervalVec3 v(Of(-1, 1), Interval(0), Interval(0));
  const IntervalVec3 copy = v;
  EXPECT_EQ(Dot(v, v).lo(), 0.0);
  EXPECT_EQ(DotSelf(v).lo(), 0.0);
  EXPECT_EQ(Dot(v, copy).lo(), -1.0);
  EXPECT_EQ(Dot(v, v).hi(), 1.0);
}

TEST(IntervalVectorTest, LengthIsTheSquareRootOfTheDot) {
  // sqrt(2*2 + 3*3 + 6*6) = 7.
  const Interval length = Length(IntervalVec3(Interval(2), Interval(3), Interval(6)));
  EXPECT_TRUE(Contains(length, 7.0f));
  EXPECT_LT(length.Width(), 10 * 0x1p-21);  // under 10 ULP of 7 (2^-21 in [4, 8))
}

TEST(IntervalVectorTest, NormalizeDividesByTheLength) {
  // (3, 0, 4) / 5.
  const IntervalVec3 unit = Normalize(IntervalVec3(Interval(3), Interval(0), Interval(4)));
  EXPECT_TRUE(Contains(unit.x, 0.6f));
  EXPECT_TRUE(Contains(unit.y, 0.0f));
  EXPECT_TRUE(Contains(unit.z, 0.8f));
  EXPECT_LT(unit.x.Width(), 1e-6);
}

TEST(IntervalVectorTest, NormalizeOfZeroIsUndefined) {
  EXPECT_TRUE(Normalize(IntervalVec3(Interval(0))).x.undefined());
}

TEST(IntervalVectorTest, NormalizeOfATinyVectorIsUndefined) {
  // 1e-20 squared is 1e-40, a denormal: the dot may flush to 0, and so the length.
  const IntervalVec3 tiny(Interval::Exact(1e-20f));
  EXPECT_EQ(DotSelf(tiny).lo(), 0.0);
  EXPECT_TRUE(Normalize(tiny).x.undefined());
}

TEST(IntervalVectorTest, NormalizeOfAHugeVectorIsUnbounded) {
  // 3e19 squared is 9e38 > the largest float: the dot overflows, the length may be inf, and a
  // division by |b| > 2^126 promises nothing.
  const IntervalVec3 huge(Interval::Exact(3e19f));
  EXPECT_EQ(DotSelf(huge).hi(), kInfinity);
  const Interval x = Normalize(huge).x;
  EXPECT_FALSE(x.undefined());
  EXPECT_EQ(x.Width(), kInfinity);
}

/// A float `steps` ULPs away from `x` (negative: down).
float StepFloat(float x, int steps) {
  for (int i = 0; i < std::abs(steps); ++i) {
    x = std::nextafter(x, steps > 0 ? std::numeric_limits<float>::infinity()
                                    : -std::numeric_limits<float>::infinity());
  }
  return x;
}

TEST(IntervalVectorTest, NormalizeContainsFloatResultsOverItsInputBox) {
  // Random boxes of a few hundred ULPs; at random floats v in each, normalize as a GPU may
  // compute it: the squares summed in each order, 1 / inversesqrt or sqrt, v / length or
  // v * inversesqrt, each inversesqrt and quotient also moved by up to 2 ULPs.
  std::mt19937 random(11);
  std::uniform_real_distribution<float> component(-2.0f, 2.0f);
  std::uniform_int_distribution<int> radius(0, 400);
  std::uniform_int_distribution<int> ulps(-2, 2);
  for (int box = 0; box < 2000; ++box) {
    glm::vec3 low, high;
    for (int i = 0; i < 3; ++i) {
      const float centre = component(random);
      low[i] = StepFloat(centre, -radius(random));
      high[i] = StepFloat(centre, radius(random));
    }
    const IntervalVec3 v(Of(low.x, high.x), Of(low.y, high.y), Of(low.z, high.z));
    const IntervalVec3 unit = Normalize(v);
    if (unit.x.undefined()) continue;
    for (int sample = 0; sample < 20; ++sample) {
      glm::vec3 p;
      for (int i = 0; i < 3; ++i) {
        p[i] = std::uniform_real_distribution<float>(low[i], high[i])(random);
      }
      const float orders[3] = {(p.x * p.x + p.y * p.y) + p.z * p.z,
                               (p.x * p.x + p.z * p.z) + p.y * p.y,
                               (p.y * p.y + p.z * p.z) + p.x * p.x};
      for (const float dot : orders) {
        const float inverse = StepFloat(1.0f / std::sqrt(dot), ulps(random));
        const float length = StepFloat(1.0f / inverse, ulps(random));
        for (int i = 0; i < 3; ++i) {
          const float divided = StepFloat(p[i] / length, ulps(random));
          const float multiplied = p[i] * inverse;
          ASSERT_TRUE(Contains(unit[i], divided)) << box << " " << i << " " << divided;
          ASSERT_TRUE(Contains(unit[i], multiplied)) << box << " " << i << " " << multiplied;
        }
      }
    }
  }
}

TEST(IntervalVectorTest, NormalizeIsTighterThanComponentwiseDivision) {
  // v = (0.6, 0, 0.8) +- e, e = 2^-16 far above the rounding: moving v_x moves the length the
  // same way. To first order the correlated x spans (1 - 0.36 + 0.48) e = 1.12 e against the
  // componentwise e + 0.6 (0.6 + 0.8) e = 1.84 e (ratio 0.61), z 0.84 e against 2.12 e (0.40).
  const double e = 0x1p-16;
  const IntervalVec3 v(Of(0.6 - e, 0.6 + e), Of(-e, e), Of(0.8 - e, 0.8 + e));
  const IntervalVec3 tight = Normalize(v);
  const IntervalVec3 loose = NormalizeComponentwise(v);
  EXPECT_TRUE(Contains(tight.x, 0.6f));
  EXPECT_TRUE(Contains(tight.z, 0.8f));
  EXPECT_LT(tight.x.Width(), 0.65 * loose.x.Width());
  EXPECT_LT(tight.z.Width(), 0.45 * loose.z.Width());
}

/// Whether `a` and `b` hold the same LengthRatio, bit for bit (an invalid one means nothing but
/// its flag).
bool SameLengthRatio(const internal::LengthRatio& a, const internal::LengthRatio& b) {
  if (!a.valid || !b.valid) return a.valid == b.valid;
  auto same = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  bool squares_same = true;
  for (int i = 0; i < 3; ++i) {
    squares_same = squares_same && same(a.squares[i].nearest, b.squares[i].nearest) &&
                   same(a.squares[i].farthest, b.squares[i].farthest);
  }
  return a.valid == b.valid && squares_same && same(a.near, b.near) && same(a.far, b.far) &&
         same(a.inverse_min, b.inverse_min) && same(a.quotient_low, b.quotient_low) &&
         same(a.quotient_high, b.quotient_high);
}

TEST(IntervalVectorTest, LengthRatioOfRemembersOnlyTheSameVector) {
  // A few vectors asked in random order (the cache holds two): each answer is the computed one,
  // also for vectors differing from a cached one in a single end, a flag or the sign of a zero.
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> component(-2.0, 2.0);
  std::uniform_real_distribution<double> width(0.0, 1e-5);
  std::vector<IntervalVec3> vectors;
  for (int i = 0; i < 6; ++i) {
    IntervalVec3 v;
    for (int c = 0; c < 3; ++c) {
      const double low = static_cast<float>(component(random));
      v[c] = Of(low, low + width(random));
    }
    vectors.push_back(v);
    IntervalVec3 moved = v;
    moved.y = Of(v.y.lo(), std::nextafter(static_cast<float>(v.y.hi()), 10.0f));
    vectors.push_back(moved);
    IntervalVec3 flagged = v;
    flagged.z = v.z / Of(-1, 1);  // undefined
    vectors.push_back(flagged);
  }
  vectors.push_back(IntervalVec3(Interval(0.0), Interval(1.0), Interval(0.0)));
  vectors.push_back(IntervalVec3(Interval::Exact(-0.0), Interval(1.0), Interval(0.0)));
  std::uniform_int_distribution<std::size_t> pick(0, vectors.size() - 1);
  for (int i = 0; i < 2000; ++i) {
    const IntervalVec3& v = vectors[pick(random)];
    ASSERT_TRUE(SameLengthRatio(internal::LengthRatioOf(v), internal::ComputeLengthRatio(v))) << i;
  }
}

TEST(IntervalVectorTest, NormalizeOfAnUnboundedComponentIsComponentwise) {
  const IntervalVec3 v(Of(1, kInfinity), Interval(0), Interval(0));
  const IntervalVec3 unit = Normalize(v);
  const IntervalVec3 loose = NormalizeComponentwise(v);
  EXPECT_EQ(unit.x.lo(), loose.x.lo());
  EXPECT_EQ(unit.x.hi(), loose.x.hi());
  EXPECT_EQ(unit.x.may_be_nan(), loose.x.may_be_nan());
}

TEST(IntervalVectorTest, DotWithUnitContainsFloatResultsOverItsInputBoxes) {
  // dot(a, normalize(v)) for random float a and v in random boxes, normalised and summed as a
  // GPU may (NormalizeContainsFloatResultsOverItsInputBox's variations, the products summed in
  // each order).
  std::mt19937 random(12);
  std::uniform_real_distribution<float> component(-2.0f, 2.0f);
  std::uniform_int_distribution<int> radius(0, 400);
  std::uniform_int_distribution<int> ulps(-2, 2);
  for (int box = 0; box < 2000; ++box) {
    glm::vec3 low, high, a_low, a_high;
    for (int i = 0; i < 3; ++i) {
      const float centre = component(random);
      low[i] = StepFloat(centre, -radius(random));
      high[i] = StepFloat(centre, radius(random));
      const float a_centre = component(random);
      a_low[i] = StepFloat(a_centre, -radius(random) / 4);
      a_high[i] = StepFloat(a_centre, radius(random) / 4);
    }
    const IntervalVec3 v(Of(low.x, high.x), Of(low.y, high.y), Of(low.z, high.z));
    const IntervalVec3 a(Of(a_low.x, a_high.x), Of(a_low.y, a_high.y), Of(a_low.z, a_high.z));
    const IntervalVec3 unit = Normalize(v);
    const Interval dot = DotWithUnit(a, v, unit);
    if (dot.undefined()) continue;
    for (int sample = 0; sample < 20; ++sample) {
      glm::vec3 p, q;
      for (int i = 0; i < 3; ++i) {
        p[i] = std::uniform_real_distribution<float>(low[i], high[i])(random);
        q[i] = std::uniform_real_distribution<float>(a_low[i], a_high[i])(random);
      }
      const float squares = (p.x * p.x + p.y * p.y) + p.z * p.z;
      const float length =
          StepFloat(1.0f / StepFloat(1.0f / std::sqrt(squares), ulps(random)), ulps(random));
      glm::vec3 n;
      for (int i = 0; i < 3; ++i) n[i] = StepFloat(p[i] / length, ulps(random));
      const float orders[3] = {(q.x * n.x + q.y * n.y) + q.z * n.z,
                               (q.x * n.x + q.z * n.z) + q.y * n.y,
                               (q.y * n.y + q.z * n.z) + q.x * n.x};
      for (const float result : orders) {
        ASSERT_TRUE(Contains(dot, result)) << box << " " << result;
      }
    }
  }
}

TEST(IntervalVectorTest, DotWithUnitSeesThatACosineNearOneBarelyMoves) {
  // a = (0.6, 0, 0.8), v = 2 a +- 2^-18: the cosine is 1 minus second-order terms, while the
  // naive dot adds each component's box.
  const double e = 0x1p-18;
  const IntervalVec3 a(Interval::Exact(0.6f), Interval(0), Interval::Exact(0.8f));
  const IntervalVec3 v(Of(1.2 - e, 1.2 + e), Of(-e, e), Of(1.6 - e, 1.6 + e));
  const IntervalVec3 unit = Normalize(v);
  const Interval tight = DotWithUnit(a, v, unit);
  const Interval naive = Dot(a, unit);
  EXPECT_TRUE(Contains(tight, 1.0f));
  EXPECT_LT(tight.Width(), 0.5 * naive.Width());
}

// ---- Comparisons and branches -----------------------------------------------------------------

TEST(IntervalDecisionTest, LessOfDisjointIntervalsIsDecided) {
  EXPECT_EQ(Less(Of(0, 1), Of(2, 3)), Decision::kTrue);
  EXPECT_EQ(Less(Of(2, 3), Of(0, 1)), Decision::kFalse);
  EXPECT_EQ(Less(Interval(1), Interval(1)), Decision::kFalse);
  EXPECT_EQ(LessEqual(Interval(1), Interval(1)), Decision::kTrue);
}

TEST(IntervalDecisionTest, LessOfOverlappingIntervalsIsEither) {
  EXPECT_EQ(Less(Of(0, 2), Of(1, 3)), Decision::kEither);
  EXPECT_EQ(Greater(Of(-0x1p-20, 0x1p-20), Interval(0)), Decision::kEither);  // N.L at 0
}

TEST(IntervalDecisionTest, EqualOfEqualPointsIsTrue) {
  EXPECT_EQ(Equal(Interval(0.5), Interval(0.5)), Decision::kTrue);
  EXPECT_EQ(Equal(Interval(-0.0), Interval(0)), Decision::kTrue);
  EXPECT_EQ(Equal(Interval(0.5), Interval(1)), Decision::kFalse);
  EXPECT_EQ(NotEqual(Interval(0.5), Interval(1)), Decision::kTrue);
}

TEST(IntervalDecisionTest, EqualOfAnIntervalHoldingTheValueIsEither) {
  EXPECT_EQ(Equal(Of(0, 1), Interval(0)), Decision::kEither);
}

TEST(IntervalDecisionTest, ComparisonWithAFlaggedIntervalIsEither) {
  EXPECT_EQ(Less(Interval::Undefined(), Interval(0)), Decision::kEither);
  EXPECT_EQ(Equal(Interval::Undefined(), Interval(0)), Decision::kEither);
}

TEST(IntervalDecisionTest, SelectTakesTheDecidedBranch) {
  EXPECT_EQ(Select(Decision::kTrue, Interval(1), Interval(2)).lo(), 1.0);
  EXPECT_EQ(Select(Decision::kFalse, Interval(1), Interval(2)).lo(), 2.0);
  // The branch not taken may be undefined (pow(0, 0) where the diffuse gate is 0).
  EXPECT_FALSE(Select(Decision::kTrue, Interval(0), Interval::Undefined()).undefined());
}

TEST(IntervalDecisionTest, SelectOfEitherIsTheUnionOfBothBranches) {
  const Interval either = Select(Decision::kEither, Interval(1), Of(2, 3));
  EXPECT_EQ(either.lo(), 1.0);
  EXPECT_EQ(either.hi(), 3.0);
  EXPECT_TRUE(Select(Decision::kEither, Interval(0), Interval::Undefined()).undefined());
}

TEST(IntervalDecisionTest, SelectOfEitherIsMarkedUndecided) {
  EXPECT_TRUE(Select(Decision::kEither, Interval(1), Of(2, 3)).undecided());
  EXPECT_FALSE(Select(Decision::kTrue, Interval(1), Of(2, 3)).undecided());
  EXPECT_FALSE(Interval(1).undecided());
}

TEST(IntervalDecisionTest, TheUndecidedFlagPassesThroughEveryOperationAndBoundsNothing) {
  const Interval either = Select(Decision::kEither, Of(0.5, 0.75), Of(1, 2));
  const Interval plain = Of(0.5, 2);
  const Interval results[] = {-either,
                              either + Interval(1),
                              Interval(2) * either,
                              Interval(1) / either,
                              Min(either, Interval(0)),
                              Max(Interval(3), either),
                              Abs(either),
                              Square(either),
                              Sqrt(either),
                              InverseSqrt(either),
                              Exp(either),
                              Log2(either),
                              Pow(Interval(2), either),
                              Clamp(Interval(0), either, Interval(5)),
                              Smoothstep(Interval(0), Interval(4), either),
                              Hull(Interval(9), either),
                              Intersect(plain, either),
                              SumInAnyOrder(Interval(1), Interval(2), either),
                              Dot(IntervalVec3(either, Interval(0), Interval(0)),
                                  IntervalVec3(Interval(1), Interval(0), Interval(0))),
                              Normalize(IntervalVec3(either, Of(1, 2), Interval(1))).y,
                              Select(Decision::kTrue, either, Interval(0))};
  for (std::size_t i = 0; i < std::size(results); ++i) EXPECT_TRUE(results[i].undecided()) << i;
  // The ends are those of the same operation on an unmarked operand.
  const Interval sum = either + Interval(1);
  const Interval plain_sum = Of(0.5, 2) + Interval(1);
  EXPECT_EQ(sum.lo(), plain_sum.lo());
  EXPECT_EQ(sum.hi(), plain_sum.hi());
  EXPECT_FALSE(sum.undefined());
  EXPECT_FALSE(sum.may_be_nan());
}

TEST(IntervalDecisionTest, WithoutUndecidedDropsOnlyTheUndecidedFlag) {
  const Interval either = Select(Decision::kEither, Interval(0), Interval::Undefined());
  const Interval input = WithoutUndecided(either);
  EXPECT_FALSE(input.undecided());
  EXPECT_TRUE(input.undefined());
  EXPECT_TRUE(input.may_be_nan());
}

TEST(IntervalDecisionTest, SelectLogCountsTheUndecidedSelectsInOrderAndForcesTheFirst) {
  // Choices 0b01, count 1: the first undecided select takes if_true, the second the hull.
  SelectLog log(BranchChoices{.choices = 1u, .count = 1});
  EXPECT_EQ(Select(Decision::kTrue, Interval(1), Interval(2), &log).lo(), 1.0);  // decided
  EXPECT_EQ(log.met(), 0);
  const Interval forced = Select(Decision::kEither, Interval(1), Interval(2), &log);
  EXPECT_EQ(forced.lo(), 1.0);
  EXPECT_EQ(forced.hi(), 1.0);
  EXPECT_TRUE(forced.undecided());
  const Interval hull = Select(Decision::kEither, Interval(1), Interval(2), &log);
  EXPECT_EQ(hull.lo(), 1.0);
  EXPECT_EQ(hull.hi(), 2.0);
  EXPECT_TRUE(hull.undecided());
  EXPECT_EQ(log.met(), 2);
}

TEST(IntervalDecisionTest, AForcedFalseChoiceTakesTheOtherBranch) {
  SelectLog log(BranchChoices{.choices = 0u, .count = 1});
  const Interval forced = Select(Decision::kEither, Interval(1), Interval(2), &log);
  EXPECT_EQ(forced.lo(), 2.0);
  EXPECT_EQ(forced.hi(), 2.0);
}

// ---- lighting.h's templates on intervals ------------------------------------------------------

IntervalVec3 Exactly(const glm::vec3& v) {
  return IntervalVec3(Interval::Exact(v.x), Interval::Exact(v.y), Interval::Exact(v.z));
}

TEST(IntervalLightingTest, LambertDiffuseBandContainsTheDoubleValue) {
  // The double reference on the same float inputs: (0, 0, 1) . (0, 0.6f, 0.8f) = 0.8f.
  const glm::vec3 normal(0, 0, 1);
  const glm::vec3 light(0, 0.6f, 0.8f);
  const Interval diffuse = LambertDiffuse(Exactly(normal), Exactly(light));
  const double reference = LambertDiffuse(glm::dvec3(normal), glm::dvec3(light));
  EXPECT_LE(diffuse.lo(), reference);
  EXPECT_GE(diffuse.hi(), reference);
  EXPECT_LT(diffuse.Width(), 1e-6);
}

TEST(IntervalLightingTest, BlinnPhongSpecularBandContainsTheDoubleValue) {
  // N = normalize(1, 2, 3), H = normalize(L + V) with L = (0.3, 0.4, 0.8), V = (0, 0, 1).
  const glm::vec3 n(1, 2, 3), l(0.3f, 0.4f, 0.8f), v(0, 0, 1);
  const Interval specular =
      BlinnPhongSpecular(Normalize(Exactly(n)), Normalize(Exactly(l) + Exactly(v)), Interval(16));
  const double reference =
      BlinnPhongSpecular(Normalize(glm::dvec3(n)), Normalize(glm::dvec3(l) + glm::dvec3(v)), 16.0);
  EXPECT_LE(specular.lo(), reference);
  EXPECT_GE(specular.hi(), reference);
  // N.H = 0.93 is known to about 1e-6 relative after two normalizations; to the 16th power, 1.6e-5
  // each side, and log2's 2^-21 times 16, another 5e-6 (of 0.31): under 1e-4 of it in all.
  EXPECT_LT(specular.Width(), 1e-4 * reference);
}

TEST(IntervalLightingTest, FogBandContainsTheDoubleValue) {
  // The inputs of FogDensitiesRiseBelowTheirLayersAndAreNotSaturated in lighting_test.cc, as
  // floats.
  const glm::vec4 color(1, 0.5f, 0, 1), fog_color(0.5f);
  const glm::vec<4, Interval> band =
      Fog(glm::vec<4, Interval>(color), glm::vec<4, Interval>(fog_color), Interval::Exact(0.1f),
          Interval(-1));
  const glm::dvec4 reference =
      Fog(glm::dvec4(color), glm::dvec4(fog_color), static_cast<double>(0.1f), -1.0);
  for (glm::length_t i = 0; i < 4; ++i) {
    EXPECT_LE(band[i].lo(), reference[i]) << i;
    EXPECT_GE(band[i].hi(), reference[i]) << i;
    EXPECT_LT(band[i].Width(), 1e-5) << i;
  }
}

}  // namespace
}  // namespace shadecheck::reference
