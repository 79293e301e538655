// Four doubles evaluated at once: the scalar type the composed evaluator takes to shade four
// pixels in one pass (ShaderModel::FragmentLanes). Every operation gives each lane exactly the
// double the scalar evaluation gives (a NaN as a NaN: IEEE leaves its sign and payload open, and
// where both operands are NaN the compiler's operand order picks which comes out): +, -, *, /,
// sqrt and the comparisons are IEEE operations per lane, min and max keep std::min's and
// std::max's choice (NaN and signed zeros included), and pow and exp call glibc lane by lane
// (they are not correctly rounded: a vector approximation would change the value's last bits,
// which the reports print). The vector is GCC's own vector type, so one source compiles for any
// x86-64 level: 2 x 128-bit operations on the baseline, one 256-bit operation where the caller is
// compiled for AVX2 (the kernels are cloned for it: SHADECHECK_LANES_KERNEL). No multiply-add is
// fused: reference/ is compiled with -ffp-contract=off.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "reference/interval.h"

namespace shadecheck::reference {

/// Pixels a Lanes value holds.
inline constexpr std::size_t kLanes = 4;

/// The attributes of a function that evaluates lanes: everything it calls inlined into it
/// (flatten), and on x86-64 cloned for AVX2 beside the baseline, the loader choosing the clone
/// the machine runs (target_clones). Elsewhere GCC's vectors take the target's own registers.
#if defined(__x86_64__)
#define SHADECHECK_LANES_KERNEL __attribute__((flatten, target_clones("avx2", "default")))
#else
#define SHADECHECK_LANES_KERNEL __attribute__((flatten))
#endif

using LaneDoubles = double __attribute__((vector_size(kLanes * sizeof(double))));
using LaneBits = std::int64_t __attribute__((vector_size(kLanes * sizeof(double))));

/// A comparison's result per lane: all bits set where true.
struct LanesMask {
  LaneBits bits;
};

/// kLanes doubles, one per pixel.
class Lanes {
 public:
  Lanes() = default;  // trivial, as glm's vectors need; Lanes{} is zero
  // Implicit, as a double converts to double: the formulas' T(0), T(1) and uniforms broadcast.
  Lanes(double x) : v_{x, x, x, x} {}  // NOLINT(google-explicit-constructor)
  explicit Lanes(LaneDoubles v) : v_(v) {}

  double operator[](std::size_t lane) const { return v_[lane]; }
  const LaneDoubles& v() const { return v_; }

 private:
  LaneDoubles v_;
};

inline Lanes operator+(const Lanes& a, const Lanes& b) { return Lanes(a.v() + b.v()); }
inline Lanes operator-(const Lanes& a, const Lanes& b) { return Lanes(a.v() - b.v()); }
inline Lanes operator*(const Lanes& a, const Lanes& b) { return Lanes(a.v() * b.v()); }
inline Lanes operator/(const Lanes& a, const Lanes& b) { return Lanes(a.v() / b.v()); }
inline Lanes operator-(const Lanes& a) { return Lanes(-a.v()); }

/// a < b per lane.
inline LanesMask Less(const Lanes& a, const Lanes& b) { return {a.v() < b.v()}; }

/// a == b per lane (-0 equals 0).
inline LanesMask Equal(const Lanes& a, const Lanes& b) { return {a.v() == b.v()}; }

/// `if_true` where `condition`, else `if_false`, per lane.
inline Lanes Select(const LanesMask& condition, const Lanes& if_true, const Lanes& if_false) {
  return Lanes(condition.bits ? if_true.v() : if_false.v());
}

/// Select for lanes, whose comparisons decide: `log` is not used.
inline Lanes Select(const LanesMask& condition, const Lanes& if_true, const Lanes& if_false,
                    SelectLog* /*log*/) {
  return Select(condition, if_true, if_false);
}

/// std::min per lane: b where b < a, else a.
inline Lanes min(const Lanes& a, const Lanes& b) { return Select(Less(b, a), b, a); }

/// std::max per lane: b where a < b, else a.
inline Lanes max(const Lanes& a, const Lanes& b) { return Select(Less(a, b), b, a); }

/// std::abs per lane (the sign bit cleared).
inline Lanes abs(const Lanes& a) {
  constexpr std::int64_t kMagnitude = 0x7fffffffffffffff;
  return Lanes(reinterpret_cast<LaneDoubles>(reinterpret_cast<LaneBits>(a.v()) & kMagnitude));
}

/// `f` of each lane: the scalar function itself, so that each lane is its double exactly.
template <typename F>
Lanes EachLane(const Lanes& a, F f) {
  return Lanes(LaneDoubles{f(a[0]), f(a[1]), f(a[2]), f(a[3])});
}

/// sqrt per lane: SSE2's sqrtpd on each half, correctly rounded as std::sqrt is (IEEE), without
/// a call per lane (a call spills every vector register the evaluation holds).
inline Lanes sqrt(const Lanes& a) {
#if defined(__SSE2__)
  using Half = double __attribute__((vector_size(2 * sizeof(double))));
  const Half low = __builtin_ia32_sqrtpd(Half{a[0], a[1]});
  const Half high = __builtin_ia32_sqrtpd(Half{a[2], a[3]});
  return Lanes(LaneDoubles{low[0], low[1], high[0], high[1]});
#else
  return EachLane(a, [](double x) { return std::sqrt(x); });
#endif
}

inline Lanes exp(const Lanes& a) {
  return EachLane(a, [](double x) { return std::exp(x); });
}

inline Lanes pow(const Lanes& base, const Lanes& exponent) {
  return Lanes(LaneDoubles{std::pow(base[0], exponent[0]), std::pow(base[1], exponent[1]),
                           std::pow(base[2], exponent[2]), std::pow(base[3], exponent[3])});
}

}  // namespace shadecheck::reference
