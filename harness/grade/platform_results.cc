#include "harness/grade/platform_results.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/cases/toml_fields.h"  // Choice, FormatNumber
#include "harness/grade/grade_report.h"
#include "harness/grade/platform_images.h"
#include "harness/io/atomic_file.h"

namespace shadecheck {
namespace {

using Json = nlohmann::ordered_json;

constexpr Choice<Platform> kPlatforms[] = {{"gradescope", Platform::kGradescope},
                                           {"prairielearn", Platform::kPrairieLearn},
                                           {"classroom", Platform::kClassroom}};
// PrairieLearn's format_errors listed at most: the first few say what is wrong; a hundred
// copies of one compile error would say nothing more.
constexpr std::size_t kMaxFormatErrors = 10;
// What a case that is not visible is called on a platform that cannot hide it.
constexpr std::string_view kHiddenName = "hidden case";

/// One image of a test: its caption and its file in the report folder.
struct ImageOfTest {
  std::string label;
  std::string file;
};

/// One test as every platform shows it: a case, or a rubric group of cases.
struct TestView {
  std::string name;                  // [names]' name, else the case's id or the group's glob
  std::string description;           // the case file's description, or how many of the group passed
  std::vector<std::string> shaders;  // the shaders of its cases, once each, in case order
  double points = 0.0;               // its share of the possible points (Shares)
  double earned = 0.0;               // its share of the earned points
  bool passed = false;               // every case of it passed
  CaseStatus status = CaseStatus::kPass;         // the worst of its cases' statuses
  Visibility visibility = Visibility::kVisible;  // the least visible of its cases'
  std::string text;  // what happened: status, message, notes; a group's failing cases each
  std::vector<ImageOfTest> images;  // its failing cases' images that [images] lets students see
};

// A group's test text lists at most this many failing cases; the report has them all.
constexpr std::size_t kMaxGroupLines = 20;

std::string CaseText(const CaseResult& result) {
  std::string text(result.status == CaseStatus::kPass ? "passed" : StatusName(result.status));
  if (const std::string message = ReportedMessage(result); !message.empty()) text += ": " + message;
  for (const std::string& note : result.notes) text += "\nnote: " + note;
  return text;
}

/// The sum of `values` from first to last, as a platform adds its tests' scores.
double LeftToRightSum(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double value : values) sum += value;
  return sum;
}

/// Each of `exact` (a case's points, in case order) as a share of `total`: the differences of the
/// rounded running sums, so each is rounded like a score and they add up, first to last in
/// doubles, to `total` exactly, as the platforms add them (not 9.999999999999996 for 10).
std::vector<double> Shares(const std::vector<double>& exact, double total) {
  std::vector<double> shares(exact.size(), 0.0);
  double running = 0.0;
  double rounded_before = 0.0;
  std::optional<std::size_t> last;  // the last case with points, which takes what is left
  for (std::size_t i = 0; i < exact.size(); ++i) {
    running += exact[i];
    const double rounded = RoundScore(running);
    shares[i] = RoundScore(rounded - rounded_before);
    rounded_before = rounded;
    if (exact[i] > 0.0) last = i;
  }
  if (!last) return shares;
  // A few steps suffice: each moves the last share by what the sum misses.
  for (int step = 0; step < 4; ++step) {
    const double missing = total - LeftToRightSum(shares);
    if (missing == 0.0) break;
    shares[*last] += missing;
  }
  return shares;
}

/// The images `view` lets students see of a failing case with `images`, captioned (after
/// `prefix`) by kind, in the rubric's order.
std::vector<ImageOfTest> ShownImages(const CaseImages& images, const StudentView& view,
                                     const std::string& prefix) {
  std::vector<ImageOfTest> shown;
  for (const ImageKind kind : view.images) {
    const std::string& file = kind == ImageKind::kExpected ? images.expected
                              : kind == ImageKind::kActual ? images.actual
                                                           : images.heatmap;
    const std::string label =
        kind == ImageKind::kHeatmap ? "heat map" : std::string(ImageKindName(kind));
    if (!file.empty()) shown.push_back({prefix + label, file});
  }
  return shown;
}

/// Earned and possible points: the gradebook's (ScoresOf) for the report's one submission.
Score ScoreOfReport(const Report& report) {
  const auto scores = ScoresOf(report);
  return scores.empty() ? Score{} : scores.front().second;
}

/// The tests of `report`: one per case, or one per group of `options.groups` (each of its cases
/// that the report holds), their points and earned points as Shares of the score.
std::vector<TestView> ViewsOf(const Report& report, const Score& score,
                              const PlatformOptions& options) {
  std::vector<std::vector<const ReportCase*>> members;  // the cases of each test
  std::vector<TestView> views;
  std::vector<double> possible;
  std::vector<double> earned;
  const auto view_of = [&options](const CaseResult& result) {
    const auto found = options.views.find(result.id);
    return found == options.views.end() ? StudentView{} : found->second;
  };
  if (options.groups.empty()) {
    for (const ReportCase& report_case : report.cases) {
      const CaseResult& result = report_case.result;
      const StudentView shown = view_of(result);
      TestView view;
      view.name = shown.name.empty() ? result.id : shown.name;
      view.description = result.description;
      view.shaders = {result.shader};
      view.passed = result.status == CaseStatus::kPass;
      view.status = result.status;
      view.visibility = shown.visibility;
      view.text = CaseText(result);
      if (!view.passed) view.images = ShownImages(report_case.images, shown, "");
      const double points = report_case.points.value_or(0.0);
      possible.push_back(points);
      earned.push_back(view.passed ? points : 0.0);
      views.push_back(std::move(view));
    }
  } else {
    for (const RubricGroup& group : options.groups) {
      TestView view;
      view.name = group.name.empty() ? group.glob : group.name;
      double points = 0.0;
      double points_earned = 0.0;
      int cases = 0;
      int passed = 0;
      std::size_t listed = 0;
      for (const ReportCase& report_case : report.cases) {
        const CaseResult& result = report_case.result;
        const auto share = group.shares.find(result.id);
        if (share == group.shares.end()) continue;
        ++cases;
        points += share->second;
        if (std::find(view.shaders.begin(), view.shaders.end(), result.shader) ==
            view.shaders.end()) {
          view.shaders.push_back(result.shader);
        }
        const StudentView shown = view_of(result);
        view.status = std::max(view.status, result.status);
        view.visibility = std::max(view.visibility, shown.visibility);
        if (result.status == CaseStatus::kPass) {
          ++passed;
          points_earned += share->second;
          continue;
        }
        const std::string case_name = shown.name.empty() ? result.id : shown.name;
        for (ImageOfTest& image : ShownImages(report_case.images, shown, case_name + ": ")) {
          view.images.push_back(std::move(image));
        }
        if (listed++ < kMaxGroupLines) view.text += "\n" + case_name + ": " + CaseText(result);
      }
      view.passed = cases > 0 && passed == cases;
      view.description = std::to_string(passed) + " of " + std::to_string(cases) + " cases passed";
      view.text = view.description + view.text;
      if (listed > kMaxGroupLines) {
        view.text += "\n(" + std::to_string(listed - kMaxGroupLines) + " more)";
      }
      possible.push_back(points);
      earned.push_back(points_earned);
      views.push_back(std::move(view));
    }
  }
  const std::vector<double> possible_shares = Shares(possible, score.possible);
  const std::vector<double> earned_shares = Shares(earned, score.earned);
  for (std::size_t i = 0; i < views.size(); ++i) {
    views[i].points = possible_shares[i];
    views[i].earned = earned_shares[i];
  }
  return views;
}

std::string Summary(const Score& score) {
  std::string text =
      "Score " + FormatNumber(score.earned) + " / " + FormatNumber(score.possible) + " (";
  bool first = true;
  for (const auto& [status, count] : score.counts) {
    text += std::string(first ? "" : ", ") + std::to_string(count) + " " +
            std::string(status == CaseStatus::kPass ? "passed" : StatusName(status));
    first = false;
  }
  text += ")";
  for (const std::string& line : score.feedback) text += "\n" + line;
  return text;
}

/// No case reached a verdict: every one is missing (no shader file) or an error (nothing
/// compiled, a file refused). PrairieLearn then uses no attempt.
bool Ungradable(const Report& report) {
  return std::all_of(report.cases.begin(), report.cases.end(), [](const ReportCase& c) {
    return c.result.status == CaseStatus::kMissing || c.result.status == CaseStatus::kError;
  });
}

Json GradescopeJson(const Report& report, const PlatformOptions& options) {
  const Score score = ScoreOfReport(report);
  Json tests = Json::array();
  for (const TestView& view : ViewsOf(report, score, options)) {
    tests.push_back({{"name", view.name},
                     {"score", view.earned},
                     {"max_score", view.points},
                     {"status", view.passed ? "passed" : "failed"},
                     {"output", view.text},
                     {"tags", view.shaders},
                     {"visibility", VisibilityName(view.visibility)}});
  }
  return {{"score", score.earned},
          {"execution_time", std::lround(std::max(0.0, options.execution_seconds))},
          {"output", Summary(score)},
          {"stdout_visibility", "hidden"},
          {"tests", std::move(tests)}};
}

Json PrairieLearnJson(const Report& report, const PlatformOptions& options) {
  const Score score = ScoreOfReport(report);
  if (!report.cases.empty() && Ungradable(report)) {
    std::vector<std::string> errors;
    for (const ReportCase& c : report.cases) {
      const std::string message = ReportedMessage(c.result);
      if (errors.size() < kMaxFormatErrors &&
          std::find(errors.begin(), errors.end(), message) == errors.end()) {
        errors.push_back(message);
      }
    }
    return {{"gradable", false},
            {"score", 0.0},
            {"message", "Nothing could be graded: no case of any shader ran to a verdict."},
            {"format_errors", errors}};
  }
  Json tests = Json::array();
  std::vector<TestImage> images;
  for (const TestView& view : ViewsOf(report, score, options)) {
    const bool shown = view.visibility == Visibility::kVisible;
    tests.push_back({{"name", shown ? view.name : std::string(kHiddenName)},
                     {"description", shown ? view.description : std::string()},
                     {"points", view.earned},
                     {"max_points", view.points},
                     {"message", shown ? view.text : std::string()}});
    if (!shown) continue;  // neither its name nor its images
    for (const ImageOfTest& image : view.images) {
      images.push_back({tests.size() - 1, image.label, image.file});
    }
  }
  Json results = {{"gradable", true},
                  {"score", score.possible > 0 ? score.earned / score.possible : 0.0},
                  {"message", Summary(score)},
                  {"tests", std::move(tests)}};
  AddImagesWithin(results, images, options.report_dir, kPrairieLearnMaxBytes);
  return results;
}

std::string_view ClassroomStatus(CaseStatus status) {
  switch (status) {
    case CaseStatus::kPass:
      return "pass";
    case CaseStatus::kFail:
    case CaseStatus::kXfail:
    case CaseStatus::kDisagree:
    case CaseStatus::kSkip:
      return "fail";
    case CaseStatus::kError:
    case CaseStatus::kTimeout:
    case CaseStatus::kCrash:
    case CaseStatus::kMissing:
      return "error";
  }
  return "error";
}

Json ClassroomJson(const Report& report, const PlatformOptions& options) {
  const Score score = ScoreOfReport(report);
  Json tests = Json::array();
  bool all_passed = true;
  for (const TestView& view : ViewsOf(report, score, options)) {
    const bool shown = view.visibility == Visibility::kVisible;
    all_passed = all_passed && view.passed;
    tests.push_back({{"name", shown ? view.name : std::string(kHiddenName)},
                     {"status", ClassroomStatus(view.status)},
                     {"score", view.earned},
                     {"message", shown ? view.text : std::string()},
                     {"line_no", 0}});  // the reporter prints a line; a case has none
  }
  return {{"version", 1},
          {"status", report.cases.empty() || Ungradable(report) ? "error"
                     : all_passed                               ? "pass"
                                                                : "fail"},
          {"max_score", score.possible},
          {"tests", std::move(tests)}};
}

}  // namespace

