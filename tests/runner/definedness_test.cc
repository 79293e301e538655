#include "harness/runner/definedness.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/compile/compiler.h"
#include "tests/support/project_suite.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using reference::Coverage;
using reference::ReferenceImage;

// A 4 x 4 image, every pixel covered, every band [0, 1] (defined).
ReferenceImage DefinedImage() {
  ReferenceImage image = reference::ClearedImage(4, 4, glm::dvec4(0.0));
  image.coverage.assign(16, Coverage::kCovered);
  image.bands.resize(16);
  for (reference::PixelBand& band : image.bands) band.hi = {1, 1, 1, 1};
  return image;
}

TEST(DefinednessTest, ACoveredPixelWithABoundedBandIsDefined) {
  EXPECT_TRUE(IsDefinedPixel(DefinedImage(), 5));
}

TEST(DefinednessTest, AnUndefinedBandIsNot) {
  ReferenceImage image = DefinedImage();
  image.bands[5].undefined = true;
  EXPECT_FALSE(IsDefinedPixel(image, 5));
}

TEST(DefinednessTest, ABandBoundingNoColourChannelOnBothSidesIsNot) {
  ReferenceImage image = DefinedImage();
  image.bands[5].lo.fill(-INFINITY);
  image.bands[5].hi.fill(INFINITY);
  EXPECT_FALSE(IsDefinedPixel(image, 5));
  image.bands[5].lo[3] = image.bands[5].hi[3] = 1;  // alpha alone: a constant colour passes
  EXPECT_FALSE(IsDefinedPixel(image, 5));
  image.bands[5].hi[0] = 1;  // red bounded from above only: so does a constant 0
  EXPECT_FALSE(IsDefinedPixel(image, 5));
  image.bands[5].lo[0] = 0.5F;  // red bounded on both sides
  EXPECT_TRUE(IsDefinedPixel(image, 5));
}

TEST(DefinednessTest, TheClearColourAndExcludedPixelsAreNot) {
  ReferenceImage image = DefinedImage();
  image.coverage[5] = Coverage::kEmpty;
  image.coverage[6] = Coverage::kUncertain;
  EXPECT_FALSE(IsDefinedPixel(image, 5));
  EXPECT_FALSE(IsDefinedPixel(image, 6));
}

TEST(DefinednessTest, HasDefinedPixelLooksOnlyAtTheGrid) {
  ReferenceImage image = DefinedImage();
  for (reference::PixelBand& band : image.bands) band.undefined = true;
  image.bands[5].undefined = false;  // (1, 1)
  EXPECT_TRUE(HasDefinedPixel(image));
  EXPECT_FALSE(HasDefinedPixel(image, 2));
  image.bands[10].undefined = false;  // (2, 2)
  EXPECT_TRUE(HasDefinedPixel(image, 2));
}

TEST(DefinednessTest, ImageWithoutBandsHasNoDefinedPixel) {
  ReferenceImage image = DefinedImage();
  image.bands.clear();
  EXPECT_FALSE(HasDefinedPixel(image));
}

// The project's suite with the cases of `cases` instead of its own.
Suite SuiteOf(const TempFolder& cases) {
  Suite suite = testing::ProjectSuite();
  auto loaded = LoadCases(cases.root(), suite.bindings);
  EXPECT_TRUE(loaded) << loaded.error().message;
  suite.cases = loaded ? std::move(*loaded) : std::vector<CaseSpec>{};
  return suite;
}

constexpr std::string_view kZeroNormals =
    "shader = \"directional\"\n"
    "\n"
    "[uniforms]\n"
    "Shininess = 8.0\n"
    "NormalMatrix = [0, 0, 0, 0, 0, 0, 0, 0, 0]\n";

TEST(DefinednessTest, ACaseWithoutADefinedPixelIsRefusedAtTheKeyThatMakesItSo) {
  TempFolder cases;
  const std::string file = cases.Write("directional/zero.toml", kZeroNormals).string();
  const Suite suite = SuiteOf(cases);
  const Compiler compiler;
  const auto checked = CheckCasesDefined(suite, compiler, suite.cases, 2);
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message, file + ":5:16: no pixel of this case is defined");
}

TEST(DefinednessTest, WithoutAKeyToBlameLineOneIs) {
  TempFolder cases;
  const std::string file = cases
                               .Write("point/dark.toml",
                                      "shader = \"point\"\n"
                                      "\n"
                                      "[[light]]\n"
                                      "kind = \"point\"\n"
                                      "position = [0.0, 0.0, 1.0]\n"
                                      "attenuation = [0.0, 0.0, 0.0]\n")
                               .string();
  const Suite suite = SuiteOf(cases);
  const Compiler compiler;
  const auto checked = CheckCasesDefined(suite, compiler, suite.cases, 1);
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message, file + ":1:1: no pixel of this case is defined");
}

TEST(DefinednessTest, AnInformationalCaseIsExempt) {
  TempFolder cases;
  cases.Write("directional/zero.toml", "points = 0\n" + std::string(kZeroNormals));
  const Suite suite = SuiteOf(cases);
  ASSERT_EQ(suite.cases.size(), 1u);
  EXPECT_TRUE(suite.cases[0].informational);
  const Compiler compiler;
  EXPECT_TRUE(CheckCasesDefined(suite, compiler, suite.cases, 2));
}

TEST(DefinednessTest, EveryProjectCaseHasADefinedPixelOrIsInformational) {
  const Suite suite = testing::ProjectSuite();
  ASSERT_FALSE(suite.cases.empty());
  const Compiler compiler;
  const auto checked = CheckCasesDefined(suite, compiler, suite.cases, 2);
  EXPECT_TRUE(checked) << checked.error().message;
}

}  // namespace
}  // namespace shadecheck
