// An interval scalar for the lighting templates of reference/lighting.h: a value is the set of
// floats a conforming GLSL implementation may return for it, kept as [lo, hi] in double (both ends
// are floats or infinities) plus flags. Each operation maps its input intervals to every result
// GLSL 4.60 section 4.7.1 allows (the table in docs/numerics.md): the exact result range,
// evaluated in double and enclosed outward, widened by the operation's error in float ULPs, its
// ends then rounded to floats. This is the dEQP builtin-precision approach (tcuInterval) applied
// to whole lighting formulas.
//
// Rules that hold for every operation:
// - `undefined`: some value in the inputs makes GLSL call the result undefined (pow(x < 0, y),
//   pow(0, y <= 0), log of x <= 0, sqrt of x < 0, inversesqrt of x <= 0, division by an interval
//   holding 0, smoothstep with edge0 >= edge1, clamp with minVal > maxVal). An undefined interval
//   is unbounded, may be NaN and stays undefined through every later operation.
// - `may_be_nan`: the result may be NaN without being undefined (inf - inf, 0 * inf, a division
//   by |b| outside [2^-126, 2^126], where GLSL requires nothing). GLSL need not propagate a NaN, so
//   such an interval is unbounded too, and so is anything computed from it.
// - Denormals may be flushed to zero anywhere: an interval reaching into the float denormal range
//   (-2^-126, 2^-126) also holds 0, so a denormal input acts as 0 as well.
// - a * b + c is covered whether the GPU fuses it or not (outward rounding of the product only
//   widens), so every template written with + and * also admits FMA.
// - Comparisons answer kTrue, kFalse or kEither; Select of kEither is the hull of both branches,
//   or one of them when the evaluation's SelectLog forces it: the rasteriser evaluates an
//   ambiguous pixel once per combination of branches, and its band is the union of those bands
//   (not their hull). There is deliberately no bool operator< or operator==: a branch on an
//   interval must go through Select.
// - `undecided`: a Select of kEither took part in the value (it is the hull of both branches, or
//   a forced one). It bounds nothing, and every operation carries it from its operands to its
//   result, so a band says itself whether it allows both branches of some comparison (an
//   ambiguous pixel). Comparisons do not carry it: a decided comparison of an undecided value
//   decides the same for every branch it came from.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include <glm/glm.hpp>

namespace shadecheck::reference {

// GLSL 4.60 section 4.7.1 error bounds for float (highp) results, in float ULPs of the result
// unless noted. + - * are correctly rounded: that is realised exactly by rounding the exact result
// outward to the floats either side of it, which also admits the directed rounding that the
// "rounding mode within 1 ULP" clause allows.

/// + - *: correctly rounded (half an ULP from round-to-nearest; done by outward rounding).
inline constexpr double kCorrectlyRoundedUlps = 0.5;
/// a / b: 2.5 ULP while |b| lies in [kDivisorMin, kDivisorMax].
inline constexpr double kDivisionUlps = 2.5;
/// Smallest |b| for which a / b keeps kDivisionUlps; below it GLSL requires nothing.
inline constexpr double kDivisorMin = 0x1p-126;
/// Largest |b| for which a / b keeps kDivisionUlps; above it GLSL requires nothing.
inline constexpr double kDivisorMax = 0x1p126;
/// exp2(x): (3 + 2|x|) ULP, the constant part.
inline constexpr double kExp2Ulps = 3.0;
/// exp2(x): (3 + 2|x|) ULP, the part per unit of |x|.
inline constexpr double kExp2UlpsPerUnit = 2.0;
/// exp2(x): an allowance beyond GLSL's bound for llvmpipe, not a GLSL rule. llvmpipe reduces the
/// argument as f = x - floor(x) in float; for x in (-0.2, 0) rounding f (in [0.8, 1)) costs up to
/// 0.35 ULP of the result on top of its polynomial's error, which then exceeds GLSL's bound
/// (docs/numerics.md gives the values it returns there).
inline constexpr double kExp2ArgumentReductionUlps = 0.5;
/// |x| counted in exp2's error at most: beyond 150 the float result is 0 or inf anyway, and the
/// literal bound's growth on a denormal result has no meaning (llvmpipe clamps x to [-127, 129]).
inline constexpr double kExp2ArgumentCap = 150.0;
/// log(x), log2(x): 3 ULP for x outside [kLogAbsoluteLow, kLogAbsoluteHigh].
inline constexpr double kLogUlps = 3.0;
/// log(x), log2(x): absolute error 2^-21 for x inside [kLogAbsoluteLow, kLogAbsoluteHigh].
inline constexpr double kLogAbsoluteError = 0x1p-21;
/// Lower end of the range where log's error is absolute.
inline constexpr double kLogAbsoluteLow = 0.5;
/// Upper end of the range where log's error is absolute.
inline constexpr double kLogAbsoluteHigh = 2.0;
/// inversesqrt(x): 2 ULP (sqrt inherits 1.0 / inversesqrt(x): this, then kDivisionUlps).
inline constexpr double kInverseSqrtUlps = 2.0;
/// Relative error allowed for the double evaluation of exp2, log, log2, sqrt and division
/// (glibc's are within 1 double ULP, 2^-52; this is 4 of them).
inline constexpr double kDoubleEvalError = 0x1p-50;

/// The answer of a comparison between intervals: true for every pair of values, false for every
/// pair, or either (the GPU may take both branches: Select unions them).
enum class Decision : std::uint8_t { kTrue, kFalse, kEither };

class Interval;
namespace internal {
struct IntervalAccess;
}  // namespace internal

// The operations the templates find by argument-dependent lookup (declared ahead for the hidden
// friends below).
inline Interval Sqrt(const Interval& x);
inline Interval Pow(const Interval& x, const Interval& y);
inline Interval Exp(const Interval& x);
inline Interval Min(const Interval& a, const Interval& b);
inline Interval Max(const Interval& a, const Interval& b);
inline Interval Abs(const Interval& x);

/// Every float a conforming GPU may produce for one scalar: [lo, hi], both floats or infinities.
class Interval {
 public:
  /// Trivial, as a double: Interval() and Interval{} are [0, 0], `Interval x;` is indeterminate
  /// (glm keeps vector components in unions, which need a trivial default constructor).
  constexpr Interval() = default;
  /// As Exact; lets the templates write T(0).
  constexpr explicit Interval(double value);

  /// A float input (a point); a double that is not a float is enclosed as by RoundedToFloat.
  static constexpr Interval Exact(double value);
  /// A double result stored as float: the floats either side of `value` (half an ULP each side).
  static constexpr Interval RoundedToFloat(double value);
  /// Every float in [low, high] (low <= high), ends rounded outward to floats.
  static constexpr Interval Bounds(double low, double high);
  /// A result GLSL leaves undefined.
  static constexpr Interval Undefined();

