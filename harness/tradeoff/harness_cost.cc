#include "harness/tradeoff/harness_cost.h"

#include <chrono>
#include <map>

#include "harness/mutate/mutation_run.h"

namespace shadecheck::tradeoff {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::vector<PrecisionVariant> DefaultVariants() {
  return {
      {"float, every pixel, interval", {}},
      {"8-bit framebuffer", {.unorm8 = true}},
      {std::to_string(kProbes) + " probe pixels", {.probes = kProbes}},
      {"double, no bands", {.bands = false}},
  };
}

Result<std::vector<VariantCost>> MeasureHarnessCost(
    const Suite& suite, std::span<const std::string> shaders,
    const std::vector<PrecisionVariant>& variants, const Compiler& compiler, Renderer& renderer,
    const std::function<void(const VariantCost&)>& on_variant) {
  Suite measured = suite;
  measured.cases.clear();
  for (const CaseSpec& spec : suite.cases) {
    for (const std::string& shader : shaders) {
      if (spec.shader == shader) measured.cases.push_back(spec);
    }
  }
  if (measured.cases.empty()) return Fail("tradeoff: the measured shaders have no cases");

  // Per shader, the mutants the yardstick (the first variant) scores, by index.
  std::map<std::string, std::vector<bool>> should_kill;
  std::vector<VariantCost> costs;
  for (const PrecisionVariant& variant : variants) {
    VariantCost cost;
    cost.variant = variant.name;
    // The mutation check needs cases the original passes: under a coarser look, those it gets
    // wrong (counted in cases_wrong) are left out, and the rest measure the mutants.
    Suite checkable = measured;
    checkable.cases.clear();
    {
      Runner runner(compiler, renderer);
      runner.set_precision(variant.precision);
      const auto start = std::chrono::steady_clock::now();
      const RunResult run = runner.Run(measured, nullptr);
      cost.suite_seconds = SecondsSince(start);
      for (std::size_t i = 0; i < run.cases.size(); ++i) {
        const CaseStatus status = run.cases[i].status;
        ++cost.cases;
        if (status == CaseStatus::kPass || status == CaseStatus::kXfail) {
          checkable.cases.push_back(measured.cases[i]);
        } else {
          ++cost.cases_wrong;
          cost.wrong_cases.push_back(run.cases[i].id);
        }
      }
    }
    const bool yardstick = costs.empty();
    for (const std::string& shader : shaders) {
      const auto start = std::chrono::steady_clock::now();
      // The kills at this precision; which equivalents are so on these cases only is no
      // matter of precision, so they are not probed.
      const auto result =
          MutateShader(checkable, shader, compiler, renderer, nullptr,
                       {.precision = variant.precision, .probe_equivalents = false});
      cost.mutate_seconds += SecondsSince(start);
      if (!result) {
        if (yardstick) return std::unexpected(result.error());
        cost.unmeasured.push_back(result.error().message);
        continue;
      }
      std::vector<bool>& kill = should_kill[shader];
      if (yardstick) {
        for (const MutantOutcome& outcome : result->outcomes) {
          kill.push_back(outcome.status == MutantStatus::kKilled ||
                         outcome.status == MutantStatus::kSurvived);
        }
      }
      for (std::size_t i = 0; i < result->outcomes.size() && i < kill.size(); ++i) {
        if (!kill[i]) continue;
        ++cost.scored;
        cost.missed += result->outcomes[i].status == MutantStatus::kKilled ? 0 : 1;
      }
    }
    costs.push_back(cost);
    if (on_variant) on_variant(costs.back());
  }
  return costs;
}

}  // namespace shadecheck::tradeoff
