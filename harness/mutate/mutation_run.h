// The mutation check: runs a shader's cases on mutants of it and counts the ones they catch.
//
// For one shader:
//   1. Run the original on the shader's cases, keeping every image: the baseline. Each case must
//      pass; otherwise nothing can be measured. A lecture defect's case (`xfail`) is judged by
//      the lecture's formula, as grade judges it: without its [reference] options.
//   2. Per mutant, write the mutated stage next to a copy of the other in a scratch folder.
//   3. Compile it; if the compiler rejects it, it is stillborn (no case can run it).
//   4. Run the cases on a fresh Runner, stopping at the first whose status differs from the
//      baseline's: killed. A mutant that compiles but errs at run time is killed too.
//   5. Otherwise compare every image with the baseline's bit for bit: all identical is
//      equivalent, any difference (within tolerance, since every case still passed) survived.
//   6. Probe each equivalent mutant on the variations (case_variations.h) of the cases, at most
//      eight spread evenly over them, one scene quantity or uniform value at a time: if the
//      mutant's image differs from the original's on one, it is equivalent on these cases only,
//      and the variation, narrowed to the uniforms whose change alone tells the two apart, says
//      what case the suite lacks.
// Score = killed / (generated - stillborn - equivalent): a mutant equivalent on these cases only
// is a wrong shader the cases pass, scored as a survivor is.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "core/value.h"
#include "harness/compile/compiler.h"
#include "harness/mutate/mutator.h"
#include "harness/render/renderer.h"
#include "harness/results/environment.h"
#include "harness/runner/runner.h"

namespace shadecheck {

/// What the cases made of one mutant.
enum class MutantStatus {
  kKilled,                  // some case's status differs from the original's
  kSurvived,                // every case as the original, but some image differs
  kEquivalentOnTheseCases,  // every image bit-identical, but a variation of a case tells it apart
  kEquivalent,  // every image bit-identical, on the cases and on every variation of them
  kStillborn,   // does not compile or link: not counted in the score
};

/// One row of the statuses' table, which every writer of them iterates.
struct MutantStatusInfo {
  MutantStatus status;
  std::string_view name;   // as the console and mutation.json write it
  bool scored;             // counted in the score's denominator
  bool listed;             // mutate prints a line per mutant of it
  bool counted_when_none;  // the summary line gives its count even when it is 0
};

/// Every status, in the summary line's order.
inline constexpr MutantStatusInfo kMutantStatuses[] = {
    {MutantStatus::kKilled, "killed", true, false, true},
    {MutantStatus::kSurvived, "survived", true, true, true},
    {MutantStatus::kEquivalentOnTheseCases, "equivalent on these cases only", true, true, false},
    {MutantStatus::kEquivalent, "equivalent", false, true, true},
    {MutantStatus::kStillborn, "stillborn", false, false, true},
};

/// The row of `status` in kMutantStatuses.
constexpr const MutantStatusInfo& StatusInfo(MutantStatus status) {
  for (const MutantStatusInfo& info : kMutantStatuses) {
    if (info.status == status) return info;
  }
  return kMutantStatuses[0];
}

/// "killed", "survived", "equivalent on these cases only", "equivalent", "stillborn".
constexpr std::string_view MutantStatusName(MutantStatus status) { return StatusInfo(status).name; }

/// A uniform or vertex input whose change tells a mutant equivalent on these cases only from
/// the original.
struct GapInput {
  std::string name;                    // the uniform or vertex input
  std::string source;                  // what the binding feeds it: a quantity, an attribute,
                                       // "value" (its own) or "initializer"
  std::optional<Value> in_every_case;  // the value every case gives it, if they all agree
};

/// What tells a mutant equivalent on these cases only from the original: the first variation
/// (in CaseVariations' order, each over the cases in suite order) whose images differ.
struct CaseGap {
  std::string case_id;           // the case varied
  std::string variation;         // CaseVariation::what
  std::vector<GapInput> inputs;  // the ones whose change alone tells them apart; if none does,
                                 // every one the variation changes

  /// One line: "add a case where view is not the identity (every case has it); front with the
  /// camera turned ([camera] target) tells this mutant from the shader".
  std::string Hint() const;
};

/// One mutant and what became of it.
struct MutantOutcome {
  Mutant mutant;
  MutantStatus status = MutantStatus::kStillborn;
  std::string case_id;  // killed: the first case (in suite order) whose status differs
  std::string detail;   // killed: that case's status and message; stillborn: the compile error
  std::optional<CaseGap> gap;  // equivalent on these cases only: what tells it apart
};

/// How the mutation check runs.
struct MutationOptions {
  HarnessPrecision precision;     // how closely every Runner looks
  bool probe_equivalents = true;  // step 6: probe the equivalent mutants on variations
};

/// The mutation check of one shader.
struct MutationResult {
  std::string shader;
  int cases = 0;                        // the shader's cases each mutant ran against
  std::vector<MutantOutcome> outcomes;  // in mutant order
  Environment environment;              // the renderer and compiler, as the baseline ran them

  /// How many outcomes have `status`.
  int Count(MutantStatus status) const;
  /// killed / the scored (kMutantStatuses' `scored`), in [0, 1]; none when nothing is scored.
  std::optional<double> Score() const;
};

/// Called after each mutant (for progress output).
using MutantCallback = std::function<void(const MutantOutcome&)>;

/// The shaders the cases of `suite` use, sorted by name.
std::vector<std::string> ShadersWithCases(const Suite& suite);

/// Runs `suite`'s cases of `shader` on each of `mutants` (made from the stage sources FindSource
/// gives), steps 1 to 6. Fails if the shader is unknown, has no cases, its sources cannot be
/// read or scratch files written, or the original does not pass its own cases.
Result<MutationResult> RunMutants(const Suite& suite, std::string_view shader,
                                  std::span<const Mutant> mutants, const Compiler& compiler,
                                  Renderer& renderer, const MutantCallback& on_mutant = nullptr,
                                  const MutationOptions& options = {});

/// How many mutants one case fails (its status differs from the original's).
struct CaseKills {
  std::string id;
  int killed = 0;  // counted up to KillsPerCase's `enough`
};

/// Runs each of `mutants` on every case of `shader` (as RunMutants, without stopping at a kill)
/// and counts, per case in suite order, the mutants it fails; a case is left alone once it has
/// failed `enough` of them. A case with points that fails none tests nothing
/// (docs/grading.md, guarantee 3). Fails as RunMutants does.
Result<std::vector<CaseKills>> KillsPerCase(const Suite& suite, std::string_view shader,
                                            std::span<const Mutant> mutants,
                                            const Compiler& compiler, Renderer& renderer,
                                            int enough = std::numeric_limits<int>::max(),
                                            const HarnessPrecision& precision = {});

/// Every mutant of `shader`'s two stages (vertex first) by the operators named in `operators`
/// (as MutateStage takes them), from the sources FindSource gives.
Result<std::vector<Mutant>> ShaderMutants(const Suite& suite, std::string_view shader,
                                          std::span<const std::string> operators);

/// The mutation check's mutants of `shader` (ShaderMutants by CheckOperatorNames()), run by
/// RunMutants.
Result<MutationResult> MutateShader(const Suite& suite, std::string_view shader,
                                    const Compiler& compiler, Renderer& renderer,
                                    const MutantCallback& on_mutant = nullptr,
                                    const MutationOptions& options = {});

}  // namespace shadecheck
