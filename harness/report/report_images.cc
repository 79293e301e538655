#include "harness/report/report_images.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <set>
#include <utility>

#include "harness/io/atomic_file.h"
#include "harness/report/png_scale.h"
#include "harness/io/file_reader.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxByte = 255.0;  // 8-bit PNG channels
constexpr FileKind kImageFileKind{"the image", kMaxImageFileBytes};

// Heat-map ramp (docs/report.md): log-scaled from tolerance / 16 (black) through the tolerance
// (blue, then a jump to red) to an error of 1 (white).
constexpr double kHeatmapBelowTolerance = 16.0;  // the ramp starts this far below the tolerance
constexpr double kHeatmapTop = 1.0;              // errors from here on are white
constexpr double kHeatmapMinTolerance = 1.0 / 16777216.0;  // 2^-24: floor for a zero tolerance
constexpr std::uint8_t kOpaque = 255;
constexpr std::uint8_t kExcludedGrey = 128;  // NaN (excluded) pixels: not on the ramp

std::uint8_t ToByte(double unit) {
  if (std::isnan(unit)) {
    return 0;
  }
  return static_cast<std::uint8_t>(std::lround(std::clamp(unit, 0.0, 1.0) * kMaxByte));
}

std::size_t PixelCount(int width, int height) {
  return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

// Index of pixel (x, y) in a row-major image `width` pixels wide.
std::size_t PixelIndex(int x, int y, int width) {
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
         static_cast<std::size_t>(x);
}

// Which of a failing case's images the report holds: those whose data has the case's size.
struct AvailableImages {
  bool expected = false;
  bool actual = false;
  bool heatmap = false;

  bool any() const { return expected || actual || heatmap; }
};

AvailableImages ImagesOf(const CaseResult& result) {
  AvailableImages images;
  // The runner keeps images of failing cases (and of all with `run --all-images`).
  if (result.status == CaseStatus::kError || result.width <= 0 || result.height <= 0) {
    return images;
  }
  const std::size_t pixels = PixelCount(result.width, result.height);
  images.expected = result.expected.size() == pixels * kChannels;
  images.actual = result.actual.size() == pixels * kChannels;
  images.heatmap = result.comparison.has_value() && result.comparison->error_map.size() == pixels;
  return images;
}

// "images/STEM.KIND.png", relative to the report folder.
std::string ImageFile(std::string_view stem, std::string_view kind) {
  return std::string(kImagesFolder) + "/" + std::string(stem) + "." + std::string(kind) + ".png";
}

// Encodes 8-bit RGBA rows, top row first, as PNG and writes them to `file`.
Result<void> WritePngBytes(const fs::path& file, int width, int height,
                           const std::vector<std::uint8_t>& rows) {
  // Report images favour encoding time over size (a few failing cases' images per run).
  auto encoded = EncodePng(width, height, rows.data(), /*fast=*/true);
  if (!encoded) return Fail(file.string() + ": " + encoded.error().message);
  return WriteFileAtomically(file, *encoded);
}

Result<void> CheckSize(const fs::path& file, int width, int height, std::size_t values,
                       std::size_t per_pixel) {
  if (width <= 0 || height <= 0) {
    return Fail(file.string() + ": cannot write a " + std::to_string(width) + "x" +
                std::to_string(height) + " image");
  }
  if (values != PixelCount(width, height) * per_pixel) {
    return Fail(file.string() + ": image data has " + std::to_string(values) + " values, not " +
                std::to_string(PixelCount(width, height) * per_pixel) + " for " +
                std::to_string(width) + "x" + std::to_string(height));
  }
  return {};
}

Result<void> WriteHeatmap(const fs::path& file, int width, int height,
                          const std::vector<float>& error_map, double tolerance) {
  if (auto size = CheckSize(file, width, height, error_map.size(), 1); !size) {
    return size;
  }
  std::vector<std::uint8_t> rows;
  rows.reserve(PixelCount(width, height) * kChannels);
  for (int row = height - 1; row >= 0; --row) {  // input row 0 is the bottom
    for (int x = 0; x < width; ++x) {
      const std::array<std::uint8_t, kChannels> color =
          HeatmapColor(error_map[PixelIndex(x, row, width)], tolerance);
      rows.insert(rows.end(), color.begin(), color.end());
    }
  }
  return WritePngBytes(file, width, height, rows);
}

}  // namespace

std::string StemName(std::string_view submission, std::string_view id) {
  return submission.empty() ? std::string(id) : std::string(submission) + "/" + std::string(id);
}