  /// Lowest possible value (-inf when unbounded below).
  constexpr double lo() const { return lo_; }
  /// Highest possible value (+inf when unbounded above).
  constexpr double hi() const { return hi_; }
  /// Whether GLSL leaves the result undefined for some of the inputs.
  constexpr bool undefined() const { return (flags_ & kUndefinedFlag) != 0; }
  /// Whether the GPU may produce NaN (also true of an undefined interval).
  constexpr bool may_be_nan() const { return (flags_ & kMayBeNanFlag) != 0; }
  /// Whether an undecided comparison took part in the value: a Select of Decision::kEither made
  /// it or one of its operands. Unlike undefined and may_be_nan it bounds nothing: the interval
  /// holds every value all the same, and the operations carry the flag from their operands.
  constexpr bool undecided() const { return (flags_ & kUndecidedFlag) != 0; }
  /// hi - lo; +inf when unbounded.
  constexpr double Width() const { return hi_ - lo_; }
  /// (lo + hi) / 2; NaN when unbounded both ways.
  constexpr double Mid() const { return 0.5 * lo_ + 0.5 * hi_; }

 private:
  friend struct internal::IntervalAccess;
  static constexpr std::uint8_t kUndefinedFlag = 1;
  static constexpr std::uint8_t kMayBeNanFlag = 2;
  static constexpr std::uint8_t kUndecidedFlag = 4;
  // The flags that say something of the values (the operations' early returns test these).
  static constexpr std::uint8_t kValueFlags = kUndefinedFlag | kMayBeNanFlag;

  constexpr Interval(double low, double high, std::uint8_t flags)
      : lo_(low), hi_(high), flags_(flags) {}

  // Lower-case hooks for lighting.h's `using std::sqrt; sqrt(x)`: hidden friends, found only by
  // argument-dependent lookup, so they never hide std::sqrt from code in this namespace.
  friend Interval sqrt(const Interval& x) { return Sqrt(x); }
  friend Interval pow(const Interval& x, const Interval& y) { return Pow(x, y); }
  friend Interval exp(const Interval& x) { return Exp(x); }
  friend Interval min(const Interval& a, const Interval& b) { return Min(a, b); }
  friend Interval max(const Interval& a, const Interval& b) { return Max(a, b); }
  friend Interval abs(const Interval& x) { return Abs(x); }

