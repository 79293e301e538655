// The grading rubric (cases/rubric.toml, docs/grading.md): points for cases or groups of cases by
// glob over case ids; each submission's score and the gradebook CSV.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/core/result.h"
#include "harness/runner/case_result.h"

namespace shadecheck {

/// One `"glob" = points` line of the rubric.
struct RubricEntry {
  std::string glob;  // fnmatch(3) pattern over case ids; `*` also matches `/`
  double points = 0.0;
  SourcePos where;  // the key in the rubric file
};

/// The rubric's entries in file order.
struct Rubric {
  std::vector<RubricEntry> entries;
};

/// Reads `file`: one [points] table of glob = positive number. Fails with `path:line:col: ...`
/// on a syntax error, an unknown key or table, a value that is not a positive number, or a glob
/// matching none of `case_ids`.
Result<Rubric> LoadRubric(const std::filesystem::path& file,
                          const std::vector<std::string>& case_ids);

/// The rubric when the case folder has none: one point per case.
Rubric OnePointEach(const std::vector<std::string>& case_ids);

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

/// A submission's score and its cases per status.
struct Score {
  double earned = 0.0;    // points of its pass and xfail cases
  double possible = 0.0;  // points of all its cases
  std::map<CaseStatus, int> counts;
};

/// The score of one submission's `results` under `points` (CasePoints).
Score ScoreOf(const std::map<std::string, double>& points, const std::vector<CaseResult>& results);

/// The gradebook: a header, then one row per submission in order: submission, score, possible,
/// and the count of each status (pass, xfail, fail, error, timeout, crash, missing). RFC 4180
/// quoting; numbers with at most 6 significant digits.
std::string GradebookCsv(const std::vector<std::pair<std::string, Score>>& scores);

}  // namespace shadecheck
