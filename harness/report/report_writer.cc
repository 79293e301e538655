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

#include "harness/report/html_writer.h"
#include "harness/report/junit_writer.h"
#include "harness/report/profile_json.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr int kChannels = 4;                           // RGBA
constexpr double kMaxByte = 255.0;                     // 8-bit PNG channels
constexpr int kJsonIndent = 2;                         // report.json is read by people too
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

std::vector<std::string> StemNames(const RunResult& run) {
  std::vector<std::string> names;
  for (const CaseResult& result : run.cases)
    names.push_back(StemName(result.submission, result.id));
  return names;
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

// Encodes 8-bit RGBA rows, top row first, as PNG and writes them to `file`.
Result<void> WritePngBytes(const fs::path& file, int width, int height,
                           const std::vector<std::uint8_t>& rows) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGBA;
  // Report images favour encoding time over size (a few failing cases' images per run).
  image.flags = PNG_IMAGE_FLAG_FAST;
  // Encoded once into a buffer of libpng's bound (asking for the size first encodes twice).
  std::string encoded(PNG_IMAGE_PNG_SIZE_MAX(image), '\0');
  png_alloc_size_t size = encoded.size();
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

}  // namespace

nlohmann::ordered_json EnvironmentJson(const Environment& environment) {
  nlohmann::ordered_json json;
  json["backend"] = environment.backend;
  json["frontend"] = environment.frontend;
  json["renderer"] = environment.renderer;
  json["gl_version"] = environment.gl_version;
  json["glslang_version"] = environment.glslang_version;
  json["spirv_tools_version"] = environment.spirv_tools_version;
  return json;
}

nlohmann::ordered_json CaseJson(const ReportCase& reported) {
  const CaseResult& result = reported.result;
  nlohmann::ordered_json json;
  json["id"] = result.id;
  json["submission"] = result.submission;
  json["shader"] = result.shader;
  json["path"] = result.path;
  if (!result.description.empty()) json["description"] = result.description;
  if (!result.effects.empty()) json["effects"] = result.effects;
  json["status"] = StatusName(result.status);
  if (reported.points) json["points"] = *reported.points;
  if (!result.matched.empty()) json["matched"] = result.matched;
  if (!result.corrections.empty()) json["corrections"] = result.corrections;
  if (!result.notes.empty()) json["notes"] = result.notes;
  if (result.retried) json["retried"] = true;
  if (!result.comparison.has_value() && result.status != CaseStatus::kPass &&
      result.status != CaseStatus::kFail && result.status != CaseStatus::kXfail) {
    json["message"] = result.message;
    return json;
  }
  if (!result.message.empty()) json["message"] = result.message;
  if (result.comparison.has_value()) {
    json["metrics"] = MetricsJson(*result.comparison);
    json["metrics"]["depth_ties"] = result.depth_ties;
  }
  if (reported.images.any()) {
    nlohmann::ordered_json images = nlohmann::ordered_json::object();
    if (!reported.images.expected.empty()) images["expected"] = reported.images.expected;
    if (!reported.images.actual.empty()) images["actual"] = reported.images.actual;
    if (!reported.images.heatmap.empty()) images["heatmap"] = reported.images.heatmap;
    json["images"] = std::move(images);
  }
  return json;
}

std::string_view ChangeKindName(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::kNewFailure:
      return "new_failure";
    case ChangeKind::kFix:
      return "fix";
    case ChangeKind::kChangedStatus:
      return "changed_status";
    case ChangeKind::kChangedError:
      return "changed_error";
  }
  return "?";
}

nlohmann::ordered_json RegressionJson(const Regression& regression) {
  nlohmann::ordered_json json;
  json["path"] = regression.baseline;
  const auto count = [&regression](ChangeKind kind) {
    return std::count_if(regression.changes.begin(), regression.changes.end(),
                         [kind](const Change& change) { return change.kind == kind; });
  };
  json["new_failures"] = count(ChangeKind::kNewFailure);
  json["fixes"] = count(ChangeKind::kFix);
  json["changed_statuses"] = count(ChangeKind::kChangedStatus);
  json["changed_errors"] = count(ChangeKind::kChangedError);
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  for (const Change& change : regression.changes) {
    nlohmann::ordered_json entry;
    entry["id"] = change.id;
    entry["submission"] = change.submission;
    entry["kind"] = ChangeKindName(change.kind);
    const auto side = [](std::optional<CaseStatus> status, std::optional<double> error) {
      if (!status) return nlohmann::ordered_json(nullptr);
      nlohmann::ordered_json state;
      state["status"] = StatusName(*status);
      if (error) state["max_abs_error"] = FiniteOrNull(*error);
      return state;
    };
    entry["before"] = side(change.before, change.before_error);
    entry["after"] = side(change.after, change.after_error);
    changes.push_back(std::move(entry));
  }
  json["changes"] = std::move(changes);
  return json;
}