  double lo_;
  double hi_;
  std::uint8_t flags_;
};

/// Three interval components, with glm's component-wise operators.
using IntervalVec3 = glm::vec<3, Interval>;

namespace internal {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kMaxFloat = std::numeric_limits<float>::max();
inline constexpr double kMinNormalFloat = std::numeric_limits<float>::min();           // 2^-126
inline constexpr double kMinDenormalFloat = std::numeric_limits<float>::denorm_min();  // 2^-149

/// Builds intervals for the operations, which keep the invariants themselves.
struct IntervalAccess {
  static constexpr Interval Make(double low, double high, std::uint8_t flags = 0) {
    return Interval(low, high, flags);
  }
  /// The value flags (undefined, may be NaN), without the undecided one.
  static constexpr std::uint8_t Flags(const Interval& x) {
    return static_cast<std::uint8_t>(x.flags_ & Interval::kValueFlags);
  }
  static constexpr std::uint8_t Flags(const Interval& a, const Interval& b) {
    return static_cast<std::uint8_t>((a.flags_ | b.flags_) & Interval::kValueFlags);
  }
  /// Every flag, the undecided one included (for results that keep their operands' flags).
  static constexpr std::uint8_t AllFlags(const Interval& x) { return x.flags_; }
  static constexpr std::uint8_t AllFlags(const Interval& a, const Interval& b) {
    return static_cast<std::uint8_t>(a.flags_ | b.flags_);
  }
  /// `result` with the undecided flag added where one of `operands` has it.
  template <typename... Operands>
  static constexpr Interval Marked(const Interval& result, const Operands&... operands) {
    const auto undecided =
        static_cast<std::uint8_t>((operands.flags_ | ...) & Interval::kUndecidedFlag);
    return Interval(result.lo_, result.hi_, static_cast<std::uint8_t>(result.flags_ | undecided));
  }
  /// `x` marked undecided.
  static constexpr Interval Undecided(const Interval& x) {
    return Interval(x.lo_, x.hi_, static_cast<std::uint8_t>(x.flags_ | Interval::kUndecidedFlag));
  }
  /// `x` without the undecided flag.
  static constexpr Interval Decided(const Interval& x) {
    return Interval(x.lo_, x.hi_, static_cast<std::uint8_t>(x.flags_ & Interval::kValueFlags));
  }
  /// Unbounded, may be NaN, defined: what GLSL leaves unconstrained.
  static constexpr Interval Anything() {
    return Interval(-kInfinity, kInfinity, Interval::kMayBeNanFlag);
  }
  /// The result of an operation on flagged inputs: undefined stays undefined, else anything.
  static constexpr Interval Propagated(std::uint8_t flags) {
    return (flags & Interval::kUndefinedFlag) != 0 ? Interval::Undefined() : Anything();
  }
};

/// `result` with the undecided flag of `operands` (IntervalAccess::Marked): every operation's
/// result carries its operands' undecided flag.
template <typename... Operands>
constexpr Interval Marked(const Interval& result, const Operands&... operands) {
  return IntervalAccess::Marked(result, operands...);
}

/// `f` stepped down one float when `step` (branch-free: the float order as a signed integer
/// order, -0 just below +0). With `step`, f is not -inf.
constexpr float StepFloatDown(float f, bool step) {
  const auto bits = std::bit_cast<std::int32_t>(f);
  const std::int32_t order = bits ^ ((bits >> 31) & 0x7fffffff);
  const std::int32_t stepped = order - static_cast<std::int32_t>(step);
  return std::bit_cast<float>(stepped ^ ((stepped >> 31) & 0x7fffffff));
}

/// FloatDown for every s: through the nearest float, stepped down when above s + e.
constexpr double FloatDownGeneral(double s, double e = 0) {
  const float f = static_cast<float>(s);
  const double back = f;
  return StepFloatDown(f, (back > s) | ((back == s) & (e < 0)));
}

// FloatDown, FloatUp, TwoSum, Flushed, RoundedOutward and SumOfBounded are always inlined, so
// that an interval sum costs no call whatever GCC's inlining heuristics decide (their effect on
// bench/reference_bench: docs/performance.md, "In an earlier session").

/// Bit patterns of |s| for which FloatDown takes its fast path: [2^-125, largest float).
inline constexpr std::uint64_t kFloatDownFastLow = std::bit_cast<std::uint64_t>(0x1p-125);
/// See kFloatDownFastLow (exclusive).
inline constexpr std::uint64_t kFloatDownFastHigh = std::bit_cast<std::uint64_t>(kMaxFloat);
/// The double mantissa bits a float lacks (52 - 23).
inline constexpr int kDoubleOnlyMantissaBits = 29;

/// The largest float <= s + e, where e is the rounding error of the double s (0 when s is
/// exact, NaN when s is infinite; |e| <= half a double ULP of s); -inf and +inf stand for values
/// beyond the float range. Fast path for 2^-125 <= |s| < the largest float: t = s with the
/// mantissa bits a float lacks cleared is the float toward 0, s - t is exact (Sterbenz), and
/// (s - t) + e has the sign of s + e - t (a nonzero s - t is at least a double ULP of s, twice
/// |e|); below 0 the result is one float below t (-2^29 on the bits of a positive t, +2^29 on a
/// negative one's), never leaving the normal range. Every other s takes FloatDownGeneral; both
/// give the same float.
[[gnu::always_inline]] constexpr double FloatDown(double s, double e = 0) {
  const auto bits = std::bit_cast<std::uint64_t>(s);
  const std::uint64_t magnitude = bits & ~(std::uint64_t{1} << 63);
  if (magnitude - kFloatDownFastLow < kFloatDownFastHigh - kFloatDownFastLow) [[likely]] {
    const std::uint64_t mask = (std::uint64_t{1} << kDoubleOnlyMantissaBits) - 1;
    const std::uint64_t toward_zero = bits & ~mask;
    const double t = std::bit_cast<double>(toward_zero);
    const bool step = (s - t) + e < 0;
    const std::uint64_t one = mask + 1;
    const std::uint64_t stepped = (bits >> 63) != 0 ? toward_zero + one : toward_zero - one;
    return std::bit_cast<double>(step ? stepped : toward_zero);
  }
  return FloatDownGeneral(s, e);
}

/// The smallest float >= s + e, as FloatDown.
[[gnu::always_inline]] constexpr double FloatUp(double s, double e = 0) {
  return -FloatDown(-s, -e);
}

/// a + b = s + e exactly (Knuth's TwoSum).
struct ExactSum {
  double s;
  double e;
};
[[gnu::always_inline]] constexpr ExactSum TwoSum(double a, double b) {
  const double s = a + b;
  const double b_part = s - a;
  return {s, (a - (s - b_part)) + (b - b_part)};
}

/// The gap between floats at `magnitude` (>= 0, finite): 2^(e - 23) for a normal float of
/// exponent e, 2^-149 in the denormal range, 2^104 beyond the largest float.
inline double FloatUlp(double magnitude) {
  if (!(magnitude >= kMinNormalFloat)) return kMinDenormalFloat;
  const auto bits = std::bit_cast<std::uint64_t>(std::min(magnitude, kMaxFloat));
  return std::bit_cast<double>(((bits >> 52) - 23) << 52);
}

/// [low, high] with 0 added when it reaches into the float denormal range.
[[gnu::always_inline]] constexpr Interval Flushed(double low, double high) {
  if (low < kMinNormalFloat && high > -kMinNormalFloat) {
    low = std::min(low, 0.0);
    high = std::max(high, 0.0);
  }
  return IntervalAccess::Make(low, high);
}

/// A correctly rounded result whose exact range is [low.s + low.e, high.s + high.e].
[[gnu::always_inline]] constexpr Interval RoundedOutward(ExactSum low, ExactSum high) {
  return Flushed(FloatDown(low.s, low.e), FloatUp(high.s, high.e));
}

/// Every float within `ulps` float ULPs (or `absolute`, whichever is larger) of [low, high], the
/// exact range as evaluated in double (to within kDoubleEvalError). The ULP is that of the larger
/// end; with one end infinite, that of twice the finite end (the next binade, where the ULP at
/// most doubles; farther points stay farther). Ends beyond the float range become infinite.
inline Interval WithError(double low, double high, double ulps, double absolute = 0) {
  const bool low_finite = std::isfinite(low);
  const bool high_finite = std::isfinite(high);
  double magnitude = 0;
  if (low_finite && high_finite) {
    magnitude = std::max(std::fabs(low), std::fabs(high));
  } else if (low_finite) {
    magnitude = 2 * std::fabs(low);
  } else if (high_finite) {
    magnitude = 2 * std::fabs(high);
  }
  const double error = std::max(ulps * FloatUlp(magnitude), absolute);
  if (low_finite) low -= error + std::fabs(low) * kDoubleEvalError;
  if (high_finite) high += error + std::fabs(high) * kDoubleEvalError;
  // Inward: every float the band admits is inside it.
  low = low < -kMaxFloat ? -kInfinity : FloatUp(low);
  high = high > kMaxFloat ? kInfinity : FloatDown(high);
  return Flushed(low, high);
}

/// a + b for operands that are not flagged and cannot meet as inf - inf.
[[gnu::always_inline]] constexpr Interval SumOfBounded(const Interval& a, const Interval& b) {
  return RoundedOutward(TwoSum(a.lo(), b.lo()), TwoSum(a.hi(), b.hi()));
}

/// `x` with its lower end raised to 0 (for functions whose values are never negative).
constexpr Interval NonNegative(const Interval& x) {
  return IntervalAccess::Make(std::max(x.lo(), 0.0), std::max(x.hi(), 0.0),
                              IntervalAccess::Flags(x));
}

/// log or log2 over x in [low, high] (low >= 0), `value_low`/`value_high` its exact ends: 3 ULP
/// where x may lie outside [0.5, 2], absolute 2^-21 where it may lie inside.
inline Interval LogBand(double low, double high, double value_low, double value_high) {
  const double ulps = (low < kLogAbsoluteLow || high > kLogAbsoluteHigh) ? kLogUlps : 0.0;
  const double absolute =
      (low <= kLogAbsoluteHigh && high >= kLogAbsoluteLow) ? kLogAbsoluteError : 0.0;
  return WithError(value_low, value_high, ulps, absolute);
}

}  // namespace internal

constexpr Interval Interval::Bounds(double low, double high) {
  if (low != low || high != high) return internal::IntervalAccess::Anything();
  return internal::Flushed(internal::FloatDown(low), internal::FloatUp(high));
}
constexpr Interval Interval::Exact(double value) { return Bounds(value, value); }
constexpr Interval Interval::RoundedToFloat(double value) { return Bounds(value, value); }
constexpr Interval Interval::Undefined() {
  return Interval(-internal::kInfinity, internal::kInfinity, kUndefinedFlag | kMayBeNanFlag);
}
constexpr Interval::Interval(double value) : Interval(Exact(value)) {}

/// log2(e) as the floats either side of it: an implementation may multiply by either.
inline constexpr Interval kLog2E = Interval::Bounds(std::numbers::log2e, std::numbers::log2e);

// ---- Exact operations -------------------------------------------------------------------------

/// -x, exact.
constexpr Interval operator-(const Interval& x) {
  return internal::IntervalAccess::Make(-x.hi(), -x.lo(), internal::IntervalAccess::AllFlags(x));
}

/// The union of two intervals (and of their flags).
constexpr Interval Hull(const Interval& a, const Interval& b) {
  return internal::IntervalAccess::Make(std::min(a.lo(), b.lo()), std::max(a.hi(), b.hi()),
                                        internal::IntervalAccess::AllFlags(a, b));
}

/// GLSL min, exact.
inline Interval Min(const Interval& a, const Interval& b) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(a, b))
    return internal::Marked(IntervalAccess::Propagated(flags), a, b);
  return internal::Marked(internal::Flushed(std::min(a.lo(), b.lo()), std::min(a.hi(), b.hi())), a,
                          b);
}

