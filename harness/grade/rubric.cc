#include "harness/grade/rubric.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "harness/cases/toml_fields.h"
#include "harness/csv/csv_writer.h"
#include "harness/grade/formulas.h"

namespace shadecheck {
namespace {

constexpr std::string_view kPointsTable = "points";
constexpr std::string_view kFormulasTable = "formulas";
constexpr std::string_view kInitializersKey = "initializers";
constexpr std::string_view kTestsKey = "tests";
constexpr std::array<std::string_view, 2> kTestsChoices = {"per_case", "per_group"};
// The rubric's own top-level keys; with the tables of what students see, all it may have.
constexpr std::array<std::string_view, 4> kOwnKeys = {kPointsTable, kFormulasTable,
                                                      kInitializersKey, kTestsKey};
constexpr auto kAllowed = [] {
  std::array<std::string_view, kOwnKeys.size() + kStudentViewTables.size()> all{};
  std::copy(kOwnKeys.begin(), kOwnKeys.end(), all.begin());
  std::copy(kStudentViewTables.begin(), kStudentViewTables.end(), all.begin() + kOwnKeys.size());
  return all;
}();
constexpr std::array<std::string_view, 2> kInitializerPolicies = {"ignored", "graded"};
constexpr int kScoreDigits = 6;  // gradebook numbers: enough for any rubric a person writes

/// The statuses in the gradebook's column order.
constexpr std::array kColumns = {CaseStatus::kPass,   CaseStatus::kXfail,   CaseStatus::kFail,
                                 CaseStatus::kError,  CaseStatus::kTimeout, CaseStatus::kCrash,
                                 CaseStatus::kMissing};

}  // namespace

Result<Rubric> LoadRubric(const std::filesystem::path& file,
                          const std::vector<std::string>& case_ids,
                          const std::vector<std::string>& shaders) {
  auto parsed = ParseTomlFile(file);
  if (!parsed) return std::unexpected(parsed.error());
  const std::string path = file.string();
  if (auto checked = CheckKeys(path, *parsed, kAllowed, ""); !checked) {
    return std::unexpected(checked.error());
  }
  const toml::table* points = parsed->get_as<toml::table>(kPointsTable);
  if (points == nullptr) {
    if (parsed->contains(kPointsTable)) {
      return Fail(At(PosIn(path, parsed->get(kPointsTable)->source()),
                     "'points' must be a table of \"glob\" = points"));
    }
    return Fail(path + ": no [points] table");
  }
  Rubric rubric;
  double total = 0.0;
  for (const toml::key* key : KeysInFileOrder(*points)) {
    const toml::node& node = *points->get(key->str());
    const SourcePos where = PosIn(path, key->source());
    const std::optional<double> value = node.is_number() ? node.value<double>() : std::nullopt;
    if (!value) {
      return Fail(At(PosIn(path, node.source()), "points of '" + std::string(key->str()) +
                                                     "' must be a number, not " +
                                                     std::string(Describe(node))));
    }
    if (!(*value > 0.0)) {
      return Fail(At(PosIn(path, node.source()),
                     "points of '" + std::string(key->str()) + "' must be positive"));
    }
    total += *value;
    if (!std::isfinite(*value) || !(total <= kMaxTotalPoints)) {
      return Fail(At(PosIn(path, node.source()),
                     "points of '" + std::string(key->str()) + "' make the rubric's total more " +
                         "than the " + FormatNumber(kMaxTotalPoints) + " a rubric may give"));
    }
    RubricEntry entry{std::string(key->str()), *value, where};
    bool matched = false;
    for (const std::string& id : case_ids) matched = matched || GlobMatches(entry.glob, id);
    if (!matched) return Fail(At(where, "'" + entry.glob + "' matches no case"));
    rubric.entries.push_back(std::move(entry));
  }

  if (const toml::node* node = parsed->get(kInitializersKey)) {
    const auto* policy = node->as_string();
    if (policy == nullptr || std::find(kInitializerPolicies.begin(), kInitializerPolicies.end(),
                                       policy->get()) == kInitializerPolicies.end()) {
      return Fail(At(PosIn(path, node->source()),
                     "initializers must be " + QuoteOptions(kInitializerPolicies)));
    }
    rubric.initializers_graded = policy->get() == "graded";
  }

  if (const toml::node* node = parsed->get(kTestsKey)) {
    const auto* choice = node->as_string();
    if (choice == nullptr || std::find(kTestsChoices.begin(), kTestsChoices.end(), choice->get()) ==
                                 kTestsChoices.end()) {
      return Fail(At(PosIn(path, node->source()), "tests must be " + QuoteOptions(kTestsChoices)));
    }
    rubric.tests_per_group = choice->get() == "per_group";
  }

  std::vector<std::string> points_keys;
  for (const RubricEntry& entry : rubric.entries) points_keys.push_back(entry.glob);
  auto view = ReadStudentViewRules(path, *parsed, case_ids, points_keys);
  if (!view) return std::unexpected(view.error());
  rubric.view = *std::move(view);

  const std::span<const std::string_view> known = FormulaNames();
  auto formulas = ReadGlobTable<std::vector<std::string>>(
      path, *parsed, kFormulasTable, "\"shader glob\" = [formula names]",
      [&](const toml::node& value, const std::string& glob) -> Result<std::vector<std::string>> {
        const std::string what = "formulas of '" + glob + "'";
        const toml::array* names = value.as_array();
        if (names == nullptr || names->empty()) {
          return Fail(At(PosIn(path, value.source()),
                         what + " must be a non-empty array of " + QuoteOptions(known)));
        }
        std::vector<std::string> accepted;
        for (const toml::node& name : *names) {
          const auto* s = name.as_string();
          // The older spelling of the formula as written, in rubrics written for schema 2.
          const std::string formula =
              s != nullptr && s->get() == kOldAsWrittenFormula ? std::string(kAsWrittenFormula)
              : s != nullptr                                   ? s->get()
                                                               : std::string();
          if (s == nullptr || std::find(known.begin(), known.end(), formula) == known.end()) {
            return Fail(
                At(PosIn(path, name.source()), what + " must each be " + QuoteOptions(known)));
          }
          if (std::find(accepted.begin(), accepted.end(), formula) != accepted.end()) {
            return Fail(At(PosIn(path, name.source()), what + ": \"" + formula + "\" twice"));
          }
          accepted.push_back(formula);
        }
        return accepted;
      },
      [&](const std::string& glob) {
        return shaders.empty() || std::any_of(shaders.begin(), shaders.end(),
                                              [&](const auto& s) { return GlobMatches(glob, s); });
      },
      "shader");
  if (!formulas) return std::unexpected(formulas.error());
  rubric.formulas = *std::move(formulas);
  return rubric;
}

std::vector<std::string> AcceptedFormulas(const Rubric& rubric, std::string_view shader) {
  const FormulaRule* rule = RuleFor(rubric.formulas, shader);
  return rule != nullptr ? rule->value : DefaultFormulas();
}

Rubric OnePointEach(const std::vector<std::string>& case_ids) {
  Rubric rubric;
  if (!case_ids.empty()) {
    rubric.entries.push_back({"*", static_cast<double>(case_ids.size()), {}});
  }
  return rubric;
}

std::vector<RubricGroup> GroupPoints(const Rubric& rubric,
                                     const std::vector<std::string>& case_ids) {
  std::vector<RubricGroup> groups;
  for (const RubricEntry& entry : rubric.entries) {
    std::vector<const std::string*> matched;
    for (const std::string& id : case_ids) {
      if (GlobMatches(entry.glob, id)) matched.push_back(&id);
    }
    RubricGroup group{entry.glob, {}, NameOf(rubric.view, entry.glob)};
    for (const std::string* id : matched) {
      group.shares[*id] += entry.points / static_cast<double>(matched.size());
    }
    groups.push_back(std::move(group));
  }
  return groups;
}

std::map<std::string, double> CasePoints(const Rubric& rubric,
                                         const std::vector<std::string>& case_ids) {
  std::map<std::string, double> points;
  for (const RubricGroup& group : GroupPoints(rubric, case_ids)) {
    for (const auto& [id, share] : group.shares) points[id] += share;
  }
  return points;
}

std::map<std::string, double> CasePoints(const Rubric& rubric,
                                         const std::vector<std::string>& case_ids,
                                         const std::set<std::string, std::less<>>& informational) {
  std::vector<std::string> scored;
  for (const std::string& id : case_ids) {
    if (!informational.contains(id)) scored.push_back(id);
  }
  return CasePoints(rubric, scored);
}

Score ScoreOf(const std::map<std::string, double>& points, const std::vector<CaseResult>& results) {
  Score score;
  for (const CaseResult& result : results) {
    ++score.counts[result.status];
    const auto found = points.find(result.id);
    if (found == points.end()) continue;
    score.possible += found->second;
    // Under grade an expected failure is judged by the accepted formulas (pass or fail); an
    // xfail from elsewhere (a merged run report) earns nothing: it only says the output is wrong.
    if (result.status == CaseStatus::kPass) score.earned += found->second;
  }
  return score;
}

std::string GradebookCsv(const std::vector<std::pair<std::string, Score>>& scores) {
  std::vector<std::string> header = {"submission", "score", "possible"};
  for (const CaseStatus status : kColumns) header.emplace_back(StatusName(status));
  header.emplace_back("feedback");
  std::string out = csv::Record(header);
  for (const auto& [submission, score] : scores) {
    std::vector<std::string> row = {submission, FormatNumber(score.earned, kScoreDigits),
                                    FormatNumber(score.possible, kScoreDigits)};
    for (const CaseStatus status : kColumns) {
      const auto found = score.counts.find(status);
      row.push_back(std::to_string(found == score.counts.end() ? 0 : found->second));
    }
    std::string feedback;
    for (const std::string& shader : score.feedback) {
      feedback += (feedback.empty() ? "" : " | ") + shader;
    }
    row.push_back(std::move(feedback));
    out += csv::Record(row);
  }
  return out;
}

Result<SuiteGrading> SuiteGradingOf(const Suite& suite, const std::vector<CaseSpec>& selected) {
  SuiteGrading grading;
  std::vector<RubricGroup> all_groups;  // every part's, kept when one rubric asks for them
  bool groups_asked = false;
  const SuitePart* initializers_from = nullptr;
  for (const SuitePart& part : suite.parts) {
    const std::set<std::string, std::less<>> own(part.ids.begin(), part.ids.end());
    std::vector<CaseSpec> cases;  // the part's selected cases, by their own ids
    for (const CaseSpec& spec : selected) {
      if (!spec.id.starts_with(part.prefix)) continue;
      CaseSpec local = spec;
      local.id = spec.id.substr(part.prefix.size());
      if (own.contains(local.id)) cases.push_back(std::move(local));
    }
    std::vector<std::string> ids;
    for (const CaseSpec& spec : cases) ids.push_back(spec.id);
    const std::filesystem::path file = part.cases / kRubricFile;
    Rubric rubric;
    std::error_code error;
    if (std::filesystem::exists(file, error)) {
      auto read = LoadRubric(file, part.ids, part.shader_names);
      if (!read) return std::unexpected(read.error());
      rubric = *std::move(read);
      if (initializers_from != nullptr &&
          rubric.initializers_graded != grading.initializers_graded) {
        return Fail("error: " + file.string() + " and " +
                    (initializers_from->cases / kRubricFile).string() +
                    " disagree on `initializers`: one grade run takes one rule");
      }
      initializers_from = &part;
      grading.initializers_graded = rubric.initializers_graded;
    } else {
      rubric = OnePointEach(ids);
    }
    for (const auto& [id, points] : CasePoints(rubric, ids, InformationalIds(cases))) {
      grading.points[part.prefix + id] = points;
    }
    for (const std::string& shader : part.shader_names) {
      grading.formulas[part.prefix + shader] = AcceptedFormulas(rubric, shader);
    }
    for (const std::string& id : ids) grading.views[part.prefix + id] = ViewOf(rubric.view, id);
    const auto informational = InformationalIds(cases);
    std::vector<std::string> scored;
    for (const std::string& id : ids) {
      if (!informational.contains(id)) scored.push_back(id);
    }
    for (RubricGroup& group : GroupPoints(rubric, scored)) {
      RubricGroup prefixed{part.prefix + group.glob, {}, group.name};
      for (const auto& [id, share] : group.shares) prefixed.shares[part.prefix + id] = share;
      groups_asked = groups_asked || rubric.tests_per_group;
      all_groups.push_back(std::move(prefixed));
    }
  }
  if (groups_asked) grading.groups = std::move(all_groups);
  return grading;
}

}  // namespace shadecheck
