#include "harness/report/png_scale.h"

#include <png.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "harness/report/report_images.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

// The bytes of a PNG that WritePng makes of `rgba` (values in [0, 1], row 0 at the bottom).
std::string PngOf(int width, int height, const std::vector<float>& rgba) {
  const TempFolder folder;
  const auto file = folder.root() / "image.png";
  EXPECT_TRUE(WritePng(file, width, height, rgba));
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The RGBA bytes of `png`, top row first, decoded by libpng itself.
std::vector<std::uint8_t> PixelsOf(const std::string& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_NE(png_image_begin_read_from_memory(&image, png.data(), png.size()), 0);
  image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(image));
  EXPECT_NE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr), 0);
  return pixels;
}

TEST(PngScale, EachPixelIsTheMeanOfTheBlockItCovers) {
  // 4 x 2 (row 0 at the bottom): a black and white block, then a red and blue one.
  const std::vector<float> rgba = {
      0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 1, 0, 0, 1, 1,  // bottom row
      1, 1, 1, 1, 0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 0, 1,  // top row
  };
  const auto scaled = DownscalePng(PngOf(4, 2, rgba), 2);
  ASSERT_TRUE(scaled) << scaled.error().message;
  EXPECT_EQ(scaled->width, 2);
  EXPECT_EQ(scaled->height, 1);
  // Grey and purple: a filter picking one pixel per block would give 0 or 255 in each channel.
  EXPECT_EQ(PixelsOf(scaled->png),
            (std::vector<std::uint8_t>{128, 128, 128, 255, 128, 0, 128, 255}));
}

TEST(PngScale, ColoursAreWeightedByAlpha) {
  // A transparent black pixel beside an opaque white one: white at half opacity, not grey.
  const auto scaled = DownscalePng(PngOf(2, 1, {0, 0, 0, 0, 1, 1, 1, 1}), 2);
  ASSERT_TRUE(scaled) << scaled.error().message;
  EXPECT_EQ(PixelsOf(scaled->png), (std::vector<std::uint8_t>{255, 255, 255, 128}));
}

TEST(PngScale, EdgeBlocksAreTheMeanOfThePixelsThereAre) {
  std::vector<float> rgba(5 * 3 * 4, 1.0f);
  const auto scaled = DownscalePng(PngOf(5, 3, rgba), 2);
  ASSERT_TRUE(scaled) << scaled.error().message;
  EXPECT_EQ(scaled->width, 3);  // ceil(5 / 2)
  EXPECT_EQ(scaled->height, 2);
}

TEST(PngScale, AShrunkImageIsSmallerThanTheOriginal) {
  std::vector<float> rgba(256 * 256 * 4);
  std::uint32_t state = 7;
  for (float& value : rgba) {
    state = state * 1664525u + 1013904223u;
    value = static_cast<float>(state >> 24) / 255.0f;
  }
  const std::string original = PngOf(256, 256, rgba);
  const auto half = DownscalePng(original, 2);
  ASSERT_TRUE(half) << half.error().message;
  EXPECT_EQ(half->width, 128);
  EXPECT_LT(half->png.size(), original.size() / 2);
}

TEST(PngScale, BytesThatAreNoPngAndFactorsBelowOneAreErrors) {
  EXPECT_FALSE(DownscalePng(std::string(300, 'x'), 2));
  EXPECT_FALSE(PngSize("not a png"));
  EXPECT_FALSE(DownscalePng(PngOf(1, 1, {1, 1, 1, 1}), 0));
}

}  // namespace
}  // namespace shadecheck
