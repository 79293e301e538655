// What the harness's own accuracy costs: the suite and the mutation check run with coarser
// looks (an 8-bit framebuffer, a few probe pixels, no interval bands), each timed, with the
// mutants that look then misses.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "harness/compile/compiler.h"
#include "core/result.h"
#include "harness/render/renderer.h"
#include "harness/runner/runner.h"

namespace shadecheck::tradeoff {

/// Probes per case in the probe variant: piglit's tests check about this many points.
inline constexpr int kProbes = 5;

/// One way of looking, named for the table.
struct PrecisionVariant {
  std::string name;  // "float, every pixel, interval" ...
  HarnessPrecision precision;
};

/// The harness as `run` is (float framebuffer, every pixel, interval bands) first, then each
/// coarsening alone: 8-bit framebuffer, kProbes probe pixels, double value without bands.
std::vector<PrecisionVariant> DefaultVariants();

/// What one variant costs and misses over the measured shaders.
struct VariantCost {
  std::string variant;
  double suite_seconds = 0.0;            // the shaders' cases run once with the original shaders
  double mutate_seconds = 0.0;           // the mutation check of the shaders
  int cases = 0;                         // cases run
  int cases_wrong = 0;                   // cases of the original shaders not as their files expect
  std::vector<std::string> wrong_cases;  // their ids
  int scored = 0;                        // mutants the first variant scores (neither stillborn nor
                                         // equivalent): the ones that should be caught
  int missed = 0;                        // of those, the ones this variant does not kill
  std::vector<std::string> unmeasured;   // shaders whose mutation check could not run, and why
                                         // (no case left that the original gets right)
};

/// Runs `suite`'s cases of each of `shaders`, then their mutation check on the cases the
/// original shaders still get right, once per variant (the first is the yardstick for
/// `scored`), calling `on_variant` after each.
Result<std::vector<VariantCost>> MeasureHarnessCost(
    const Suite& suite, std::span<const std::string> shaders,
    const std::vector<PrecisionVariant>& variants, const Compiler& compiler, Renderer& renderer,
    const std::function<void(const VariantCost&)>& on_variant = {});

}  // namespace shadecheck::tradeoff
