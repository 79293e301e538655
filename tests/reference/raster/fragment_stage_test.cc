// The fragment stage at pixel centres: the value of the interpolated varyings, their boxes
// (widened for llvmpipe's interpolation unless asked for the arithmetic alone), a flat varying's
// box, and LocateAll giving Locate's doubles.
#include "reference/raster/fragment_stage.h"

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::reference::raster {
namespace {

constexpr int kSize = 4;

// Writes its varyings as the colour: (smooth, noperspective, flat, 1).
class PassThroughModel final : public ShaderModel {
 public:
  std::string_view name() const override { return "pass_through"; }
  const std::vector<Interpolation>& varyings() const override { return varyings_; }
  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* out) const override {
    out[0] = out[1] = out[2] = 0.0;
    return glm::dvec4(in.position);
  }
  glm::dvec4 Fragment(const double* v) const override { return {v[0], v[1], v[2], 1.0}; }
  void VertexBand(const shadecheck::Vertex& /*in*/, Interval* out) const override {
    out[0] = out[1] = out[2] = Interval(0.0);
  }
  IntervalVec4 FragmentBand(const Interval* v, SelectLog* /*log*/) const override {
    return {v[0], v[1], v[2], Interval(1.0)};
  }

 private:
  std::vector<Interpolation> varyings_ = {Interpolation::kSmooth, Interpolation::kNoPerspective,
                                          Interpolation::kFlat};
};

// The kSize x kSize image covered by two triangles; at each vertex the varyings are x / kSize,
// y / kSize and the vertex's index.
class FragmentStageTest : public ::testing::Test {
 protected:
  FragmentStageTest() {
    const std::array<glm::dvec2, 4> corners = {
        glm::dvec2(0, 0), glm::dvec2(kSize, 0), glm::dvec2(kSize, kSize), glm::dvec2(0, kSize)};
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const glm::dvec2 c = corners[i];
      window_.push_back(WindowVertex{c.x, c.y, 0.0, 0.5, 1.0, 1.0});
      mesh_.vertices.push_back(shadecheck::Vertex{});
      for (const double v : {c.x / kSize, c.y / kSize, static_cast<double>(i)}) {
        varyings_.push_back(v);
        bands_.push_back(Interval(v));
      }
    }
    mesh_.indices = {0, 1, 2, 0, 2, 3};
  }

  FragmentStage Stage(bool exact_interpolation = false) const {
    return FragmentStage(model_, mesh_, window_, varyings_, bands_, /*provoking_first=*/false,
                         kSize, kSize, exact_interpolation);
  }

  PassThroughModel model_;
  Mesh mesh_;
  std::vector<WindowVertex> window_;
  std::vector<double> varyings_;
  std::vector<Interval> bands_;
};

TEST_F(FragmentStageTest, ShadeInterpolatesTheVaryingsAtThePixelCentre) {
  FragmentStage stage = Stage();
  const glm::dvec4 lower = stage.Shade(0, 2, 1);  // centre (2.5, 1.5), below the diagonal
  EXPECT_DOUBLE_EQ(lower.r, 2.5 / kSize);
  EXPECT_DOUBLE_EQ(lower.g, 1.5 / kSize);
  EXPECT_EQ(lower.b, 2.0);  // the flat varying: the provoking (last) vertex's
  const glm::dvec4 upper = stage.Shade(1, 0, 3);  // centre (0.5, 3.5)
  EXPECT_DOUBLE_EQ(upper.r, 0.5 / kSize);
  EXPECT_DOUBLE_EQ(upper.g, 3.5 / kSize);
  EXPECT_EQ(upper.b, 3.0);
}

TEST_F(FragmentStageTest, TheBandOfAShadedPixelHoldsItsValue) {
  FragmentStage stage = Stage();
  const glm::dvec4 value = stage.Shade(0, 3, 1);
  std::vector<BranchBand> branches;
  const PixelBand band = stage.ShadeBand(branches);
  EXPECT_FALSE(band.undefined);
  EXPECT_FALSE(band.ambiguous);
  EXPECT_TRUE(branches.empty());
  for (int c = 0; c < 4; ++c) {
    EXPECT_LE(band.lo[static_cast<std::size_t>(c)], value[c]) << c;
    EXPECT_GE(band.hi[static_cast<std::size_t>(c)], value[c]) << c;
  }
}

TEST_F(FragmentStageTest, BoxesAreWidenedForTheInterpolationUnlessExact) {
  FragmentStage widened = Stage();
  FragmentStage exact = Stage(/*exact_interpolation=*/true);
  const glm::dvec4 value = widened.Shade(0, 3, 1);
  EXPECT_EQ(exact.Shade(0, 3, 1), value);
  const std::vector<Interval> wide = widened.ShadeBoxes();
  const std::vector<Interval> narrow = exact.ShadeBoxes();
  ASSERT_EQ(wide.size(), 3U);
  ASSERT_EQ(narrow.size(), 3U);
  for (std::size_t k = 0; k < 2; ++k) {  // the interpolated ones
    EXPECT_LE(narrow[k].lo(), value[static_cast<glm::length_t>(k)]) << k;
    EXPECT_GE(narrow[k].hi(), value[static_cast<glm::length_t>(k)]) << k;
    EXPECT_LE(wide[k].lo(), narrow[k].lo()) << k;
    EXPECT_GE(wide[k].hi(), narrow[k].hi()) << k;
    EXPECT_GT(wide[k].Width(), narrow[k].Width()) << k;
  }
}

TEST_F(FragmentStageTest, AFlatVaryingsBoxIsTheProvokingVertexsBand) {
  FragmentStage stage = Stage();
  stage.Shade(1, 0, 3);
  const std::vector<Interval> boxes = stage.ShadeBoxes();
  ASSERT_EQ(boxes.size(), 3U);
  EXPECT_EQ(boxes[2].lo(), 3.0);
  EXPECT_EQ(boxes[2].hi(), 3.0);
}

TEST_F(FragmentStageTest, LocateAllGivesTheDoublesOfLocateAndShadeLocated) {
  FragmentStage stage = Stage();
  const std::vector<int> xs = {1, 2, 3, 3, 2};
  const std::vector<int> ys = {0, 0, 0, 1, 1};
  std::vector<FragmentStage::Location> locations(xs.size());
  std::vector<double> all(xs.size() * stage.varying_count());
  stage.LocateAll(0, xs.data(), ys.data(), xs.size(), locations.data(), all.data());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    stage.Locate(0, xs[i], ys[i]);
    stage.ShadeLocated();
    for (std::size_t k = 0; k < stage.varying_count(); ++k) {
      EXPECT_EQ(all[i * stage.varying_count() + k], stage.varyings()[k]) << i << ", " << k;
    }
    EXPECT_EQ(locations[i].barycentric, stage.barycentric()) << i;
  }
}

}  // namespace
}  // namespace shadecheck::reference::raster