/// GLSL max, exact.
inline Interval Max(const Interval& a, const Interval& b) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(a, b))
    return internal::Marked(IntervalAccess::Propagated(flags), a, b);
  return internal::Marked(internal::Flushed(std::max(a.lo(), b.lo()), std::max(a.hi(), b.hi())), a,
                          b);
}

/// GLSL abs, exact.
inline Interval Abs(const Interval& x) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(x))
    return internal::Marked(IntervalAccess::Propagated(flags), x);
  if (x.lo() >= 0) return x;
  if (x.hi() <= 0) return -x;
  return internal::Marked(IntervalAccess::Make(0, std::max(-x.lo(), x.hi())), x);
}

/// GLSL clamp(x, min_value, max_value) = min(max(x, min_value), max_value); undefined where
/// min_value > max_value.
inline Interval Clamp(const Interval& x, const Interval& min_value, const Interval& max_value) {
  if (min_value.hi() > max_value.lo())
    return internal::Marked(Interval::Undefined(), x, min_value, max_value);
  return Min(Max(x, min_value), max_value);
}

// ---- Correctly rounded arithmetic -------------------------------------------------------------

/// a + b, correctly rounded.
inline Interval operator+(const Interval& a, const Interval& b) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(a, b))
    return internal::Marked(IntervalAccess::Propagated(flags), a, b);
  if (std::isnan(a.lo() + b.hi()) || std::isnan(a.hi() + b.lo())) {
    return internal::Marked(IntervalAccess::Anything(), a, b);  // inf - inf
  }
  return internal::Marked(internal::SumOfBounded(a, b), a, b);
}

/// a - b, correctly rounded.
inline Interval operator-(const Interval& a, const Interval& b) { return a + -b; }

namespace internal {

/// a * b for unflagged operands, from all four products of the ends (the general path).
inline Interval ProductOfUnflagged(const Interval& a, const Interval& b) {
  const double p0 = a.lo() * b.lo();
  const double p1 = a.lo() * b.hi();
  const double p2 = a.hi() * b.lo();
  const double p3 = a.hi() * b.hi();
  if (std::isnan(p0) || std::isnan(p1) || std::isnan(p2) || std::isnan(p3)) {
    return IntervalAccess::Anything();  // 0 * inf
  }
  return RoundedOutward({std::min(std::min(p0, p1), std::min(p2, p3)), 0},
                        {std::max(std::max(p0, p1), std::max(p2, p3)), 0});
}

}  // namespace internal

/// a * b, correctly rounded (the product of two floats is exact in double).
inline Interval operator*(const Interval& a, const Interval& b) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(a, b))
    return internal::Marked(IntervalAccess::Propagated(flags), a, b);
  if (a.lo() > 0 && b.lo() > 0) {
    // Both positive (the lighting's usual case), the same interval as ProductOfUnflagged: the
    // exact products grow with each end, so lo * lo and hi * hi are the extremes; no 0 meets an
    // infinity and no product is a -0 (or underflows: floats' products are exact in double).
    return internal::Marked(internal::RoundedOutward({a.lo() * b.lo(), 0}, {a.hi() * b.hi(), 0}), a,
                            b);
  }
  return internal::Marked(internal::ProductOfUnflagged(a, b), a, b);
}

/// x * x where both operands are the same value: never negative, tighter than x * x across 0.
inline Interval Square(const Interval& x) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(x))
    return internal::Marked(IntervalAccess::Propagated(flags), x);
  const double low = x.lo() * x.lo();
  const double high = x.hi() * x.hi();
  if (x.lo() >= 0) return internal::Marked(internal::RoundedOutward({low, 0}, {high, 0}), x);
  if (x.hi() <= 0) return internal::Marked(internal::RoundedOutward({high, 0}, {low, 0}), x);
  return internal::Marked(internal::RoundedOutward({0, 0}, {std::max(low, high), 0}), x);
}

// ---- Operations with an error in ULPs ---------------------------------------------------------

/// a / b within kDivisionUlps; undefined where b may be 0, anything where |b| may leave
/// [kDivisorMin, kDivisorMax].
inline Interval operator/(const Interval& a, const Interval& b) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(a, b))
    return internal::Marked(IntervalAccess::Propagated(flags), a, b);
  if (b.lo() <= 0 && b.hi() >= 0) return internal::Marked(Interval::Undefined(), a, b);
  const bool positive = b.lo() > 0;
  const double divisor_min = positive ? b.lo() : -b.hi();
  const double divisor_max = positive ? b.hi() : -b.lo();
  if (divisor_min < kDivisorMin || divisor_max > kDivisorMax)
    return internal::Marked(IntervalAccess::Anything(), a, b);
  const double q0 = a.lo() / b.lo();
  const double q1 = a.lo() / b.hi();
  const double q2 = a.hi() / b.lo();
  const double q3 = a.hi() / b.hi();
  return internal::Marked(
      internal::WithError(std::min(std::min(q0, q1), std::min(q2, q3)),
                          std::max(std::max(q0, q1), std::max(q2, q3)), kDivisionUlps),
      a, b);
}

/// GLSL exp2 within (3 + 2|x|) ULP (|x| counted up to kExp2ArgumentCap) plus
/// kExp2ArgumentReductionUlps; never negative.
inline Interval Exp2(const Interval& x) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(x))
    return internal::Marked(IntervalAccess::Propagated(flags), x);
  const double argument =
      std::min(std::max(std::fabs(x.lo()), std::fabs(x.hi())), kExp2ArgumentCap);
  return internal::Marked(
      internal::NonNegative(internal::WithError(
          std::exp2(x.lo()), std::exp2(x.hi()),
          kExp2Ulps + kExp2ArgumentReductionUlps + kExp2UlpsPerUnit * argument)),
      x);
}

/// GLSL exp, modelled as exp2(x * log2(e)) with exp2's bound, as llvmpipe computes it (a float
/// product by either float neighbour of log2(e)); exp's literal (3 + 2|x|) ULP would flake, as
/// llvmpipe's exp exceeds it where its exp2 does (kExp2ArgumentReductionUlps). The band contains
/// the literal one, as |x * log2(e)| > |x|.
inline Interval Exp(const Interval& x) { return Exp2(x * kLog2E); }

