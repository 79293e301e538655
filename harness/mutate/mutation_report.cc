#include "harness/mutate/mutation_report.h"

#include "harness/io/atomic_file.h"
#include "harness/report/report_json.h"

namespace shadecheck {
namespace {

constexpr int kJsonIndent = 2;  // read by people too, as report.json

nlohmann::ordered_json GapJson(const CaseGap& gap) {
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (const GapInput& input : gap.inputs) {
    inputs.push_back({{"name", input.name},
                      {"source", input.source},
                      {"in_every_case", input.in_every_case ? nlohmann::ordered_json(GlslSpelling(
                                                                  *input.in_every_case))
                                                            : nlohmann::ordered_json(nullptr)}});
  }
  return {{"case", gap.case_id},
          {"variation", gap.variation},
          {"inputs", std::move(inputs)},
          {"hint", gap.Hint()}};
}

nlohmann::ordered_json OutcomeJson(const MutantOutcome& outcome) {
  const Mutant& m = outcome.mutant;
  nlohmann::ordered_json out = {{"file", m.file},
                                {"line", m.line},
                                {"column", m.column},
                                {"operator", m.op},
                                {"description", m.description},
                                {"status", MutantStatusName(outcome.status)}};
  if (!outcome.case_id.empty()) out["case"] = outcome.case_id;
  if (!outcome.detail.empty()) out["detail"] = outcome.detail;
  if (outcome.gap) out["gap"] = GapJson(*outcome.gap);
  return out;
}

nlohmann::ordered_json ResultJson(const MutationResult& result) {
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const MutantStatusInfo& info : kMutantStatuses) {
    counts[std::string(info.name)] = result.Count(info.status);
  }
  nlohmann::ordered_json mutants = nlohmann::ordered_json::array();
  for (const MutantOutcome& outcome : result.outcomes) mutants.push_back(OutcomeJson(outcome));
  const auto score = result.Score();
  return {{"shader", result.shader},
          {"cases", result.cases},
          {"counts", std::move(counts)},
          {"score", score ? nlohmann::ordered_json(*score) : nlohmann::ordered_json(nullptr)},
          {"mutants", std::move(mutants)}};
}

nlohmann::ordered_json KillsJson(const ShaderKills& kills) {
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < kills.cases.size(); ++i) {
    cases.push_back({{"id", kills.cases[i].id},
                     {"killed", kills.cases[i].killed},
                     {"informational", i < kills.informational.size() && kills.informational[i]}});
  }
  return {{"shader", kills.shader}, {"mutants", kills.mutants}, {"per_case", std::move(cases)}};
}

}  // namespace

nlohmann::ordered_json MutationReportJson(const MutationReport& report) {
  nlohmann::ordered_json shaders = nlohmann::ordered_json::array();
  for (const MutationResult& result : report.shaders) shaders.push_back(ResultJson(result));
  for (const ShaderKills& kills : report.per_case) shaders.push_back(KillsJson(kills));
  return {{"schema_version", kMutationSchemaVersion},
          {"environment", EnvironmentJson(report.environment)},
          {"shaders", std::move(shaders)}};
}

Result<void> WriteMutationReport(const MutationReport& report, const std::filesystem::path& dir) {
  if (auto created = CreateFolder(dir); !created) return created;
  return WriteFileAtomically(
      dir / kMutationReportFile,
      MutationReportJson(report).dump(kJsonIndent, ' ', false,
                                      nlohmann::json::error_handler_t::replace) +
          "\n");
}

}  // namespace shadecheck
