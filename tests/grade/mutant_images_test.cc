#include "harness/grade/mutant_images.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "harness/cases/case_file.h"
#include "tests/support/gl_session.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

// The signature's pixels: exactly one in each block, blocks cut short by the image's edge
// included, and at the suite's sizes every row and every column of the image holds one, so that
// a stripe of wrong pixels one pixel wide is not missed for lying between the checked ones.
TEST(StratifiedMask, OnePixelInEachBlockAndEveryRowAndColumnChecked) {
  for (const auto& [width, height] :
       std::vector<std::pair<int, int>>{{64, 64}, {128, 96}, {256, 256}, {10, 7}}) {
    SCOPED_TRACE(std::to_string(width) + " x " + std::to_string(height));
    constexpr int kStratum = 4;
    const std::vector<std::uint8_t> mask = StratifiedMask(width, height, kStratum);
    ASSERT_EQ(mask.size(), static_cast<std::size_t>(width * height));
    std::set<int> rows;
    std::set<int> columns;
    for (int by = 0; by < height; by += kStratum) {
      for (int bx = 0; bx < width; bx += kStratum) {
        int in_block = 0;
        for (int y = by; y < std::min(by + kStratum, height); ++y) {
          for (int x = bx; x < std::min(bx + kStratum, width); ++x) {
            if (mask[static_cast<std::size_t>(y * width + x)] == 0) continue;
            ++in_block;
            rows.insert(y);
            columns.insert(x);
          }
        }
        EXPECT_EQ(in_block, 1) << "block at " << bx << ", " << by;
      }
    }
    if (width % kStratum == 0 && height % kStratum == 0) {
      EXPECT_EQ(rows.size(), static_cast<std::size_t>(height));
      EXPECT_EQ(columns.size(), static_cast<std::size_t>(width));
    }
  }
  EXPECT_EQ(StratifiedMask(3, 2, 1), std::vector<std::uint8_t>(6, 1));
}

// A signature is the masked pixels' four channels each, in scan order; the whole image is itself.
TEST(ImagePixels, ASignatureIsTheMaskedPixelsInScanOrder) {
  constexpr int kWidth = 8;
  constexpr int kHeight = 8;
  std::vector<float> image(kWidth * kHeight * 4);
  for (std::size_t i = 0; i < image.size(); ++i) image[i] = static_cast<float>(i);
  EXPECT_EQ(ImagePixels(image, kWidth, kHeight, ImagePart::kWhole), image);
  const std::vector<std::uint8_t> mask = StratifiedMask(kWidth, kHeight, kSignatureStratum);
  std::vector<float> expected;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (mask[p] == 0) continue;
    for (std::size_t c = 0; c < 4; ++c) expected.push_back(static_cast<float>(p * 4 + c));
  }
  EXPECT_EQ(expected.size(), std::size_t{4 * 4});  // four blocks of 4 x 4, one pixel each
  EXPECT_EQ(ImagePixels(image, kWidth, kHeight, ImagePart::kSignature), expected);
}

struct Lecture {
  Suite suite;
  CaseSpec spec;  // directional/backlit
};