/// GLSL log2: 3 ULP outside [0.5, 2], absolute 2^-21 inside; undefined where x may be <= 0.
inline Interval Log2(const Interval& x) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(x))
    return internal::Marked(IntervalAccess::Propagated(flags), x);
  if (x.lo() <= 0) return internal::Marked(Interval::Undefined(), x);
  return internal::Marked(internal::LogBand(x.lo(), x.hi(), std::log2(x.lo()), std::log2(x.hi())),
                          x);
}

/// GLSL log (natural): as Log2's bounds; undefined where x may be <= 0.
inline Interval Log(const Interval& x) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(x))
    return internal::Marked(IntervalAccess::Propagated(flags), x);
  if (x.lo() <= 0) return internal::Marked(Interval::Undefined(), x);
  return internal::Marked(internal::LogBand(x.lo(), x.hi(), std::log(x.lo()), std::log(x.hi())), x);
}

/// GLSL inversesqrt within 2 ULP; undefined where x may be <= 0.
inline Interval InverseSqrt(const Interval& x) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(x))
    return internal::Marked(IntervalAccess::Propagated(flags), x);
  if (x.lo() <= 0) return internal::Marked(Interval::Undefined(), x);
  return internal::Marked(internal::NonNegative(internal::WithError(
                              1 / std::sqrt(x.hi()), 1 / std::sqrt(x.lo()), kInverseSqrtUlps)),
                          x);
}

/// GLSL sqrt, inherited from 1.0 / inversesqrt(x); sqrt(0) = 0, sqrt(inf) = inf; undefined where
/// x may be < 0.
inline Interval Sqrt(const Interval& x) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(x))
    return internal::Marked(IntervalAccess::Propagated(flags), x);
  if (x.lo() < 0) return internal::Marked(Interval::Undefined(), x);
  if (x.hi() == 0) return internal::Marked(Interval(), x);
  if (x.lo() == internal::kInfinity) return x;
  // The positive finite floats of x (a denormal one unflushed included), through 1 / inversesqrt:
  // there the reciprocal lies in [2^-64, 2^75], inside the division's range.
  const double low = std::max(x.lo(), internal::kMinDenormalFloat);
  const double high = std::min(x.hi(), internal::kMaxFloat);
  const Interval reciprocal =
      internal::WithError(1 / std::sqrt(high), 1 / std::sqrt(low), kInverseSqrtUlps);
  const Interval root =
      internal::WithError(1 / reciprocal.hi(), 1 / reciprocal.lo(), kDivisionUlps);
  return internal::Marked(IntervalAccess::Make(x.lo() == 0 ? 0.0 : root.lo(),
                                               x.hi() == internal::kInfinity ? x.hi() : root.hi()),
                          x);
}

/// GLSL pow, inherited from exp2(y * log2(x)); pow(0, y > 0) = 0 (llvmpipe forces it, the formula
/// tends to it); undefined where x may be < 0, or x may be 0 while y may be <= 0.
inline Interval Pow(const Interval& x, const Interval& y) {
  using internal::IntervalAccess;
  if (const auto flags = IntervalAccess::Flags(x, y))
    return internal::Marked(IntervalAccess::Propagated(flags), x, y);
  if (x.lo() < 0) return internal::Marked(Interval::Undefined(), x, y);
  const bool may_be_zero = x.lo() == 0;
  if (may_be_zero && y.lo() <= 0) return internal::Marked(Interval::Undefined(), x, y);
  if (x.hi() == 0) return internal::Marked(Interval(), x, y);
  // log2 over the positive floats of x; where x may be 0 (or a denormal) it reaches -inf.
  const Interval log2_x = internal::LogBand(
      x.lo(), x.hi(), may_be_zero ? -internal::kInfinity : std::log2(x.lo()), std::log2(x.hi()));
  const Interval result = Exp2(y * log2_x);
  return internal::Marked(may_be_zero ? Hull(result, Interval()) : result, x, y);
}

/// GLSL mix(x, y, a) = x * (1 - a) + y * a.
inline Interval Mix(const Interval& x, const Interval& y, const Interval& a) {
  return x * (Interval(1) - a) + y * a;
}

/// GLSL smoothstep: t = clamp((x - edge0) / (edge1 - edge0), 0, 1), then t * t * (3 - 2 * t);
/// undefined where edge0 >= edge1 may hold.
inline Interval Smoothstep(const Interval& edge0, const Interval& edge1, const Interval& x) {
  if (edge0.hi() >= edge1.lo()) return internal::Marked(Interval::Undefined(), edge0, edge1, x);
  const Interval t = Clamp((x - edge0) / (edge1 - edge0), Interval(0), Interval(1));
  return t * t * (Interval(3) - Interval(2) * t);
}

// ---- Vectors ----------------------------------------------------------------------------------

/// p + q + r in every order GLSL may sum them (the union of the three).
inline Interval SumInAnyOrder(const Interval& p, const Interval& q, const Interval& r) {
  using internal::IntervalAccess;
  const bool finite = std::isfinite(p.lo() + p.hi() + q.lo() + q.hi() + r.lo() + r.hi());
  if (IntervalAccess::Flags(p, q) != 0 || IntervalAccess::Flags(r) != 0 || !finite) {
    return Hull(Hull((p + q) + r, (p + r) + q), (q + r) + p);
  }
  // Finite, unflagged operands: a partial sum may overflow to one infinity, never meet the other.
  using internal::SumOfBounded;
  const Interval first = SumOfBounded(SumOfBounded(p, q), r);
  const Interval second = SumOfBounded(SumOfBounded(p, r), q);
  const Interval third = SumOfBounded(SumOfBounded(q, r), p);
  return internal::Marked(
      IntervalAccess::Make(std::min(std::min(first.lo(), second.lo()), third.lo()),
                           std::max(std::max(first.hi(), second.hi()), third.hi())),
      p, q, r);
}

/// dot(v, v) as a sum of squares (both operands the same value): never negative, and bounded
/// where the product of two independent intervals would not be.
inline Interval DotSelf(const IntervalVec3& v) {
  return SumInAnyOrder(Square(v.x), Square(v.y), Square(v.z));
}

/// GLSL dot: the sum of products in every order; the same object twice is DotSelf.
inline Interval Dot(const IntervalVec3& a, const IntervalVec3& b) {
  if (&a == &b) return DotSelf(a);
  return SumInAnyOrder(a.x * b.x, a.y * b.y, a.z * b.z);
}

/// GLSL length = sqrt(dot(v, v)).
inline Interval Length(const IntervalVec3& v) { return Sqrt(DotSelf(v)); }

/// v / length, `length` being Length(v) of the same v: Normalize's correlated form.
inline IntervalVec3 Normalize(const IntervalVec3& v);
inline IntervalVec3 DivideByOwnLength(const IntervalVec3& v, const Interval& /*length*/) {
  return Normalize(v);
}

