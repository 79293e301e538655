// A report's images: per case, expected, actual and heat-map PNGs under images/, named by a stem
// made from the case id (docs/report.md).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "harness/report/report.h"
#include "harness/results/case_result.h"

namespace shadecheck {

/// The name a case's image stem is made from: `id`, or `submission/id` for a submission's case.
std::string StemName(std::string_view submission, std::string_view id);

/// The name a case's image stem is made from, unique to the (submission, id) pair: ImageStem(id),
/// or for a submission's case the submission written injectively (each `/` as `_`, each other
/// byte outside [A-Za-z0-9.] as `-` and two hex digits), `--`, then ImageStem(id). Submissions
/// whose names differ (`x_y`, `x/y`) never share a stem, in whatever order they are given.
std::string CaseStemName(std::string_view submission, std::string_view id);

/// ImageStem of each name, in order, a stem already taken getting "-2", "-3", ...; computed over
/// a whole run before sharding so that every shard names a case's images alike.
std::vector<std::string> UniqueStems(const std::vector<std::string>& names);

/// The image paths `result` gets with `stem`: those of the images it holds data for.
CaseImages PlannedImages(const CaseResult& result, std::string_view stem);

/// Writes the PNGs `result` holds data for into `dir`/images, named by `stem`; returns their paths.
Result<CaseImages> WriteCaseImages(const CaseResult& result, std::string_view stem,
                                   const std::filesystem::path& dir);

/// Writes an RGBA float image (row 0 at the bottom) as an 8-bit PNG, top row first, clamped to
/// [0, 1]: bytes are round(255 * v), no transfer function applied, NaN written as 0.
Result<void> WritePng(const std::filesystem::path& file, int width, int height,
                      const std::vector<float>& rgba);

/// Largest report image read back (to copy it in `merge`, to embed it with --inline-images), in
/// bytes: twice the 64 MiB of the largest case's image, 4096 x 4096 RGBA bytes stored uncompressed.
inline constexpr std::uint64_t kMaxImageFileBytes = std::uint64_t{128} << 20;

/// The PNG `relative` names in the report folder `dir`, as a report or journal names it: inside
/// `dir` (ResolveInside) and read as ReadFile reads (harness/io/file_reader.h). Fails naming the
/// path and why; the caller adds the file that named it.
Result<std::string> ReadReportImage(const std::filesystem::path& dir, const std::string& relative);

/// The opaque heat-map colour (RGBA bytes) of one CompareResult::error_map value compared with
/// `tolerance`: black -> blue up to the tolerance, red -> yellow -> white above it, log-scaled
/// from tolerance / 16 to 1; NaN (excluded) is mid grey. docs/report.md shows the ramp.
std::array<std::uint8_t, 4> HeatmapColor(float error, double tolerance);

/// File name stem for a case id's images: the id with every character outside [A-Za-z0-9._-]
/// replaced by '_' ("directional/a[x=1]" -> "directional_a_x_1_"); an empty id gives "_".
/// Within one report, a stem already taken by an earlier case gets "-2", "-3", ... appended.
std::string ImageStem(std::string_view case_id);

}  // namespace shadecheck
