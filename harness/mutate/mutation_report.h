// mutation.json: what `mutate --report-dir DIR` writes there (docs/report.md#mutationjson): the
// environment, and per shader its score and every mutant's outcome, or (--per-case) its cases'
// kills. Deterministic: no timestamps or timings, shaders and mutants in the check's order.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "harness/mutate/mutation_run.h"

namespace shadecheck {

/// The report's file in its folder.
inline constexpr std::string_view kMutationReportFile = "mutation.json";

/// Version of mutation.json's layout; bumped on any change a reader could trip over.
inline constexpr int kMutationSchemaVersion = 1;

/// `mutate --per-case`'s answer for one shader.
struct ShaderKills {
  std::string shader;
  int mutants = 0;                  // the mutants every case ran on
  std::vector<CaseKills> cases;     // in suite order
  std::vector<bool> informational;  // per case: `points = 0`
};

/// One check's results, in the order mutate printed them; `environment` is the renderer's and
/// the compiler's.
struct MutationReport {
  Environment environment;
  std::vector<MutationResult> shaders;  // the score's check
  std::vector<ShaderKills> per_case;    // --per-case's instead
};

/// The JSON document of `report`.
nlohmann::ordered_json MutationReportJson(const MutationReport& report);

/// Writes `dir`/kMutationReportFile (creating `dir`), atomically.
Result<void> WriteMutationReport(const MutationReport& report, const std::filesystem::path& dir);

}  // namespace shadecheck
