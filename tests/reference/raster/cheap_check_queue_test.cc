// Draw's cheap check (DrawState::actual): the pixels it clears are inside the bands an exhaustive
// draw computes, the others get exactly those bands, and so every pixel's verdict is unchanged.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "reference/rasterizer.h"

namespace shadecheck::reference {
namespace {

constexpr int kSize = 64;

// Shades (r, g, r * g, 1) from a smooth and a noperspective varying (the vertex colour's r, g):
// a product, so that the colour is not linear in the varyings.
class GradientModel final : public ShaderModel {
 public:
  std::string_view name() const override { return "gradient"; }
  const std::vector<Interpolation>& varyings() const override { return varyings_; }
  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* out) const override {
    out[0] = in.color.r;
    out[1] = in.color.g;
    return glm::dvec4(in.position);
  }
  glm::dvec4 Fragment(const double* v) const override { return {v[0], v[1], v[0] * v[1], 1.0}; }
  void VertexBand(const shadecheck::Vertex& in, Interval* out) const override {
    out[0] = Interval::Exact(in.color.r);
    out[1] = Interval::Exact(in.color.g);
  }
  IntervalVec4 FragmentBand(const Interval* v, SelectLog* /*log*/) const override {
    return {v[0], v[1], v[0] * v[1], Interval(1)};
  }

