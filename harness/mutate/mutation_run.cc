#include "harness/mutate/mutation_run.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <system_error>

#include "harness/io/scratch_folder.h"
#include "harness/mutate/case_variations.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// The cases step 6 varies, at most: a mutant no variation tells apart costs a draw per variation
// of each, so a shader's many cases (sweeps of one scene, mostly) would make it dear.
constexpr std::size_t kProbedCases = 8;

bool SamePixels(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

bool SameImage(const CaseResult& a, const CaseResult& b) {
  return a.width == b.width && a.height == b.height && SamePixels(a.actual, b.actual);
}

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

// "fail: max error 0.25, 130 pixels over" or "error: <message>": why a case killed a mutant.
std::string Why(const CaseResult& result) {
  std::string why(StatusName(result.status));
  if (result.comparison && result.status != CaseStatus::kError) {
    char metrics[96];
    std::snprintf(metrics, sizeof metrics, ": max error %.3g, %lld pixels over",
                  result.comparison->max_abs_error,
                  static_cast<long long>(result.comparison->over_tolerance));
    why += metrics;
  }
  if (!result.message.empty()) why += (result.comparison ? "; " : ": ") + result.message;
  return why;
}

struct Stages {
  StageSource vertex;
  StageSource fragment;
};

Result<Stages> ReadStages(const Suite& suite, const ShaderBinding& binding) {
  auto vertex = ReadStage(FindSource(suite, binding, binding.vertex_file).string());
  if (!vertex) return std::unexpected(vertex.error());
  auto fragment = ReadStage(FindSource(suite, binding, binding.fragment_file).string());
  if (!fragment) return std::unexpected(fragment.error());
  return Stages{std::move(*vertex), std::move(*fragment)};
}

}  // namespace

std::string CaseGap::Hint() const {
  std::string where;    // the inputs every case gives one value: "view is not the identity"
  std::string changes;  // the others
  for (const GapInput& input : inputs) {
    const std::string label = input.source.empty() || input.source == input.name
                                  ? input.name
                                  : input.name + " (" + input.source + ")";
    if (input.in_every_case) {
      where +=
          (where.empty() ? "" : " and ") + label + " is not " + HintSpelling(*input.in_every_case);
    } else {
      changes += (changes.empty() ? "" : " and ") + label;
    }
  }
  const std::string witness = case_id + " with " + variation;
  if (!where.empty()) {
    return "add a case where " + where + " (every case has that): " + witness +
           " tells this mutant from the shader";
  }
  return "add a case like " + witness + ": it changes " + changes +
         " and tells this mutant from the shader";
}

int MutationResult::Count(MutantStatus status) const {
  return static_cast<int>(
      std::count_if(outcomes.begin(), outcomes.end(),
                    [&](const MutantOutcome& o) { return o.status == status; }));
}

std::optional<double> MutationResult::Score() const {
  const int scored =
      static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(), [](const MutantOutcome& o) {
        return StatusInfo(o.status).scored;
      }));
  if (scored <= 0) return std::nullopt;
  return static_cast<double>(Count(MutantStatus::kKilled)) / scored;
}

std::vector<std::string> ShadersWithCases(const Suite& suite) {
  std::set<std::string> shaders;
  for (const CaseSpec& spec : suite.cases) shaders.insert(spec.shader);
  return {shaders.begin(), shaders.end()};
}

namespace {

// What RunMutants and KillsPerCase share: the original's baseline on the shader's cases and a
// scratch copy of its stages that each mutant overwrites.
class MutantBench {
 public:
  MutantBench(const Suite& suite, const Compiler& compiler, Renderer& renderer,
              const HarnessPrecision& precision)
      : suite_(suite), compiler_(compiler), renderer_(renderer), precision_(precision) {}