/// v / length(v) evaluated operation by operation, each component's numerator independent of
/// the length: undefined where the length may be 0 (a zero vector, or one whose squares
/// underflow to denormals). Normalize's fallback.
inline IntervalVec3 NormalizeComponentwise(const IntervalVec3& v) {
  const Interval length = Length(v);
  return IntervalVec3(v.x / length, v.y / length, v.z / length);
}

namespace internal {

/// Bounds on dot(v, v) for the correlated forms below: inside them no partial sum is denormal
/// or infinite, a denormal square (flushed or not) moves the sum by under 2^-66 of it, and the
/// length lies well inside the division's [2^-126, 2^126].
inline constexpr double kCorrelatedSquaresMin = 0x1p-60;
/// See kCorrelatedSquaresMin.
inline constexpr double kCorrelatedSquaresMax = 0x1p60;
/// Relative slack for the double evaluation of the correlated forms' bounds (a few dozen double
/// roundings of 2^-53 each).
inline constexpr double kCorrelatedSlack = 0x1p-44;

/// Normalize takes the correlated form where some component's box is at least
/// sqrt(kCorrelatedBoxMin) = 2^-22 of |v| wide: below that the box hardly moves the result and
/// the operation-by-operation form, which rounds each operation to the neighbouring floats
/// rather than within an ULP of a moving exact value, is the tighter (both are sound).
inline constexpr double kCorrelatedBoxMin = 0x1p-44;

/// The squares of the value in [lo, hi] nearest 0 and farthest from it.
struct SquareRange {
  double nearest;
  double farthest;
};
inline SquareRange SquaresOf(const Interval& x) {
  const double low = x.lo() * x.lo();
  const double high = x.hi() * x.hi();
  const double nearest = (x.lo() <= 0 && x.hi() >= 0) ? 0.0 : std::min(low, high);
  return {nearest, std::max(low, high)};
}

/// What the correlated forms know of length(v) over a box of v: |v|^2 in [near, far] exactly,
/// and |v| / length in [quotient_low, quotient_high] for every v of the box (the GPU's dot, each
/// square and sum within one float ULP at its largest magnitude; inversesqrt within 2 ULP;
/// 1 / inversesqrt within 2.5 ULP). Computed with two square roots and a division: the
/// second-order bounds sqrt(1 + x) <= 1 + x / 2, sqrt(1 - x) >= 1 - x / 2 - x^2,
/// 1 / (1 + x) >= 1 - x and 1 / (1 - x) <= 1 + x + 2 x^2 (0 <= x <= 2^-10) replace the rest.
struct LengthRatio {
  bool valid = false;  // false: flagged or unbounded components, |v|^2 out of range, or wide
  SquareRange squares[3];
  double near = 0;
  double far = 0;
  double inverse_min = 0;  // 1 / sqrt(near)
  double quotient_low = 0;
  double quotient_high = 0;
};

/// The largest relative error LengthRatioOf's second-order bounds take.
inline constexpr double kLengthRatioRelativeMax = 0x1p-10;

inline LengthRatio ComputeLengthRatio(const IntervalVec3& v) {
  LengthRatio out;
  if (IntervalAccess::Flags(v.x, v.y) != 0 || IntervalAccess::Flags(v.z) != 0) return out;
  for (int i = 0; i < 3; ++i) {
    out.squares[i] = SquaresOf(v[i]);
    out.near += out.squares[i].nearest;
    out.far += out.squares[i].farthest;
  }
  // Not finite (an unbounded component) fails the test too.
  if (!(out.near >= kCorrelatedSquaresMin && out.far <= kCorrelatedSquaresMax)) return out;
  const double length_max = std::sqrt(out.far);
  out.inverse_min = 1 / std::sqrt(out.near);
  constexpr double kSlack = 1 + kCorrelatedSlack;
  // Both partial sums are at most |v|^2 (non-negative terms); denormal squares flushed or not.
  const double dot_error = FloatUlp(out.squares[0].farthest) + FloatUlp(out.squares[1].farthest) +
                           FloatUlp(out.squares[2].farthest) + 2 * FloatUlp(out.far * kSlack) +
                           3 * kMinNormalFloat;
  // The dot is |v|^2 (1 +- d).
  const double d = dot_error * out.inverse_min * out.inverse_min * kSlack;
  // inversesqrt r = dot^(-1/2) (1 +- r_rel): r <= (1 + d) / |v|min, 1 / r <= (1 + d) |v|max.
  const double r_rel = kInverseSqrtUlps * FloatUlp(out.inverse_min * (1 + d) * kSlack) *
                       length_max * (1 + d) * kSlack;
  // length = (1 / r)(1 +- l_rel), at most (1 + d)(1 + 2 r_rel)|v|max, at least
  // (1 - d)(1 - r_rel)|v|min.
  const double l_rel = kDivisionUlps * FloatUlp(length_max * (1 + d) * (1 + 2 * r_rel) * kSlack) *
                       out.inverse_min * (1 + 2 * d + 2 * r_rel) * kSlack;
  if (!(d <= kLengthRatioRelativeMax && r_rel <= kLengthRatioRelativeMax &&
        l_rel <= kLengthRatioRelativeMax)) {
    return out;
  }
  // length / |v| = sqrt(1 +- d) (1 +- l_rel) / (1 +- r_rel), and |v| / length its reciprocal.
  const double ratio_high = (1 + d / 2) * (1 + l_rel) * (1 + 2 * r_rel) * kSlack;
  const double ratio_low = (1 - d / 2 - d * d) * (1 - l_rel) * (1 - r_rel) * (1 - kCorrelatedSlack);
  const double below = 1 - ratio_low;
  out.quotient_low = (2 - ratio_high) * (1 - kCorrelatedSlack);
  out.quotient_high = (1 + below + 2 * below * below) * kSlack;
  out.valid = true;
  return out;
}

/// Whether `a` and `b` are the same interval bit for bit (ends and value flags; -0 is not 0).
inline bool SameBits(const Interval& a, const Interval& b) {
  return std::bit_cast<std::uint64_t>(a.lo()) == std::bit_cast<std::uint64_t>(b.lo()) &&
         std::bit_cast<std::uint64_t>(a.hi()) == std::bit_cast<std::uint64_t>(b.hi()) &&
         IntervalAccess::Flags(a) == IntervalAccess::Flags(b);
}

/// The last vectors ComputeLengthRatio ran on, on this thread, with their results: a fragment
/// asks for the same v in Normalize and in each DotWithUnit of its unit vector.
/// It stays a thread_local, unlike the undecided selects (SelectLog): it is a memo, so no caller
/// reads it and no result depends on it (LengthRatioOf gives what ComputeLengthRatio does).
/// Without it each of those calls would compute the ratio again, and explicit state would
/// thread a cache through every Normalize and DotWithUnit of the lighting templates, which the
/// double evaluation shares.
struct LengthRatioCache {
  /// Entries kept: a point light's fragment alternates between its light and half vectors.
  static constexpr int kEntries = 2;
  IntervalVec3 keys[kEntries];
  LengthRatio values[kEntries];  // invalid (never matched against) until filled
  int next = 0;
};
inline thread_local LengthRatioCache t_length_ratio_cache{};

/// ComputeLengthRatio(v), the cached result when v is bit for bit one of the last vectors (the
/// function depends on v's ends and value flags alone, so the result is the same).
inline LengthRatio LengthRatioOf(const IntervalVec3& v) {
  LengthRatioCache& cache = t_length_ratio_cache;
  for (int i = 0; i < LengthRatioCache::kEntries; ++i) {
    const IntervalVec3& key = cache.keys[i];
    if (SameBits(key.x, v.x) && SameBits(key.y, v.y) && SameBits(key.z, v.z) &&
        cache.values[i].valid) {
      return cache.values[i];
    }
  }
  const LengthRatio out = ComputeLengthRatio(v);
  cache.keys[cache.next] = v;
  cache.values[cache.next] = out;
  cache.next = (cache.next + 1) % LengthRatioCache::kEntries;
  return out;
}

/// The exact range end of c / sqrt(c * c + s) for c = `end` and s, the other squares' sum, in
/// [s_near, s_far]: the maximum (`upper`) or the minimum.
inline double UnitComponentAt(double end, double s_near, double s_far, bool upper) {
  if (end == 0) return 0.0;
  // c > 0: larger for smaller s; c < 0: larger (nearer 0) for larger s.
  const bool use_near = (end > 0) == upper;
  return end / std::sqrt(end * end + (use_near ? s_near : s_far));
}

}  // namespace internal

