#include "harness/report/report_writer.h"

#include <fcntl.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <set>
#include <system_error>
#include <utility>

#include "harness/report/profile_json.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr int kChannels = 4;        // RGBA
constexpr double kMaxByte = 255.0;  // 8-bit PNG channels
constexpr int kJsonIndent = 2;      // report.json is read by people too
constexpr std::string_view kReportFile = "report.json";
constexpr std::string_view kImagesFolder = "images";
constexpr std::string_view kTemporarySuffix = ".tmp";  // beside its target, renamed over it
constexpr mode_t kFileMode = 0644;

// Heat-map ramp (docs/report.md): log-scaled from tolerance / 16 (black) through the tolerance
// (blue, then a jump to red) to an error of 1 (white).
constexpr double kHeatmapBelowTolerance = 16.0;  // the ramp starts this far below the tolerance
constexpr double kHeatmapTop = 1.0;              // errors from here on are white
constexpr double kHeatmapMinTolerance = 1.0 / 16777216.0;  // 2^-24: floor for a zero tolerance
constexpr std::uint8_t kOpaque = 255;
constexpr std::uint8_t kExcludedGrey = 128;  // NaN (excluded) pixels: not on the ramp

std::string SystemError(const fs::path& path, std::string_view what, int error_number) {
  return path.string() + ": " + std::string(what) + ": " +
         std::generic_category().message(error_number);
}

std::string_view ChannelName(int channel) {
  constexpr std::string_view kNames[kChannels] = {"r", "g", "b", "a"};
  return kNames[channel];
}

nlohmann::ordered_json FiniteOrNull(double value) {
  if (std::isfinite(value)) {
    return value;
  }
  return nullptr;
}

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

// One stem per case, in run order; a stem taken by an earlier case gets "-2", "-3", ...
std::vector<std::string> UniqueStems(const RunResult& run) {
  std::vector<std::string> stems;
  std::set<std::string> taken;
  for (const CaseResult& result : run.cases) {
    const std::string base = ImageStem(result.id);
    std::string stem = base;
    for (int n = 2; taken.contains(stem); ++n) {
      stem = base + "-" + std::to_string(n);
    }
    taken.insert(stem);
    stems.push_back(std::move(stem));
  }
  return stems;
}

nlohmann::ordered_json MetricsJson(const CompareResult& comparison) {
  nlohmann::ordered_json metrics;
  metrics["compared"] = comparison.compared;
  metrics["excluded"] = comparison.excluded;
  metrics["over_tolerance"] = comparison.over_tolerance;
  metrics["non_finite"] = comparison.non_finite;
  metrics["fraction_over"] = comparison.fraction_over;
  metrics["max_abs_error"] = FiniteOrNull(comparison.max_abs_error);
  if (comparison.max_x >= 0 && comparison.max_y >= 0) {
    metrics["max_pixel"] = {comparison.max_x, comparison.max_y};
  } else {
    metrics["max_pixel"] = nullptr;
  }
  if (comparison.max_channel >= 0 && comparison.max_channel < kChannels) {
    metrics["max_channel"] = ChannelName(comparison.max_channel);
  } else {
    metrics["max_channel"] = nullptr;
  }
  metrics["rmse"] = FiniteOrNull(comparison.rmse);
  metrics["tolerance"] = comparison.abs_tolerance;
  if (comparison.used_bands) {
    metrics["ambiguous"] = comparison.ambiguous;
    metrics["undefined"] = comparison.undefined;
    metrics["band_median"] = comparison.band_median;
    metrics["band_p99"] = comparison.band_p99;
    metrics["band_median_ulps"] = comparison.band_median_ulps;
    metrics["band_p99_ulps"] = comparison.band_p99_ulps;
    const WorstPixel& w = comparison.worst;
    if (w.x >= 0) {
      nlohmann::ordered_json worst;
      worst["pixel"] = {w.x, w.y};
      worst["channel"] = ChannelName(w.channel);
      worst["expected"] = w.expected;
      worst["band"] = {FiniteOrNull(w.lo), FiniteOrNull(w.hi)};
      worst["actual"] = FiniteOrNull(w.actual);
      worst["margin"] = FiniteOrNull(w.margin);
      metrics["worst"] = std::move(worst);
    }
  }
  return metrics;
}

nlohmann::ordered_json CaseJson(const CaseResult& result, std::string_view stem) {
  nlohmann::ordered_json json;
  json["id"] = result.id;
  json["shader"] = result.shader;
  json["path"] = result.path;
  if (!result.description.empty()) json["description"] = result.description;
  json["status"] = StatusName(result.status);
  if (result.status == CaseStatus::kError) {
    json["message"] = result.message;
    return json;
  }
  if (!result.message.empty()) json["message"] = result.message;
  if (result.comparison.has_value()) {
    json["metrics"] = MetricsJson(*result.comparison);
    json["metrics"]["depth_ties"] = result.depth_ties;
  }
  const AvailableImages available = ImagesOf(result);
  if (available.any()) {
    nlohmann::ordered_json images = nlohmann::ordered_json::object();
    if (available.expected) {
      images["expected"] = ImageFile(stem, "expected");
    }
    if (available.actual) {
      images["actual"] = ImageFile(stem, "actual");
    }
    if (available.heatmap) {
      images["heatmap"] = ImageFile(stem, "heatmap");
    }
    json["images"] = std::move(images);
  }
  return json;
}

