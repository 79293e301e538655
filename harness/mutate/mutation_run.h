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
// Score = killed / (generated - stillborn - equivalent).
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/compile/compiler.h"
#include "core/result.h"
#include "harness/mutate/mutator.h"
#include "harness/render/renderer.h"
#include "harness/runner/runner.h"

namespace shadecheck {

/// What the cases made of one mutant.
enum class MutantStatus {
  kKilled,      // some case's status differs from the original's
  kSurvived,    // every case as the original, but some image differs
  kEquivalent,  // every case as the original, every image bit-identical
  kStillborn,   // does not compile or link: not counted in the score
};

/// "killed", "survived", "equivalent", "stillborn".
constexpr std::string_view MutantStatusName(MutantStatus status) {
  switch (status) {
    case MutantStatus::kKilled:
      return "killed";
    case MutantStatus::kSurvived:
      return "survived";
    case MutantStatus::kEquivalent:
      return "equivalent";
    case MutantStatus::kStillborn:
      return "stillborn";
  }
  return "?";
}

/// One mutant and what became of it.
struct MutantOutcome {
  Mutant mutant;
  MutantStatus status = MutantStatus::kStillborn;
  std::string case_id;  // killed: the first case (in suite order) whose status differs
  std::string detail;   // killed: that case's status and message; stillborn: the compile error
};

/// The mutation check of one shader.
struct MutationResult {
  std::string shader;
  int cases = 0;                        // the shader's cases each mutant ran against
  std::vector<MutantOutcome> outcomes;  // in mutant order

  /// How many outcomes have `status`.
  int Count(MutantStatus status) const;
  /// killed / (generated - stillborn - equivalent), in [0, 1]; none when nothing is scored.
  std::optional<double> Score() const;
};

/// Called after each mutant (for progress output).
using MutantCallback = std::function<void(const MutantOutcome&)>;

/// The shaders the cases of `suite` use, sorted by name.
std::vector<std::string> ShadersWithCases(const Suite& suite);

/// Runs `suite`'s cases of `shader` on each of `mutants` (made from the stage sources FindSource
/// gives). Fails if the shader is unknown, has no cases, its sources cannot be
/// read or scratch files written, or the original does not pass its own cases. Every Runner
/// looks with `precision`.
Result<MutationResult> RunMutants(const Suite& suite, std::string_view shader,
                                  std::span<const Mutant> mutants, const Compiler& compiler,
                                  Renderer& renderer, const MutantCallback& on_mutant = nullptr,
                                  const HarnessPrecision& precision = {});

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
                                    const HarnessPrecision& precision = {});

}  // namespace shadecheck