/// GLSL normalize = v / length(v) with the length computed from the same v (numerator and
/// denominator move together): component i is (v_i / |v|) / (length / |v|), the ratio shared by
/// the components (LengthRatioOf), then divided within 2.5 ULP. v_i / |v| increases with v_i
/// and, for v_i > 0, decreases with every other v_j^2 (increases for v_i < 0), so its exact
/// range over the box is at corners chosen per component. A box narrower than
/// kCorrelatedBoxMin and v outside LengthRatioOf's range (tiny, huge, unbounded or flagged)
/// take NormalizeComponentwise: undefined where the length may be 0.
inline IntervalVec3 Normalize(const IntervalVec3& v) {
  // The narrow test first: a narrow box skips LengthRatioOf's square roots.
  const double widest = std::max({v.x.Width(), v.y.Width(), v.z.Width()});
  const double near = internal::SquaresOf(v.x).nearest + internal::SquaresOf(v.y).nearest +
                      internal::SquaresOf(v.z).nearest;
  if (!(widest * widest >= internal::kCorrelatedBoxMin * near)) return NormalizeComponentwise(v);
  const internal::LengthRatio length = internal::LengthRatioOf(v);
  if (!length.valid) return NormalizeComponentwise(v);
  IntervalVec3 out;
  for (int i = 0; i < 3; ++i) {
    const internal::SquareRange& j = length.squares[(i + 1) % 3];
    const internal::SquareRange& k = length.squares[(i + 2) % 3];
    const double others_near = j.nearest + k.nearest;
    const double others_far = j.farthest + k.farthest;
    const double low = internal::UnitComponentAt(v[i].lo(), others_near, others_far, false);
    const double high = internal::UnitComponentAt(v[i].hi(), others_near, others_far, true);
    // Times |v| / length, then the quotient's 2.5 ULP (of its larger end; denormal quotients'
    // ULP is 2^-149).
    out[i] = internal::Marked(
        internal::WithError(std::min(low * length.quotient_low, low * length.quotient_high),
                            std::max(high * length.quotient_low, high * length.quotient_high),
                            kDivisionUlps, kDivisionUlps * internal::kMinDenormalFloat),
        v.x, v.y, v.z);
  }
  return out;
}

/// The values both of two enclosures of one result admit (each holds every possible result,
/// so their intersection does too); a flagged one gives the other.
inline Interval Intersect(const Interval& a, const Interval& b) {
  using internal::IntervalAccess;
  if (IntervalAccess::Flags(a) != 0) return internal::Marked(b, a);
  if (IntervalAccess::Flags(b) != 0) return internal::Marked(a, b);
  return internal::Marked(internal::Flushed(std::max(a.lo(), b.lo()), std::min(a.hi(), b.hi())), a,
                          b);
}

/// dot(a, unit) where `unit` is Normalize(source) of the same `source`: the naive Dot(a, unit)
/// intersected with a mean-value form. The exact h = a . source / |source| over the boxes of
/// `a` and `source` lies within its value at their centres plus each partial derivative's range
/// times the box's radius (dh/da_j = n_j, dh/dv_j = (a_j - h n_j) / |v|: where a is near
/// parallel to the source, moving the source barely moves the cosine, which a dot of
/// independent components cannot see). The GPU's result is (|v| / length) h plus the quotients'
/// 2.5 ULP times a, each product's and both sums' rounding (one float ULP at their largest
/// magnitude), denormals flushed. Outside LengthRatioOf's range it is the naive Dot.
inline Interval DotWithUnit(const IntervalVec3& a, const IntervalVec3& source,
                            const IntervalVec3& unit) {
  using internal::FloatUlp;
  using internal::IntervalAccess;
  // The centre's value first (used only where the form applies): its square root and divisions
  // then run while the naive dot is computed.
  double centre_a[3], centre_v[3];
  for (int i = 0; i < 3; ++i) {
    centre_a[i] = a[i].Mid();
    centre_v[i] = source[i].Mid();
  }
  const double centre_length =
      std::sqrt(centre_v[0] * centre_v[0] + centre_v[1] * centre_v[1] + centre_v[2] * centre_v[2]);
  double centre_products = 0;
  double centre_magnitude = 0;  // sum |a_i v_i| at the centre, for the double rounding
  for (int i = 0; i < 3; ++i) {
    centre_products += centre_a[i] * centre_v[i];
    centre_magnitude += std::fabs(centre_a[i] * centre_v[i]);
  }
  const double centre_value = centre_products / centre_length;
  double deviation = internal::kCorrelatedSlack * centre_magnitude / centre_length;
  // Marked with the source's flag too: the form below reads the source itself.
  const Interval naive = internal::Marked(Dot(a, unit), source.x, source.y, source.z);
  if (IntervalAccess::Flags(naive) != 0 || !std::isfinite(naive.Width())) return naive;
  const internal::LengthRatio length = internal::LengthRatioOf(source);
  if (!length.valid) return naive;
  double a_magnitude[3], n_magnitude[3];
  for (int i = 0; i < 3; ++i) {
    if (IntervalAccess::Flags(a[i], unit[i]) != 0) return naive;
    a_magnitude[i] = std::max(std::fabs(a[i].lo()), std::fabs(a[i].hi()));
    n_magnitude[i] = std::max(std::fabs(unit[i].lo()), std::fabs(unit[i].hi()));
    if (!(a_magnitude[i] <= 0x1p60)) return naive;
  }
  const double h_magnitude = std::max(std::fabs(naive.lo()), std::fabs(naive.hi()));
  double terms_magnitude = 0;  // sum |a_i n_i| at most
  double quotient_and_product_error = 0;
  for (int j = 0; j < 3; ++j) {
    const Interval& n = unit[j];
    const double p0 = naive.lo() * n.lo(), p1 = naive.lo() * n.hi();
    const double p2 = naive.hi() * n.lo(), p3 = naive.hi() * n.hi();
    const double product_low = std::min({p0, p1, p2, p3});
    const double product_high = std::max({p0, p1, p2, p3});
    const double numerator =
        std::max(std::fabs(a[j].lo() - product_high), std::fabs(a[j].hi() - product_low)) +
        internal::kCorrelatedSlack * (a_magnitude[j] + h_magnitude * n_magnitude[j]);
    deviation += n_magnitude[j] * 0.5 * a[j].Width() + numerator * length.inverse_min *
                                                           (1 + internal::kCorrelatedSlack) * 0.5 *
                                                           source[j].Width();
    const double term = n_magnitude[j] * a_magnitude[j];
    terms_magnitude += term;
    quotient_and_product_error +=
        kDivisionUlps * FloatUlp(n_magnitude[j]) * a_magnitude[j] + FloatUlp(term);
  }
  const double exact_low = centre_value - deviation;
  const double exact_high = centre_value + deviation;
  const double rounding = quotient_and_product_error +
                          2 * FloatUlp(terms_magnitude * (1 + internal::kCorrelatedSlack)) +
                          5 * internal::kMinNormalFloat;
  const double ratio_low = length.quotient_low;
  const double ratio_high = length.quotient_high;
  const double low = std::min(ratio_low * exact_low, ratio_high * exact_low) - rounding;
  const double high = std::max(ratio_low * exact_high, ratio_high * exact_high) + rounding;
  return Intersect(naive, internal::WithError(low, high, 0));
}