std::string CaseStemName(std::string_view submission, std::string_view id) {
  if (submission.empty()) return ImageStem(id);
  std::string stem;
  for (const char c : submission) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isalnum(byte) != 0 || c == '.') {
      stem += c;
    } else if (c == '/') {
      stem += '_';
    } else {
      char escape[4];
      std::snprintf(escape, sizeof escape, "-%02x", byte);
      stem += escape;
    }
  }
  return stem + "--" + ImageStem(id);
}

std::vector<std::string> UniqueStems(const std::vector<std::string>& names) {
  std::vector<std::string> stems;
  std::set<std::string> taken;
  for (const std::string& name : names) {
    const std::string base = ImageStem(name);
    std::string stem = base;
    for (int n = 2; taken.contains(stem); ++n) {
      stem = base + "-" + std::to_string(n);
    }
    taken.insert(stem);
    stems.push_back(std::move(stem));
  }
  return stems;
}

CaseImages PlannedImages(const CaseResult& result, std::string_view stem) {
  const AvailableImages available = ImagesOf(result);
  CaseImages images;
  if (available.expected) images.expected = ImageFile(stem, "expected");
  if (available.actual) images.actual = ImageFile(stem, "actual");
  if (available.heatmap) images.heatmap = ImageFile(stem, "heatmap");
  return images;
}

Result<CaseImages> WriteCaseImages(const CaseResult& result, std::string_view stem,
                                   const fs::path& dir) {
  const CaseImages images = PlannedImages(result, stem);
  if (!images.any()) return images;
  if (auto created = CreateFolder(dir / kImagesFolder); !created) {
    return std::unexpected(created.error());
  }
  if (!images.expected.empty()) {
    if (auto written =
            WritePng(dir / images.expected, result.width, result.height, result.expected);
        !written) {
      return std::unexpected(written.error());
    }
  }
  if (!images.actual.empty()) {
    if (auto written = WritePng(dir / images.actual, result.width, result.height, result.actual);
        !written) {
      return std::unexpected(written.error());
    }
  }
  if (!images.heatmap.empty()) {
    if (auto written = WriteHeatmap(dir / images.heatmap, result.width, result.height,
                                    result.comparison->error_map, result.comparison->abs_tolerance);
        !written) {
      return std::unexpected(written.error());
    }
  }
  return images;
}

Result<void> WritePng(const fs::path& file, int width, int height, const std::vector<float>& rgba) {
  if (auto size = CheckSize(file, width, height, rgba.size(), kChannels); !size) {
    return size;
  }
  std::vector<std::uint8_t> rows;
  rows.reserve(rgba.size());
  for (int row = height - 1; row >= 0; --row) {  // input row 0 is the bottom
    const std::size_t begin = PixelIndex(0, row, width) * kChannels;
    const std::size_t end = begin + static_cast<std::size_t>(width) * kChannels;
    for (std::size_t i = begin; i < end; ++i) {
      rows.push_back(ToByte(rgba[i]));
    }
  }
  return WritePngBytes(file, width, height, rows);
}

std::array<std::uint8_t, 4> HeatmapColor(float error, double tolerance) {
  if (std::isnan(error)) {
    return {kExcludedGrey, kExcludedGrey, kExcludedGrey, kOpaque};
  }
  const double e = static_cast<double>(error);
  if (e <= tolerance) {  // within tolerance: black -> blue over the 16x below it
    const double bottom = tolerance / kHeatmapBelowTolerance;
    if (e <= bottom) {
      return {0, 0, 0, kOpaque};
    }
    const double s = std::log(e / bottom) / std::log(kHeatmapBelowTolerance);
    return {0, 0, ToByte(s), kOpaque};
  }
  // Over tolerance: red -> yellow -> white from the tolerance up to kHeatmapTop.
  const double base = tolerance > kHeatmapMinTolerance ? tolerance : kHeatmapMinTolerance;
  const double u = base >= kHeatmapTop ? 1.0 : std::log(e / base) / std::log(kHeatmapTop / base);
  const double clamped = std::isnan(u) ? 1.0 : std::clamp(u, 0.0, 1.0);
  if (clamped <= 0.5) {
    return {kOpaque, ToByte(2.0 * clamped), 0, kOpaque};
  }
  return {kOpaque, kOpaque, ToByte(2.0 * clamped - 1.0), kOpaque};
}

std::string ImageStem(std::string_view case_id) {
  if (case_id.empty()) {
    return "_";
  }
  std::string stem(case_id);
  for (char& c : stem) {
    const bool allowed = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                         (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    if (!allowed) {
      c = '_';
    }
  }
  return stem;
}

Result<std::string> ReadReportImage(const fs::path& dir, const std::string& relative) {
  auto file = ResolveInside(dir, relative);
  if (!file) return Fail("image " + file.error().message);
  return ReadFile(*file, kImageFileKind);
}

}  // namespace shadecheck