std::string_view PlatformName(Platform platform) { return ChoiceName(kPlatforms, platform); }

std::optional<Platform> ParsePlatform(std::string_view name) {
  return ChoiceValue(kPlatforms, name);
}

std::vector<std::string> PlatformNames() {
  std::vector<std::string> names;
  for (const Choice<Platform>& choice : kPlatforms) names.emplace_back(choice.name);
  return names;
}

std::string PlatformResultsJson(Platform platform, const Report& report,
                                const PlatformOptions& options) {
  switch (platform) {
    case Platform::kGradescope:
      return JsonText(GradescopeJson(report, options), 2);
    case Platform::kPrairieLearn:
      return JsonText(PrairieLearnJson(report, options));  // compact: the 1 MB limit
    case Platform::kClassroom:
      return JsonText(ClassroomJson(report, options), 2);
  }
  return "{}";
}

std::string PlatformFailureJson(Platform platform, std::string_view why) {
  const std::string message(why);
  switch (platform) {
    case Platform::kGradescope:
      return JsonText(Json({{"score", 0.0},
                            {"output", message},
                            {"stdout_visibility", "hidden"},
                            {"tests", Json::array()}}),
                      2);
    case Platform::kPrairieLearn:
      return JsonText(Json({{"gradable", false},
                            {"score", 0.0},
                            {"message", message},
                            {"format_errors", Json::array({message})}}));
    case Platform::kClassroom:
      return JsonText(Json({{"version", 1},
                            {"status", "error"},
                            {"max_score", 0.0},
                            {"tests", Json::array()},
                            {"message", message}}),
                      2);
  }
  return "{}";
}

Result<void> WritePlatformFile(const std::filesystem::path& file, std::string_view json) {
  if (file.has_parent_path()) {
    if (auto made = CreateFolder(file.parent_path()); !made) return made;
  }
  return WriteFileAtomically(file,
                             json.back() == '\n' ? std::string(json) : std::string(json) + "\n");
}

}  // namespace shadecheck