// ---- Comparisons and branches -----------------------------------------------------------------

/// a < b.
inline Decision Less(const Interval& a, const Interval& b) {
  if (internal::IntervalAccess::Flags(a, b) != 0) return Decision::kEither;
  if (a.hi() < b.lo()) return Decision::kTrue;
  if (a.lo() >= b.hi()) return Decision::kFalse;
  return Decision::kEither;
}

/// a <= b.
inline Decision LessEqual(const Interval& a, const Interval& b) {
  if (internal::IntervalAccess::Flags(a, b) != 0) return Decision::kEither;
  if (a.hi() <= b.lo()) return Decision::kTrue;
  if (a.lo() > b.hi()) return Decision::kFalse;
  return Decision::kEither;
}

/// a > b.
inline Decision Greater(const Interval& a, const Interval& b) { return Less(b, a); }

/// a >= b.
inline Decision GreaterEqual(const Interval& a, const Interval& b) { return LessEqual(b, a); }

/// a == b (-0 equals 0).
inline Decision Equal(const Interval& a, const Interval& b) {
  if (internal::IntervalAccess::Flags(a, b) != 0) return Decision::kEither;
  if (a.lo() == a.hi() && b.lo() == b.hi() && a.lo() == b.lo()) return Decision::kTrue;
  if (a.hi() < b.lo() || b.hi() < a.lo()) return Decision::kFalse;
  return Decision::kEither;
}

/// a != b.
inline Decision NotEqual(const Interval& a, const Interval& b) {
  switch (Equal(a, b)) {
    case Decision::kTrue:
      return Decision::kFalse;
    case Decision::kFalse:
      return Decision::kTrue;
    case Decision::kEither:
      break;
  }
  return Decision::kEither;
}

/// Undecided selects SelectLog can force in one evaluation: 2^this branch combinations at most.
/// The lecture's shaders meet at most two per fragment (the spot cone, the specular gate).
inline constexpr int kMaxForcedSelects = 4;

/// Which branch the first `count` undecided Selects of an evaluation take: bit i of `choices`
/// set, the i-th (in order of appearance, as SelectLog counts them) takes `if_true`, else
/// `if_false`. The ones after them take the hull of both. Count 0: every one takes the hull.
struct BranchChoices {
  std::uint32_t choices = 0;
  int count = 0;  // <= kMaxForcedSelects
};

/// One evaluation's undecided Selects: the branches the first of them take (BranchChoices) and
/// how many the evaluation met, in order of appearance. The rasteriser evaluates an ambiguous
/// pixel once per branch combination (FragmentStage::BandWithBranches): it owns one log per
/// evaluation and hands it to the model (ShaderModel::FragmentBand), whose formula passes it to
/// each Select it makes. Explicit state: a Select without a log forces nothing and counts nothing.
class SelectLog {
 public:
  SelectLog() = default;
  /// A log whose first `forced.count` undecided Selects take the branches `forced` says.
  explicit SelectLog(BranchChoices forced) : forced_(forced) {}

  /// Undecided Selects met so far.
  int met() const { return met_; }

 private:
  friend Interval Select(Decision condition, const Interval& if_true, const Interval& if_false,
                         SelectLog* log);

  BranchChoices forced_{};
  int met_ = 0;
};

/// `if_true` or `if_false` as `condition` says; when it says either, the hull of both, marked
/// undecided (Interval::undecided): the caller then knows the band allows both branches.
inline Interval Select(Decision condition, const Interval& if_true, const Interval& if_false) {
  switch (condition) {
    case Decision::kTrue:
      return if_true;
    case Decision::kFalse:
      return if_false;
    case Decision::kEither:
      break;
  }
  return internal::IntervalAccess::Undecided(Hull(if_true, if_false));
}

/// Select, its undecided ones counted in `log` (if not null), and the branch `log` forces taken
/// instead of the hull, marked undecided too (the caller then unions the combinations' bands).
inline Interval Select(Decision condition, const Interval& if_true, const Interval& if_false,
                       SelectLog* log) {
  if (condition != Decision::kEither || log == nullptr) {
    return Select(condition, if_true, if_false);
  }
  const int index = log->met_++;
  if (index >= log->forced_.count) return Select(condition, if_true, if_false);
  const bool take_true = ((log->forced_.choices >> index) & 1u) != 0;
  return internal::IntervalAccess::Undecided(take_true ? if_true : if_false);
}

/// `x` without its undecided flag: a value entering an evaluation as its input (the vertex
/// stage's varyings in the fragment stage), whose undecided comparisons are not that
/// evaluation's.
inline Interval WithoutUndecided(const Interval& x) { return internal::IntervalAccess::Decided(x); }

/// Whether the GPU's float output `value` is one the band admits (NaN only where it may be NaN).
inline bool Contains(const Interval& band, float value) {
  if (band.undefined()) return true;
  if (std::isnan(value)) return band.may_be_nan();
  return band.lo() <= value && value <= band.hi();
}

}  // namespace shadecheck::reference
