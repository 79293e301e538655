#include "harness/grade/platform_images.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "harness/grade/platform_results.h"  // kPrairieLearnMaxBytes
#include "harness/report/base64.h"
#include "harness/report/png_scale.h"
#include "tests/support/noise_png.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using Json = nlohmann::ordered_json;

// Results of `tests` tests without images, as PrairieLearnJson makes them.
Json Results(std::size_t tests) {
  Json results = {
      {"gradable", true}, {"score", 0.0}, {"message", "Score 0 / 1"}, {"tests", Json::array()}};
  for (std::size_t i = 0; i < tests; ++i) {
    results["tests"].push_back({{"name", "case " + std::to_string(i)}, {"message", "fail"}});
  }
  return results;
}

// `count` noise images of `side` x `side` pixels under `folder`/images, one per test.
std::vector<TestImage> NoiseImages(const TempFolder& folder, int count, int side) {
  std::vector<TestImage> images;
  for (int i = 0; i < count; ++i) {
    const std::string file = "images/c" + std::to_string(i) + ".actual.png";
    WriteNoisePng(folder.root() / file, side, side, static_cast<std::uint32_t>(i));
    images.push_back({static_cast<std::size_t>(i), "actual", file});
  }
  return images;
}

// The bytes of `text` in base64 (RFC 4648, padded).
std::string FromBase64(std::string_view text) {
  static constexpr std::string_view kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  unsigned bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<unsigned>(kAlphabet.find(c));
    count += 6;
    if (count >= 8) {
      count -= 8;
      bytes += static_cast<char>((bits >> count) & 0xffu);
    }
  }
  return bytes;
}

// The side in pixels of the square PNG an image entry's data URL holds; -1 if it holds none.
int SideOf(const Json& image) {
  const std::string url = image["url"].get<std::string>();
  if (url.rfind("data:image/png;base64,", 0) != 0) return -1;
  const auto size = PngSize(FromBase64(url.substr(url.find(',') + 1)));
  return size && size->width == size->height ? size->width : -1;
}

// What the images of `images` would add to a file at full size.
std::size_t FullSize(const TempFolder& folder, const std::vector<TestImage>& images) {
  std::size_t bytes = 0;
  for (const TestImage& image : images) {
    bytes += Base64(ReadReportImage(folder.root(), image.file).value()).size();
  }
  return bytes;
}

TEST(PlatformImages, ImagesThatFitAreAddedWholeWithoutANote) {
  const TempFolder folder;
  Json results = Results(2);
  const ImagesAdded added =
      AddImagesWithin(results, NoiseImages(folder, 2, 64), folder.root(), kPrairieLearnMaxBytes);
  EXPECT_EQ(added.shown, 2);
  EXPECT_EQ(added.shrunk, 0);
  EXPECT_EQ(added.left_out, 0);
  ASSERT_EQ(results["tests"][1]["images"].size(), 1u);
  EXPECT_EQ(results["tests"][1]["images"][0]["label"], "actual");
  EXPECT_EQ(SideOf(results["tests"][1]["images"][0]), 64);
  EXPECT_EQ(results["tests"][1]["message"], "fail");
  EXPECT_EQ(results["message"], "Score 0 / 1");
}

TEST(PlatformImages, ImagesOverTheLimitAreShrunkStepByStepUntilTheFileFits) {
  const TempFolder folder;
  const std::vector<TestImage> images = NoiseImages(folder, 4, 256);
  Json results = Results(4);
  ASSERT_GT(JsonText(results).size() + FullSize(folder, images), kPrairieLearnMaxBytes);
  const ImagesAdded added = AddImagesWithin(results, images, folder.root(), kPrairieLearnMaxBytes);
  const std::string text = JsonText(results);
  EXPECT_LE(text.size(), kPrairieLearnMaxBytes);
  EXPECT_TRUE(Json::accept(text));
  EXPECT_EQ(added.shown, 4);
  EXPECT_EQ(added.left_out, 0);
  EXPECT_EQ(added.factor, 2);  // half size fits: no further step was taken
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_EQ(results["tests"][i]["images"].size(), 1u);
    EXPECT_EQ(SideOf(results["tests"][i]["images"][0]), 128);
    EXPECT_EQ(results["tests"][i]["message"],
              "fail\n(images shown at 1/2 of their width and height to keep the results under "
              "1 MB)");
  }
  EXPECT_EQ(results["message"],
            "Score 0 / 1\n(4 images shown at down to 1/2 of their width and height to keep the "
            "results under 1 MB)");
}

TEST(PlatformImages, ImagesAreLeftOutOnlyWhenTheSmallestSizeDoesNotFit) {
  const TempFolder folder;
  // 64 pixels a side: shrunk once, to kMinImageSide, and no further.
  const std::vector<TestImage> images = NoiseImages(folder, 10, 2 * kMinImageSide);
  Json results = Results(10);
  constexpr std::size_t kLimit = 30'000;
  const ImagesAdded added = AddImagesWithin(results, images, folder.root(), kLimit);
  EXPECT_LE(JsonText(results).size(), kLimit);
  EXPECT_GT(added.shown, 0);
  EXPECT_LT(added.shown, 10);
  EXPECT_EQ(added.left_out, 10 - added.shown);
  EXPECT_EQ(added.factor, 2);
  for (int i = 0; i < 10; ++i) {  // the first ones kept, in test order
    const Json& test = results["tests"][static_cast<std::size_t>(i)];
    if (i < added.shown) {
      EXPECT_EQ(SideOf(test["images"][0]), kMinImageSide);
    } else {
      EXPECT_FALSE(test.contains("images"));
      EXPECT_EQ(test["message"],
                "fail\n(1 of its images left out to keep the results under 0.03 MB)");
    }
  }
  EXPECT_NE(results["message"].get<std::string>().find(std::to_string(added.left_out) +
                                                       " images left out"),
            std::string::npos);
}

TEST(PlatformImages, AnImageThatCannotBeReadIsLeftOutAndCounted) {
  const TempFolder folder;
  std::vector<TestImage> images = NoiseImages(folder, 1, 40);
  folder.Write("images/garbage.png", std::string(500, 'x'));
  images.push_back({1, "heat map", "images/garbage.png"});
  images.push_back({1, "actual", "images/missing.png"});
  images.push_back({1, "expected", "../outside.png"});
  Json results = Results(2);
  const ImagesAdded added = AddImagesWithin(results, images, folder.root(), kPrairieLearnMaxBytes);
  EXPECT_EQ(added.shown, 1);
  EXPECT_EQ(added.left_out, 3);
  EXPECT_FALSE(results["tests"][1].contains("images"));
  EXPECT_NE(results["tests"][1]["message"].get<std::string>().find("3 of its images left out"),
            std::string::npos);
}

TEST(PlatformImages, JsonTextWritesBytesThatAreNotUtf8AsReplacementCharacters) {
  const Json json = {{"message", "error at \xff\xfe: \x01 \"quoted\""}};
  const std::string text = JsonText(json);
  EXPECT_TRUE(Json::accept(text)) << text;
  EXPECT_EQ(Json::parse(text)["message"], "error at \xEF\xBF\xBD\xEF\xBF\xBD: \x01 \"quoted\"");
}

}  // namespace
}  // namespace shadecheck