  // Steps 1 and 2: the baseline, which every case must pass (or fail as its file expects), and
  // the scratch copy.
  Result<void> Prepare(std::string_view shader) {
    const auto binding_it = suite_.bindings.find(shader);
    if (binding_it == suite_.bindings.end()) {
      return Fail("unknown shader '" + std::string(shader) + "'");
    }
    binding_ = &binding_it->second;
    shader_ = std::string(shader);
    Suite original = suite_;
    original.cases.clear();
    for (const CaseSpec& spec : suite_.cases) {
      if (spec.shader != shader) continue;
      original.cases.push_back(spec);
      if (spec.expect_xfail) {
        // A lecture defect's case, judged as grade judges the lecture's formula: without the
        // [reference] corrections that switch it to the intended lighting, expected to pass, so
        // that a mutant is caught by its output and not only by fixing the defect.
        original.cases.back().corrections = {};
        original.cases.back().reference_provoking_vertex.reset();
        original.cases.back().expect_xfail = false;
      }
    }
    if (original.cases.empty()) {
      return Fail("shader '" + std::string(shader) + "' has no cases");
    }
    Runner baseline_runner(compiler_, renderer_);
    baseline_runner.set_keep_images(true);
    baseline_runner.set_precision(precision_);
    baseline_ = baseline_runner.Run(original, nullptr);
    for (const CaseResult& result : baseline_.cases) {
      if (result.status != CaseStatus::kPass && result.status != CaseStatus::kXfail) {
        return Fail(std::string(shader) + ": the original shader does not pass case " + result.id +
                    " (" + FirstLine(Why(result)) +
                    "); the mutation check needs cases the shader passes");
      }
    }
    auto stages = ReadStages(suite_, *binding_);
    if (!stages) return std::unexpected(stages.error());
    stages_ = std::move(*stages);
    auto root = scratch_.root();
    if (!root) return std::unexpected(root.error());
    vertex_path_ = *root / binding_->vertex_file;
    fragment_path_ = *root / binding_->fragment_file;
    // One suite per case, so that a mutant can stop at its first killing case.
    Suite scratch_suite = original;
    scratch_suite.cases.clear();
    scratch_suite.source_folders = {*root};
    scratch_suite.falls_back_to_binding_folder = false;
    for (const CaseSpec& spec : original.cases) {
      single_cases_.push_back(scratch_suite);
      single_cases_.back().cases.push_back(spec);
    }
    return {};
  }

  std::size_t cases() const { return single_cases_.size(); }
  const CaseResult& Baseline(std::size_t i) const { return baseline_.cases[i]; }

  // Steps 2 and 3 for `mutant`: its stage written beside the other; false (and the compiler's
  // first line in `stillborn`) when the compiler rejects it.
  Result<bool> Load(const Mutant& mutant, std::string& stillborn) {
    const std::string& expected_file =
        mutant.stage == Stage::kVertex ? binding_->vertex_file : binding_->fragment_file;
    if (mutant.file != expected_file) {
      return Fail("a mutant of " + mutant.file + " is not of shader '" + shader_ + "', whose " +
                  std::string(StageName(mutant.stage)) + " stage is " + expected_file);
    }
    StageSource vertex{vertex_path_.string(), stages_.vertex.text};
    StageSource fragment{fragment_path_.string(), stages_.fragment.text};
    (mutant.stage == Stage::kVertex ? vertex : fragment).text = mutant.text;
    if (auto ok = WriteScratchFile(vertex_path_, vertex.text, "the mutant's source"); !ok) return std::unexpected(ok.error());
    if (auto ok = WriteScratchFile(fragment_path_, fragment.text, "the mutant's source"); !ok) {
      return std::unexpected(ok.error());
    }
    if (auto compiled = compiler_.Compile(vertex, fragment); !compiled) {
      stillborn = FirstLine(compiled.error().message);
      return false;
    }
    runner_ = std::make_unique<Runner>(compiler_, renderer_);
    runner_->set_keep_images(true);
    runner_->set_precision(precision_);
    return true;
  }

  // The loaded mutant on case `i`.
  CaseResult Run(std::size_t i) {
    return std::move(runner_->Run(single_cases_[i], nullptr).cases.front());
  }

  const Environment& environment() const { return baseline_.environment; }

  // Step 6 for the loaded mutant, bit-identical to the original on every case: the first
  // variation (cases in order, each case's variations in order) on which the two images differ,
  // narrowed to the inputs whose change alone makes them differ; none if no variation does.
  std::optional<CaseGap> Probe() {
    if (!original_runner_) PrepareProbes();
    for (ProbeCase& probe : probes_) {
      if (!probe.original) probe.original = DrawOriginal(probe.variation.spec);
      if (!*probe.original) continue;  // nothing to compare with
      if (!Differs(probe.case_index, probe.variation.spec, **probe.original)) continue;
      return CaseGap{single_cases_[probe.case_index].cases.front().id, probe.variation.what,
                     Narrowed(probe.case_index, probe.variation)};
    }
    return std::nullopt;
  }

