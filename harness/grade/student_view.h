// What students see of a case on a grading platform, as the rubric's [visibility], [names] and
// [images] tables say (docs/grading.md, "Rubric"; docs/platforms.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/result.h"
#include "harness/grade/glob_table.h"

namespace shadecheck {

/// When a student sees a case, as the rubric's [visibility] says: Gradescope's four visibilities
/// (its "Autograder Specifications"). PrairieLearn and GitHub Classroom show every test at once:
/// there a case that is not kVisible is given without its name, message and images, its points
/// still counting (docs/platforms.md).
/// Ordered by how much it hides, so that the larger of two is the more hidden.
enum class Visibility { kVisible, kAfterDueDate, kAfterPublished, kHidden };

/// "visible", "hidden", "after_due_date", "after_published".
std::string_view VisibilityName(Visibility visibility);

/// The visibility spelt `name`, or nullopt.
std::optional<Visibility> ParseVisibility(std::string_view name);

/// One of a failing case's images in the report folder (docs/report.md).
enum class ImageKind { kExpected, kActual, kHeatmap };

/// "expected", "actual", "heatmap": the spelling of [images].
std::string_view ImageKindName(ImageKind kind);

/// The images of a failing visible case students see unless [images] says otherwise: what they
/// drew and where it is wrong; not the expected image, which shows the answer.
inline constexpr std::array kDefaultImages = {ImageKind::kActual, ImageKind::kHeatmap};

/// The longest name [names] gives, in bytes: a test's name is one line of a list on every
/// platform; its message carries the rest.
inline constexpr std::size_t kMaxTestNameBytes = 200;

/// The rubric's tables that ReadStudentViewRules reads: [visibility], [names], [images].
inline constexpr std::array<std::string_view, 3> kStudentViewTables = {"visibility", "names",
                                                                       "images"};

/// What students see of one case (or, for its name, one [points] entry).
struct StudentView {
  Visibility visibility = Visibility::kVisible;
  std::string name;  // [names]' name; empty: the case's id (a group's glob)
  std::vector<ImageKind> images{kDefaultImages.begin(), kDefaultImages.end()};  // in this order
};

/// The rubric's three tables of what students see, each in file order.
struct StudentViewRules {
  std::vector<GlobRule<Visibility>> visibility;          // none: every case visible
  std::vector<GlobRule<std::string>> names;              // none: every test named by its id or glob
  std::vector<GlobRule<std::vector<ImageKind>>> images;  // none: kDefaultImages everywhere
};

/// Reads [visibility] (glob = a visibility name), [names] (glob = a one-line non-empty name of at
/// most kMaxTestNameBytes, no control character) and [images] (glob = an array of distinct image
/// kinds, empty for none) from the rubric `root` read from `path`. Globs of [visibility] and
/// [images] must match one of `case_ids`; those of [names] one of `case_ids` or of `points_keys`
/// (a group's name, with `tests = "per_group"`). Fails with `path:line:col: what is wrong`.
Result<StudentViewRules> ReadStudentViewRules(const std::string& path, const toml::table& root,
                                              const std::vector<std::string>& case_ids,
                                              const std::vector<std::string>& points_keys);

/// What students see of case `id`: each table's rule for it (RuleFor), else the default.
StudentView ViewOf(const StudentViewRules& rules, std::string_view id);

/// The [names] name of `id` (a case id or a [points] key), or empty.
std::string NameOf(const StudentViewRules& rules, std::string_view id);

}  // namespace shadecheck