nlohmann::ordered_json ReportJson(const Report& report) {
  nlohmann::ordered_json json;
  json["schema_version"] = kReportSchemaVersion;

  json["environment"] = EnvironmentJson(report.environment);

  if (report.shard) {
    nlohmann::ordered_json shard;
    shard["index"] = report.shard->index;
    shard["total"] = report.shard->total;
    shard["run_cases"] = report.shard->run_cases;
    json["shard"] = std::move(shard);
  }

  const StatusCounts counts = CountStatuses(report);
  nlohmann::ordered_json summary;
  summary["passed"] = counts.passed;
  summary["failed"] = counts.failed;
  summary["xfail"] = counts.xfail;
  summary["disagree"] = counts.disagree;
  summary["errors"] = counts.errors;
  summary["skipped"] = counts.skipped;
  // grade's statuses, only in reports that have them (a run's report keeps its keys).
  if (counts.timeouts > 0) summary["timeouts"] = counts.timeouts;
  if (counts.crashes > 0) summary["crashes"] = counts.crashes;
  if (counts.missing > 0) summary["missing"] = counts.missing;
  summary["total"] = report.cases.size();
  json["summary"] = std::move(summary);

  if (report.regression) json["baseline"] = RegressionJson(*report.regression);
  if (!report.profile.is_null()) json["profile"] = report.profile;

  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const ReportCase& reported : report.cases) cases.push_back(CaseJson(reported));
  json["cases"] = std::move(cases);
  return json;
}

nlohmann::ordered_json ReportJson(const RunResult& run) {
  Report report;
  report.environment = run.environment;
  const std::vector<std::string> stems = UniqueStems(StemNames(run));
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    report.cases.push_back(ToReportCase(run.cases[i], PlannedImages(run.cases[i], stems[i])));
  }
  if (run.profiled) report.profile = ProfileJson(run);
  return ReportJson(report);
}

void StatusCounts::Add(CaseStatus status, std::int64_t n) {
  switch (status) {
    case CaseStatus::kSkip:
      skipped += n;
      break;
    case CaseStatus::kPass:
      passed += n;
      break;
    case CaseStatus::kXfail:
      xfail += n;
      break;
    case CaseStatus::kFail:
      failed += n;
      break;
    case CaseStatus::kError:
      errors += n;
      break;
    case CaseStatus::kDisagree:
      disagree += n;
      break;
    case CaseStatus::kTimeout:
      timeouts += n;
      break;
    case CaseStatus::kCrash:
      crashes += n;
      break;
    case CaseStatus::kMissing:
      missing += n;
      break;
  }
}

StatusCounts CountStatuses(const Report& report) {
  StatusCounts counts;
  for (const ReportCase& reported : report.cases) counts.Add(reported.result.status);
  return counts;
}

std::string StemName(std::string_view submission, std::string_view id) {
  return submission.empty() ? std::string(id) : std::string(submission) + "/" + std::string(id);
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

ReportCase ToReportCase(CaseResult result, CaseImages images) {
  result.width = 0;
  result.height = 0;
  result.expected = std::vector<float>();  // not `= {}`, which keeps the capacity
  result.actual = std::vector<float>();
  if (result.comparison) result.comparison->error_map = std::vector<float>();
  return ReportCase{std::move(result), std::move(images), std::nullopt};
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

Result<void> WriteReportFiles(const Report& report, const fs::path& dir) {
  if (auto created = CreateFolder(dir); !created) {
    return created;
  }
  if (auto created = CreateFolder(dir / kImagesFolder); !created) {
    return created;
  }
  if (auto written = WriteFileAtomically(dir / kHtmlReportFile, HtmlReport(report)); !written) {
    return written;
  }
  if (auto written = WriteFileAtomically(dir / kJunitFile, JunitXml(report)); !written) {
    return written;
  }
  const std::string text =
      ReportJson(report).dump(kJsonIndent, ' ', false, nlohmann::json::error_handler_t::replace) +
      "\n";
  return WriteFileAtomically(dir / kReportFile, text);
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
  Report report;
  report.environment = run.environment;
  const std::vector<std::string> stems = UniqueStems(StemNames(run));
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    auto images = WriteCaseImages(run.cases[i], stems[i], dir);
    if (!images) return std::unexpected(images.error());
    report.cases.push_back(ToReportCase(run.cases[i], *images));
  }
  return WriteReportFiles(report, dir);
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
