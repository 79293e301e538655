// The failing cases' images in PrairieLearn's results file: data URLs, shrunk until the file stays
// under its size limit, and only then left out (docs/platforms.md, "Images").
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadecheck {

/// The text of `json`, compact (indent -1) or indented; bytes that are not UTF-8 (a student's file
/// quoted in a message) become U+FFFD instead of failing, so the file is always written.
std::string JsonText(const nlohmann::ordered_json& json, int indent = -1);

/// One image a test of the results shows.
struct TestImage {
  std::size_t test = 0;  // its index in the results' "tests"
  std::string label;     // PrairieLearn's caption
  std::string file;      // the PNG, relative to the report folder
};

/// The smallest side, in pixels, an image is shrunk to: below it a heat map no longer shows where a
/// case is wrong, and leaving images out says more.
inline constexpr int kMinImageSide = 32;

/// What AddImagesWithin did.
struct ImagesAdded {
  int shown = 0;     // images in the file
  int shrunk = 0;    // of those, how many are smaller than in the report
  int factor = 1;    // the most any was shrunk, in each direction
  int left_out = 0;  // images not in the file: too many, or unreadable
};

/// Adds `images` (PNGs under `report_dir`, in test order) to the tests of `results` as PrairieLearn
/// `images` entries ({label, url: a data:image/png;base64 URL}) while JsonText(results) stays
/// within `max_bytes`: all as they are if they fit; else all shrunk by 2, 4, 8, ... (DownscalePng's
/// box filter; none below kMinImageSide) until they fit; else, at the smallest, the first ones
/// that fit, the rest left out. A test whose images were shrunk or left out says so at the end of
/// its message, and so does the results' message. An image that cannot be read is left out.
ImagesAdded AddImagesWithin(nlohmann::ordered_json& results, const std::vector<TestImage>& images,
                            const std::filesystem::path& report_dir, std::size_t max_bytes);

}  // namespace shadecheck
