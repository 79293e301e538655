// Checks that a reference model's interval stages bound its double stages, shared by the model
// tests.
#pragma once

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "reference/model.h"

namespace shadecheck::reference::testing {

/// Whether `band` holds the double `value` (an undefined band holds anything).
inline bool Holds(const Interval& band, double value) {
  return band.undefined() || (band.lo() <= value && value <= band.hi());
}

/// Whether some channel of `band` is undecided (Interval::undecided): it allows both branches of
/// some comparison.
inline bool AnyUndecided(const IntervalVec4& band) {
  return band.r.undecided() || band.g.undecided() || band.b.undecided() || band.a.undecided();
}

/// `band`'s width in float ULPs of `value`; with `near_zero_against_one`, of 1 where `value` is
/// below the float normal range (0, or a value a float flushes to 0: its own ULP is a denormal's,
/// and a colour channel's scale is 1: fog's 1 - exp(-0) is 0 give or take exp's ULPs of 1).
inline double UlpsOf(const Interval& band, double value, bool near_zero_against_one = true) {
  const double magnitude = std::fabs(value);
  const bool tiny = near_zero_against_one && magnitude < 0x1p-126;
  return band.Width() / internal::FloatUlp(tiny ? 1.0 : magnitude);
}

/// Band checks of one model's examples, with the widest band (float ULPs) they may have.
struct BandCheck {
  double max_ulps;
  bool near_zero_against_one = true;  // see UlpsOf; false measures near-zero values strictly

  /// Expects `bands` to hold `values` and, unless `undecided`, to be defined and within max_ulps.
  void ExpectHold(const Interval* bands, const double* values, int count, bool undecided) const {
    for (int i = 0; i < count; ++i) {
      EXPECT_TRUE(Holds(bands[i], values[i]))
          << i << ": " << values[i] << " outside [" << bands[i].lo() << ", " << bands[i].hi()
          << "]";
      if (undecided) continue;
      EXPECT_FALSE(bands[i].undefined()) << i;
      EXPECT_LE(UlpsOf(bands[i], values[i], near_zero_against_one), max_ulps)
          << i << ": " << values[i];
    }
  }

  /// The fragment band of `model` on the double `varyings` as interval points, expected to hold
  /// the double fragment colour.
  IntervalVec4 FragmentBand(const ShaderModel& model, const double* varyings) const {
    std::vector<Interval> bands(model.varyings().size());
    for (std::size_t i = 0; i < bands.size(); ++i) bands[i] = Interval::Exact(varyings[i]);
    const glm::dvec4 color = model.Fragment(varyings);
    const IntervalVec4 band = model.FragmentBand(bands.data());
    ExpectHold(&band[0], &color[0], 4, AnyUndecided(band));
    return band;
  }

  /// The colour of `vertex` shaded by `model` with its own varyings (no interpolation). The
  /// interval stages run on the same vertex: each varying band and the colour band hold the
  /// double value.
  glm::dvec4 ShadeBoth(const ShaderModel& model, const Vertex& vertex) const {
    const int count = static_cast<int>(model.varyings().size());
    std::vector<double> varyings(count);
    std::vector<Interval> bands(count);
    model.Vertex(vertex, varyings.data());
    model.VertexBand(vertex, bands.data());
    ExpectHold(bands.data(), varyings.data(), count, false);
    const glm::dvec4 color = model.Fragment(varyings.data());
    // The fragment stage's undecided comparisons only: the vertex stage's are not its own.
    for (Interval& varying : bands) varying = WithoutUndecided(varying);
    const IntervalVec4 band = model.FragmentBand(bands.data());
    ExpectHold(&band[0], &color[0], 4, AnyUndecided(band));
    return color;
  }
};

/// The colour band of `vertex` shaded by `model` with its own varying bands (no interpolation).
inline IntervalVec4 ShadeBand(const ShaderModel& model, const Vertex& vertex) {
  std::vector<Interval> bands(model.varyings().size());
  model.VertexBand(vertex, bands.data());
  return model.FragmentBand(bands.data());
}

}  // namespace shadecheck::reference::testing