 private:
  // One variation of one case, and the original's image of it once drawn.
  struct ProbeCase {
    std::size_t case_index;
    CaseVariation variation;
    std::optional<Result<std::vector<float>>> original;
  };

  // The variations of kProbedCases of the cases, spread evenly over them in suite order from the
  // first to the last (all of them when there are no more).
  void PrepareProbes() {
    const std::size_t n = single_cases_.size();
    const std::size_t probed = std::min(n, kProbedCases);
    for (std::size_t j = 0; j < probed; ++j) {
      const std::size_t i = probed == n ? j : j * (n - 1) / (probed - 1);
      for (CaseVariation& v : CaseVariations(*binding_, single_cases_[i].cases.front())) {
        probes_.push_back({i, std::move(v), std::nullopt});
      }
    }
    original_runner_ = std::make_unique<Runner>(compiler_, renderer_);
    original_runner_->set_precision(precision_);
  }

  Result<std::vector<float>> DrawOriginal(const CaseSpec& spec) {
    if (!original_runner_) PrepareProbes();
    return original_runner_->Draw(suite_, spec);
  }

  // Whether the loaded mutant draws `spec` (a variation of case `i`) otherwise than `original`;
  // a draw that fails where the original's did not differs too.
  bool Differs(std::size_t i, const CaseSpec& spec, const std::vector<float>& original) {
    const auto drawn = runner_->Draw(single_cases_[i], spec);
    return !drawn || !SamePixels(*drawn, original);
  }

  // The inputs of `variation` (of case `i`) whose change alone tells the mutant apart, or all it
  // changes when none alone does.
  std::vector<GapInput> Narrowed(std::size_t i, const CaseVariation& variation) {
    const CaseSpec& base = single_cases_[i].cases.front();
    std::vector<std::string> uniforms;
    if (variation.uniforms.size() + variation.inputs.size() > 1) {
      for (const auto& [uniform, value] : variation.uniforms) {
        CaseSpec alone = base;
        alone.overrides[uniform] = UniformOverride{value, base.where};
        const auto original = DrawOriginal(alone);
        if (original && Differs(i, alone, *original)) uniforms.push_back(uniform);
      }
    }
    std::vector<GapInput> out;
    if (uniforms.empty()) {
      for (const auto& [uniform, value] : variation.uniforms) uniforms.push_back(uniform);
      for (const std::string& input : variation.inputs) {
        out.push_back({input, std::string(AttributeName(binding_->attributes.at(input))), {}});
      }
    }
    for (const std::string& uniform : uniforms) {
      const auto bound = binding_->uniforms.find(uniform);
      GapInput gap{uniform, bound == binding_->uniforms.end() ? "" : bound->second, {}};
      gap.in_every_case = CaseUniformValue(*binding_, single_cases_.front().cases.front(), uniform);
      for (const Suite& single : single_cases_) {
        if (CaseUniformValue(*binding_, single.cases.front(), uniform) != gap.in_every_case) {
          gap.in_every_case.reset();
          break;
        }
      }
      out.push_back(std::move(gap));
    }
    std::sort(out.begin(), out.end(),
              [](const GapInput& a, const GapInput& b) { return a.name < b.name; });
    return out;
  }

  const Suite& suite_;
  const Compiler& compiler_;
  Renderer& renderer_;
  const HarnessPrecision& precision_;
  const ShaderBinding* binding_ = nullptr;
  std::string shader_;
  RunResult baseline_;
  Stages stages_;
  ScratchFolder scratch_{"shadecheck-mutate"};
  fs::path vertex_path_;
  fs::path fragment_path_;
  std::vector<Suite> single_cases_;
  std::unique_ptr<Runner> runner_;  // a fresh one per mutant
  std::vector<ProbeCase> probes_;   // step 6's, made on first use, in the order they are tried
  std::unique_ptr<Runner> original_runner_;  // draws the original on them
};

}  // namespace

