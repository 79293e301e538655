// The grading rubric (cases/rubric.toml, docs/grading.md): points for cases or groups of cases by
// glob over case ids; each submission's score and the gradebook CSV.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/suite.h"
#include "core/result.h"
#include "harness/grade/student_view.h"
#include "harness/results/case_result.h"

namespace shadecheck {

/// The most points a rubric may give in all: scores are rounded to 6 decimals (kScoreDecimals),
/// which a double keeps exactly below 2^53 / 10^6 (about 9e9) points.
inline constexpr double kMaxTotalPoints = 1e9;

/// One `"glob" = points` line of the rubric.
struct RubricEntry {
  std::string glob;  // fnmatch(3) pattern over case ids; `*` also matches `/`
  double points = 0.0;
  SourcePos where;  // the key in the rubric file
};

/// One `"shader glob" = ["lecture", "fixed"]` line of the rubric's [formulas]: a glob over shader
/// names, harness/grade/formulas.h's names in file order.
using FormulaRule = GlobRule<std::vector<std::string>>;

/// The rubric: points, the formulas accepted per shader, what students see, and whether
/// initialisers count.
struct Rubric {
  std::vector<RubricEntry> entries;   // in file order
  std::vector<FormulaRule> formulas;  // in file order; none: every shader accepts both
  StudentViewRules view;              // [visibility], [names], [images]
  bool tests_per_group = false;       // `tests = "per_group"`: a platform shows one test per entry
  bool initializers_graded = false;   // `initializers = "graded"`; default "ignored"
};

/// Reads `file`: a [points] table of glob = positive number, an optional [formulas] table of
/// shader glob = formula names, the optional tables of what students see (ReadStudentViewRules),
/// optional `initializers = "ignored" | "graded"` and `tests = "per_case" | "per_group"`. Fails
/// with `path:line:col: ...` on a syntax error, an unknown key or table, a value that is not a
/// positive number, a glob matching none of `case_ids` (or of `shaders`), an unknown formula, and
/// what ReadStudentViewRules refuses.
Result<Rubric> LoadRubric(const std::filesystem::path& file,
                          const std::vector<std::string>& case_ids,
                          const std::vector<std::string>& shaders = {});

/// The formulas `rubric` accepts for `shader`: the [formulas] key equal to its name, else the
/// first glob in file order matching it, else both ("lecture" and "fixed").
std::vector<std::string> AcceptedFormulas(const Rubric& rubric, std::string_view shader);

/// The rubric when the case folder has none: one point per case.
Rubric OnePointEach(const std::vector<std::string>& case_ids);

/// One [points] entry as a group of cases: its glob, and the share of its points each case it
/// matches gets, by case id.
struct RubricGroup {
  std::string glob;
  std::map<std::string, double> shares;
  std::string name = {};  // its [names] name (NameOf its glob); empty: its glob
};

/// Each entry of `rubric` in file order with its shares among `case_ids` (CasePoints sums them).
std::vector<RubricGroup> GroupPoints(const Rubric& rubric,
                                     const std::vector<std::string>& case_ids);

/// Points per case id: each entry's points shared equally among the cases it matches, summed
/// over entries; cases no entry matches are absent (they count towards no score).
std::map<std::string, double> CasePoints(const Rubric& rubric,
                                         const std::vector<std::string>& case_ids);

/// CasePoints over the cases of `case_ids` not in `informational` (cases with `points = 0` in
/// their file, docs/cases.md): those get no points, whatever globs match them, and take no share
/// of an entry's points.
std::map<std::string, double> CasePoints(const Rubric& rubric,
                                         const std::vector<std::string>& case_ids,
                                         const std::set<std::string, std::less<>>& informational);

/// What the rubrics of a run's suite give it.
struct SuiteGrading {
  std::map<std::string, double> points;  // CasePoints of every selected case, by id
  // The formulas each shader accepts (AcceptedFormulas), by shader name.
  std::map<std::string, std::vector<std::string>, std::less<>> formulas;
  bool initializers_graded = false;          // the rubrics' `initializers` (they must agree)
  std::map<std::string, StudentView> views;  // ViewOf every selected case, by id
  // With a rubric's `tests = "per_group"`: every part's entries as groups (their globs with the
  // part's prefix), for the platforms' one test per group; empty: one test per case.
  std::vector<RubricGroup> groups;
};

/// Each of `suite`'s parts graded by its own rubric (PART/cases/rubric.toml, else one point per
/// case), its globs checked against all the part's cases and shaders (before --filter, so a
/// filter does not make a rubric invalid) and read relative to the part's prefix, its points
/// shared among the part's cases in `selected` only. Fails on a bad rubric, or on two rubrics
/// disagreeing on `initializers`.
Result<SuiteGrading> SuiteGradingOf(const Suite& suite, const std::vector<CaseSpec>& selected);

/// A submission's score and its cases per status.
struct Score {
  double earned = 0.0;    // points of its pass cases
  double possible = 0.0;  // points of all its cases
  std::map<CaseStatus, int> counts;
  // Per shader with failing cases given feedback, in shader order: FeedbackSummary (grade).
  std::vector<std::string> feedback;
};

/// The score of one submission's `results` under `points` (CasePoints).
Score ScoreOf(const std::map<std::string, double>& points, const std::vector<CaseResult>& results);

/// The gradebook: a header, then one row per submission in order: submission, score, possible,
/// the count of each status (pass, xfail, fail, error, timeout, crash, missing), and its
/// feedback (Score::feedback joined by " | "; empty when none). RFC 4180
/// (harness/csv/csv_writer.h); numbers with at most 6 significant digits.
std::string GradebookCsv(const std::vector<std::pair<std::string, Score>>& scores);

}  // namespace shadecheck