 private:
  std::vector<Interpolation> varyings_ = {Interpolation::kSmooth, Interpolation::kNoPerspective};
};

// The window quad as two triangles, red rising to the right and green upwards, with perspective.
Mesh GradientQuad() {
  const auto at = [](double x, double y, double w, glm::vec4 color) {
    return shadecheck::Vertex{glm::vec4(glm::dvec4(x * w, y * w, 0.0, w)), glm::vec3(0.0f), color};
  };
  Mesh mesh;
  mesh.vertices = {at(-1, -1, 1.0, {0.1f, 0.2f, 0, 1}), at(1, -1, 2.0, {0.9f, 0.3f, 0, 1}),
                   at(1, 1, 1.5, {0.8f, 0.9f, 0, 1}), at(-1, 1, 1.0, {0.2f, 0.7f, 0, 1})};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

ReferenceImage DrawWith(const std::vector<float>* actual) {
  ReferenceImage image = ClearedImage(kSize, kSize, glm::dvec4(0.0));
  DrawState state;
  state.bands = true;
  state.actual = actual;
  EXPECT_TRUE(Draw(GradientModel(), GradientQuad(), image, state));
  return image;
}

bool Inside(const PixelBand& band, const float* rgba) {
  for (std::size_t c = 0; c < 4; ++c) {
    if (!(rgba[c] >= band.lo[c] && rgba[c] <= band.hi[c])) return false;
  }
  return true;
}

// The exhaustive draw's values as floats, each channel moved by up to `spread` times its band's
// half-width (so that some pixels land outside), reproducibly.
std::vector<float> Perturbed(const ReferenceImage& exact, double spread, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-spread, spread);
  std::vector<float> out;
  for (std::size_t i = 0; i < exact.rgba.size(); ++i) {
    for (std::size_t c = 0; c < 4; ++c) {
      const double half = 0.5 * (exact.bands[i].hi[c] - exact.bands[i].lo[c]);
      out.push_back(static_cast<float>(exact.rgba[i][static_cast<int>(c)] + offset(random) * half));
    }
  }
  return out;
}

TEST(CheapCheck, WithoutAnImageEveryBandIsComputed) {
  const ReferenceImage image = DrawWith(nullptr);
  EXPECT_EQ(image.band_sample, 0);
  for (const PixelBand& band : image.bands) EXPECT_FALSE(band.cleared);
}

TEST(CheapCheck, ClearedPixelsAreInsideTheirBandsAndTheOthersGetTheirBands) {
  const ReferenceImage exhaustive = DrawWith(nullptr);
  for (const double spread : {0.0, 0.5, 1.5}) {
    SCOPED_TRACE("spread " + std::to_string(spread));
    const std::vector<float> gpu = Perturbed(exhaustive, spread, 7);
    const ReferenceImage cheap = DrawWith(&gpu);
    EXPECT_EQ(cheap.band_sample, BandSampleFor(kSize, kSize));
    std::int64_t cleared = 0, outside = 0;
    for (std::size_t i = 0; i < cheap.bands.size(); ++i) {
      const PixelBand& band = cheap.bands[i];
      const float* rgba = gpu.data() + 4 * i;
      EXPECT_EQ(cheap.rgba[i], exhaustive.rgba[i]) << i;
      EXPECT_EQ(Inside(band, rgba), Inside(exhaustive.bands[i], rgba)) << "pixel " << i;
      outside += Inside(exhaustive.bands[i], rgba) ? 0 : 1;
      if (band.cleared) {
        ++cleared;
        const std::size_t x = i % kSize, y = i / kSize;
        const auto step = static_cast<std::size_t>(cheap.band_sample);
        EXPECT_FALSE(x % step == 0 && y % step == 0) << "sampled pixel " << i;
      } else {
        EXPECT_EQ(band.lo, exhaustive.bands[i].lo) << i;
        EXPECT_EQ(band.hi, exhaustive.bands[i].hi) << i;
      }
    }
    // Most pixels of a smooth gradient are cleared when the image is the value itself.
    if (spread == 0.0) {
      EXPECT_GT(cleared, static_cast<std::int64_t>(cheap.bands.size()) / 2);
    }
    if (spread == 1.5) {
      EXPECT_GT(outside, 0) << "the test should put pixels outside";
    }
  }
}

// Each channel the float just below or just above the exhaustive draw's value, at random: both
// lie in any band holding the value (its ends are floats), and the check clears them from the
// value alone.
TEST(CheapCheck, TheFloatsEitherSideOfTheValueAreClearedAndInsideTheBand) {
  const ReferenceImage exhaustive = DrawWith(nullptr);
  std::mt19937 random(3);
  std::bernoulli_distribution up(0.5);
  std::vector<float> gpu;
  for (const glm::dvec4& value : exhaustive.rgba) {
    for (int c = 0; c < 4; ++c) {
      const auto nearest = static_cast<float>(value[c]);
      const bool above = up(random);
      float f = nearest;
      if (above && f < value[c]) f = std::nextafter(f, INFINITY);
      if (!above && f > value[c]) f = std::nextafter(f, -INFINITY);
      gpu.push_back(f);
    }
  }
  const ReferenceImage cheap = DrawWith(&gpu);
  const auto step = static_cast<std::size_t>(cheap.band_sample);
  std::int64_t eligible = 0, cleared = 0;  // shaded pixels off the sample grid
  for (std::size_t i = 0; i < cheap.bands.size(); ++i) {
    EXPECT_TRUE(Inside(exhaustive.bands[i], gpu.data() + 4 * i)) << "pixel " << i;
    const std::size_t x = i % kSize, y = i / kSize;
    if (exhaustive.coverage[i] == Coverage::kEmpty || (x % step == 0 && y % step == 0)) continue;
    ++eligible;
    cleared += cheap.bands[i].cleared ? 1 : 0;
  }
  EXPECT_GT(eligible, 0);
  EXPECT_GE(cleared, eligible * 9 / 10);
}

TEST(CheapCheck, TheSampleGridLeavesEnoughPixelsAndNoMore) {
  EXPECT_EQ(BandSampleFor(256, 256), 8);
  EXPECT_EQ(BandSampleFor(16, 16), 1);
  for (const int size : {1, 31, 32, 33, 64, 100, 255, 256, 1000, 4096}) {
    for (const int other : {1, 17, 64, 256, 999}) {
      const int step = BandSampleFor(size, other);
      const auto grid = [&](int s) {
        return static_cast<std::int64_t>((size + s - 1) / s) * ((other + s - 1) / s);
      };
      const std::int64_t pixels = static_cast<std::int64_t>(size) * other;
      EXPECT_GE(grid(step), std::min<std::int64_t>(pixels, kBandSamplePixels))
          << size << "x" << other;
      if (step > 1) {
        EXPECT_LT(grid(step + 1), 2 * kBandSamplePixels) << size << "x" << other;
      }
    }
  }
}

TEST(CheapCheck, NonFiniteColoursAreNeverCleared) {
  const ReferenceImage exhaustive = DrawWith(nullptr);
  std::vector<float> gpu = Perturbed(exhaustive, 0.0, 1);
  for (std::size_t i = 0; i < gpu.size(); i += 4) gpu[i] = std::nanf("");
  const ReferenceImage cheap = DrawWith(&gpu);
  for (const PixelBand& band : cheap.bands) EXPECT_FALSE(band.cleared);
}

}  // namespace
}  // namespace shadecheck::reference