Result<MutationResult> RunMutants(const Suite& suite, std::string_view shader,
                                  std::span<const Mutant> mutants, const Compiler& compiler,
                                  Renderer& renderer, const MutantCallback& on_mutant,
                                  const MutationOptions& options) {
  MutantBench bench(suite, compiler, renderer, options.precision);
  if (auto ok = bench.Prepare(shader); !ok) return std::unexpected(ok.error());
  MutationResult out;
  out.shader = std::string(shader);
  out.cases = static_cast<int>(bench.cases());
  out.environment = bench.environment();
  for (const Mutant& mutant : mutants) {
    MutantOutcome outcome;
    outcome.mutant = mutant;
    auto compiles = bench.Load(mutant, outcome.detail);
    if (!compiles) return std::unexpected(compiles.error());
    // 3. Stillborn: the compiler rejects it, so no case could ever run it.
    if (!*compiles) {
      outcome.status = MutantStatus::kStillborn;
    } else {
      // 4. and 5. Killed at the first case whose status differs; else compare the images.
      bool identical = true;
      outcome.status = MutantStatus::kEquivalent;
      for (std::size_t i = 0; i < bench.cases(); ++i) {
        const CaseResult result = bench.Run(i);
        const CaseResult& before = bench.Baseline(i);
        if (result.status != before.status) {
          outcome.status = MutantStatus::kKilled;
          outcome.case_id = result.id;
          outcome.detail = Why(result);
          break;
        }
        identical = identical && SameImage(result, before);
      }
      if (outcome.status != MutantStatus::kKilled && !identical) {
        outcome.status = MutantStatus::kSurvived;
      }
      // 6. Equivalent on these cases only, if a variation of one tells it apart.
      if (outcome.status == MutantStatus::kEquivalent && options.probe_equivalents) {
        outcome.gap = bench.Probe();
        if (outcome.gap) outcome.status = MutantStatus::kEquivalentOnTheseCases;
      }
    }
    if (on_mutant) on_mutant(outcome);
    out.outcomes.push_back(std::move(outcome));
  }
  return out;
}

Result<std::vector<CaseKills>> KillsPerCase(const Suite& suite, std::string_view shader,
                                            std::span<const Mutant> mutants,
                                            const Compiler& compiler, Renderer& renderer,
                                            int enough, const HarnessPrecision& precision) {
  MutantBench bench(suite, compiler, renderer, precision);
  if (auto ok = bench.Prepare(shader); !ok) return std::unexpected(ok.error());
  std::vector<CaseKills> kills(bench.cases());
  for (std::size_t i = 0; i < bench.cases(); ++i) kills[i].id = bench.Baseline(i).id;
  for (const Mutant& mutant : mutants) {
    const bool wanted = std::any_of(kills.begin(), kills.end(),
                                    [&](const CaseKills& k) { return k.killed < enough; });
    if (!wanted) break;
    std::string stillborn;
    auto compiles = bench.Load(mutant, stillborn);
    if (!compiles) return std::unexpected(compiles.error());
    if (!*compiles) continue;
    for (std::size_t i = 0; i < bench.cases(); ++i) {
      if (kills[i].killed >= enough) continue;
      if (bench.Run(i).status == bench.Baseline(i).status) continue;
      ++kills[i].killed;
    }
  }
  return kills;
}

Result<std::vector<Mutant>> ShaderMutants(const Suite& suite, std::string_view shader,
                                          std::span<const std::string> operators) {
  const auto binding = suite.bindings.find(shader);
  if (binding == suite.bindings.end()) {
    return Fail("unknown shader '" + std::string(shader) + "'");
  }
  auto stages = ReadStages(suite, binding->second);
  if (!stages) return std::unexpected(stages.error());
  auto mutants =
      MutateStage(Stage::kVertex, binding->second.vertex_file, stages->vertex.text, operators);
  if (!mutants) return std::unexpected(mutants.error());
  auto fragment_mutants = MutateStage(Stage::kFragment, binding->second.fragment_file,
                                      stages->fragment.text, operators);
  if (!fragment_mutants) return std::unexpected(fragment_mutants.error());
  mutants->insert(mutants->end(), std::make_move_iterator(fragment_mutants->begin()),
                  std::make_move_iterator(fragment_mutants->end()));
  return mutants;
}

Result<MutationResult> MutateShader(const Suite& suite, std::string_view shader,
                                    const Compiler& compiler, Renderer& renderer,
                                    const MutantCallback& on_mutant,
                                    const MutationOptions& options) {
  auto mutants = ShaderMutants(suite, shader, CheckOperatorNames());
  if (!mutants) return std::unexpected(mutants.error());
  return RunMutants(suite, shader, *mutants, compiler, renderer, on_mutant, options);
}

}  // namespace shadecheck