Lecture LectureCase() {
  Lecture out;
  auto bindings = LoadBindings(kProject / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  if (!bindings) return out;
  auto cases = LoadCases(kProject / "cases", *bindings);
  EXPECT_TRUE(cases) << cases.error().message;
  if (!cases) return out;
  out.suite.bindings = std::move(*bindings);
  for (const CaseSpec& spec : *cases) {
    if (spec.id == "directional/backlit") out.spec = spec;
  }
  EXPECT_EQ(out.spec.id, "directional/backlit");
  return out;
}

// The vocabulary is the own shader's mutants in a fixed order: two objects give the same list.
TEST(MutantImages, TheVocabularyIsTheOwnShadersMutantsInAFixedOrder) {
  const Lecture lecture = LectureCase();
  MutantImages a(testing::TheCompiler(), testing::TheRenderer(), lecture.suite, {}, "driver");
  MutantImages b(testing::TheCompiler(), testing::TheRenderer(), lecture.suite, {}, "driver");
  auto first = a.MutantsOf("directional");
  auto second = b.MutantsOf("directional");
  ASSERT_TRUE(first && second);
  ASSERT_GT(first->size(), 20u);
  ASSERT_EQ(first->size(), second->size());
  for (std::size_t i = 0; i < first->size(); ++i) {
    EXPECT_EQ((*first)[i].text, (*second)[i].text) << i;
  }
  EXPECT_EQ((*first)[0].stage, Stage::kVertex);
  EXPECT_FALSE(a.MutantsOf("no_such_shader"));
}

// An image from the cache folder is the image drawn; a cache file that is cut short, altered,
// of another format or a folder is not taken: the image is drawn again (the same) and the file
// replaced by a sound one, which a fresh object then reads without drawing.
TEST(MutantImages, ACorruptCacheFileIsDrawnAgainAndReplaced) {
  const Lecture lecture = LectureCase();
  const TempFolder scratch;
  const fs::path cache = scratch.root() / "cache";
  // The first mutant that compiles and draws the case (some do not compile).
  std::size_t index = 0;
  {
    MutantImages in_memory(testing::TheCompiler(), testing::TheRenderer(), lecture.suite, {},
                           "driver");
    for (;; ++index) {
      auto image = in_memory.Image(lecture.spec, index, ImagePart::kWhole);
      ASSERT_TRUE(image) << image.error().message;
      if (*image) break;
    }
  }
  std::vector<float> drawn;
  {
    MutantImages images(testing::TheCompiler(), testing::TheRenderer(), lecture.suite, cache,
                        "driver");
    auto image = images.Image(lecture.spec, index, ImagePart::kWhole);
    ASSERT_TRUE(image) << image.error().message;
    ASSERT_TRUE(*image);
    drawn = **image;
    EXPECT_EQ(images.loaded(), 1);
  }
  ASSERT_EQ(std::distance(fs::directory_iterator(cache), fs::directory_iterator()), 1);
  const fs::path file = fs::directory_iterator(cache)->path();
  const std::string sound = [&] {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const auto write = [&](const std::string& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  };
  std::string flipped = sound;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x40);
  std::string other = sound;
  other[0] = 'S';
  for (const auto& [what, bytes] : std::vector<std::pair<std::string, std::string>>{
           {"cut short", sound.substr(0, sound.size() - 7)},
           {"a byte altered", flipped},
           {"another format", other},
           {"empty", ""}}) {
    SCOPED_TRACE(what);
    write(bytes);
    MutantImages images(testing::TheCompiler(), testing::TheRenderer(), lecture.suite, cache,
                        "driver");
    auto image = images.Image(lecture.spec, index, ImagePart::kWhole);
    ASSERT_TRUE(image) << image.error().message;
    ASSERT_TRUE(*image);
    EXPECT_EQ(**image, drawn);
    EXPECT_EQ(images.loaded(), 1) << "taken from the bad file";
  }
  MutantImages reader(testing::TheCompiler(), testing::TheRenderer(), lecture.suite, cache,
                      "driver");
  auto image = reader.Image(lecture.spec, index, ImagePart::kWhole);
  ASSERT_TRUE(image && *image);
  EXPECT_EQ(**image, drawn);
  EXPECT_EQ(reader.loaded(), 0) << "the replaced file was not taken";
  // Another driver's image is never taken.
  MutantImages other_driver(testing::TheCompiler(), testing::TheRenderer(), lecture.suite, cache,
                            "another driver");
  ASSERT_TRUE(other_driver.Image(lecture.spec, index, ImagePart::kWhole));
  EXPECT_EQ(other_driver.loaded(), 1);
  // A folder where the file should be is no image either; drawing goes on without the cache.
  fs::remove(file);
  fs::create_directory(file);
  MutantImages beside_a_folder(testing::TheCompiler(), testing::TheRenderer(), lecture.suite,
                               cache, "driver");
  auto again = beside_a_folder.Image(lecture.spec, index, ImagePart::kWhole);
  ASSERT_TRUE(again && *again);
  EXPECT_EQ(**again, drawn);
}

}  // namespace
}  // namespace shadecheck