// Writes `bytes` to `file` through `file`.tmp, fsync and rename: `file` is whole or absent.
Result<void> WriteFileAtomically(const fs::path& file, std::string_view bytes) {
  fs::path temporary = file;
  temporary += kTemporarySuffix;
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, kFileMode);
  if (fd < 0) {
    return Fail(SystemError(temporary, "cannot create file", errno));
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) {
      const int error_number = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      return Fail(SystemError(temporary, "cannot write", error_number));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int error_number = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    return Fail(SystemError(temporary, "cannot sync", error_number));
  }
  if (::close(fd) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    return Fail(SystemError(temporary, "cannot close", error_number));
  }
  if (::rename(temporary.c_str(), file.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    return Fail(SystemError(file, "cannot rename the temporary file to it", error_number));
  }
  return {};
}

// Encodes 8-bit RGBA rows, top row first, as PNG and writes them to `file`.
Result<void> WritePngBytes(const fs::path& file, int width, int height,
                           const std::vector<std::uint8_t>& rows) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  if (png_image_write_to_memory(&image, nullptr, &size, 0, rows.data(), 0, nullptr) == 0) {
    return Fail(file.string() + ": cannot encode PNG: " + image.message);
  }
  std::string encoded(size, '\0');
  if (png_image_write_to_memory(&image, encoded.data(), &size, 0, rows.data(), 0, nullptr) == 0) {
    return Fail(file.string() + ": cannot encode PNG: " + image.message);
  }
  encoded.resize(size);
  return WriteFileAtomically(file, encoded);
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

Result<void> CreateFolder(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    return Fail(dir.string() + ": cannot create folder: " + error.message());
  }
  if (!fs::is_directory(dir, error)) {
    return Fail(dir.string() +
                ": cannot create folder: " + std::generic_category().message(ENOTDIR));
  }
  return {};
}

Result<void> WriteCaseImages(const CaseResult& result, std::string_view stem, const fs::path& dir) {
  const AvailableImages available = ImagesOf(result);
  if (available.expected) {
    if (auto written = WritePng(dir / ImageFile(stem, "expected"), result.width, result.height,
                                result.expected);
        !written) {
      return written;
    }
  }
  if (available.actual) {
    if (auto written =
            WritePng(dir / ImageFile(stem, "actual"), result.width, result.height, result.actual);
        !written) {
      return written;
    }
  }
  if (available.heatmap) {
    if (auto written = WriteHeatmap(dir / ImageFile(stem, "heatmap"), result.width, result.height,
                                    result.comparison->error_map, result.comparison->abs_tolerance);
        !written) {
      return written;
    }
  }
  return {};
}

}  // namespace

nlohmann::ordered_json ReportJson(const RunResult& run) {
  nlohmann::ordered_json report;
  report["schema_version"] = kReportSchemaVersion;

  nlohmann::ordered_json environment;
  environment["backend"] = run.environment.backend;
  environment["renderer"] = run.environment.renderer;
  environment["gl_version"] = run.environment.gl_version;
  environment["glslang_version"] = run.environment.glslang_version;
  environment["spirv_tools_version"] = run.environment.spirv_tools_version;
  report["environment"] = std::move(environment);

  const auto count = [&run](CaseStatus status) {
    return std::count_if(run.cases.begin(), run.cases.end(),
                         [status](const CaseResult& result) { return result.status == status; });
  };
  nlohmann::ordered_json summary;
  summary["passed"] = count(CaseStatus::kPass);
  summary["failed"] = count(CaseStatus::kFail);
  summary["xfail"] = count(CaseStatus::kXfail);
  summary["errors"] = count(CaseStatus::kError);
  summary["total"] = run.cases.size();
  report["summary"] = std::move(summary);

  const std::vector<std::string> stems = UniqueStems(run);
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    cases.push_back(CaseJson(run.cases[i], stems[i]));
  }
  report["cases"] = std::move(cases);
  if (run.profiled) report["profile"] = ProfileJson(run);
  return report;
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

Result<void> WriteReport(const RunResult& run, const fs::path& dir) {
  if (auto created = CreateFolder(dir); !created) {
    return created;
  }
  if (auto created = CreateFolder(dir / kImagesFolder); !created) {
    return created;
  }
  const std::vector<std::string> stems = UniqueStems(run);
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    if (auto written = WriteCaseImages(run.cases[i], stems[i], dir); !written) {
      return written;
    }
  }
  const std::string text =
      ReportJson(run).dump(kJsonIndent, ' ', false, nlohmann::json::error_handler_t::replace) +
      "\n";
  return WriteFileAtomically(dir / kReportFile, text);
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

}  // namespace shadecheck
