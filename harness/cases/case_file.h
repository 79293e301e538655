// Case files (cases/**/*.toml): a shader and a scene, optionally swept over parameters.
// The format is documented key by key in docs/cases.md.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "harness/cases/binding.h"
#include "core/result.h"
#include "core/value.h"
#include "harness/scene/scene.h"
#include "reference/correction.h"

namespace shadecheck {

/// A uniform value a case sets by name, overriding its binding.
struct UniformOverride {
  Value value;  // integer -> kInt, float -> kFloat, array of 2/3/4 -> vecN, 9 -> mat3, 16 -> mat4
  SourcePos where;  // the value in the case file (or in its [sweep])
};

/// What a case expects of its pixels' bands beyond passing ([expect] pixels; the hard cases).
enum class PixelExpectation {
  kAny,        // no expectation (the default)
  kDefined,    // no pixel ambiguous or undefined
  kAmbiguous,  // some pixel ambiguous (both branches allowed), none undefined
  kUndefined,  // some pixel undefined, flagged
};

/// How far a golden case's output may stray from its recorded image ([golden], docs/cases.md):
/// a pixel is over when a channel differs by more than abs + rel * |golden|; the case passes when
/// at most share_over of its pixels are over and, if given, the RMSE over every channel of every
/// pixel is at most rmse. All zero: the same image, bit for bit but for the sign of zero.
struct GoldenTolerance {
  double abs = 0.0;
  double rel = 0.0;
  std::optional<double> rmse;
  double share_over = 0.0;
};

/// One runnable case: a sweep expands one file into several.
struct CaseSpec {
  std::string id;           // "directional/backlit" or "directional/backlit[material.shininess=8]"
  std::string shader;       // binding name
  std::string path;         // the case file, as found under the cases folder
  std::string description;  // free text from the file
  Scene scene;
  std::map<std::string, UniformOverride, std::less<>> overrides;
  std::vector<std::pair<std::string, std::string>> params;  // sweep parameter -> value as printed
  SourcePos where;  // the file's `shader` key, where errors about the whole case point
  reference::CorrectionSet corrections;  // [reference]'s corrections of the lecture's defects
  // [reference] provoking_vertex: the convention the reference assumes when given ([raster]'s else)
  std::optional<ProvokingVertex> reference_provoking_vertex;
  bool expect_xfail = false;  // [expect] status = "xfail": the case is known to fail
  std::string expect_reason;  // why, one line; empty unless expect_xfail
  PixelExpectation expect_pixels = PixelExpectation::kAny;  // [expect] pixels
  // `points = 0`: informational, in no score, and exempt from the rule that a case has a defined
  // pixel (harness/runner/definedness.h).
  bool informational = false;
  SourcePos informational_where;  // its `points` key
  // [expect] status = "golden": judged against the image `run --record` stored, not a formula.
  bool golden = false;
  GoldenTolerance golden_tolerance;
};

/// Where a golden case's image is stored: beside its case file, named after the file and, for a
/// sweep, its parameters: `head_on.golden.exr`, `sweep[material.shininess=8].golden.exr`.
std::filesystem::path GoldenImagePath(const CaseSpec& spec);

/// The [reference] key of the provoking-vertex convention the reference assumes ("first" or
/// "last"), which may differ from [raster]'s; its other keys are corrections
/// (reference/correction.h).
inline constexpr std::string_view kProvokingVertexOption = "provoking_vertex";

/// Unit world direction towards a light `elevation_degrees` above the quad's plane (z = 0; 90 is
/// +z) and `azimuth_degrees` around +z from +x towards +y: (cos el cos az, cos el sin az, sin el).
glm::dvec3 DirectionFromAngles(double elevation_degrees, double azimuth_degrees);

/// Parses one case file against the known shaders.
Result<std::vector<CaseSpec>> LoadCaseFile(
    const std::filesystem::path& file, const std::filesystem::path& root,
    const std::map<std::string, ShaderBinding, std::less<>>& bindings);

/// The ids of the informational cases (`points = 0`) among `cases`.
std::set<std::string, std::less<>> InformationalIds(const std::vector<CaseSpec>& cases);

/// The grading rubric's file name in a case folder, which LoadCases skips (docs/grading.md).
inline constexpr std::string_view kRubricFile = "rubric.toml";

/// Every `*.toml` under `dir` (recursively) but `dir`/kRubricFile, cases sorted by id without its
/// parameters, a sweep's cases in expansion order; the first bad file (in path order) or a
/// duplicate id fails it all.
Result<std::vector<CaseSpec>> LoadCases(
    const std::filesystem::path& dir,
    const std::map<std::string, ShaderBinding, std::less<>>& bindings);

}  // namespace shadecheck
