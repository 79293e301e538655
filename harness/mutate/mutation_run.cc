#include "harness/mutate/mutation_run.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary folder, removed with the object.
class ScratchFolder {
 public:
  ScratchFolder() {
    static std::atomic<int> counter{0};
    const fs::path temp = fs::temp_directory_path(error_);
    if (error_) return;
    root_ = temp /
            ("shadecheck-mutate-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(root_, error_);
    if (!error_) fs::create_directories(root_, error_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    if (!root_.empty()) fs::remove_all(root_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  /// Empty when the folder could not be made, else the folder.
  Result<fs::path> root() const {
    if (error_) return Fail("cannot make a scratch folder: " + error_.message());
    return root_;
  }

 private:
  std::error_code error_;
  fs::path root_;
};

Result<void> WriteFile(const fs::path& file, const std::string& text) {
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (error || !out) return Fail(file.string() + ": cannot write the mutant's source");
  return {};
}

bool SameImage(const CaseResult& a, const CaseResult& b) {
  if (a.width != b.width || a.height != b.height || a.actual.size() != b.actual.size()) {
    return false;
  }
  return a.actual.empty() ||
         std::memcmp(a.actual.data(), b.actual.data(), a.actual.size() * sizeof(float)) == 0;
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

int MutationResult::Count(MutantStatus status) const {
  return static_cast<int>(
      std::count_if(outcomes.begin(), outcomes.end(),
                    [&](const MutantOutcome& o) { return o.status == status; }));
}

std::optional<double> MutationResult::Score() const {
  const int scored = static_cast<int>(outcomes.size()) - Count(MutantStatus::kStillborn) -
                     Count(MutantStatus::kEquivalent);
  if (scored <= 0) return std::nullopt;
  return static_cast<double>(Count(MutantStatus::kKilled)) / scored;
}

std::vector<std::string> ShadersWithCases(const Suite& suite) {
  std::set<std::string> shaders;
  for (const CaseSpec& spec : suite.cases) shaders.insert(spec.shader);
  return {shaders.begin(), shaders.end()};
}

Result<MutationResult> RunMutants(const Suite& suite, std::string_view shader,
                                  std::span<const Mutant> mutants, const Compiler& compiler,
                                  Renderer& renderer, const MutantCallback& on_mutant,
                                  const HarnessPrecision& precision) {
  const auto binding_it = suite.bindings.find(shader);
  if (binding_it == suite.bindings.end()) {
    return Fail("unknown shader '" + std::string(shader) + "'");
  }
  const ShaderBinding& binding = binding_it->second;

  // 1. The baseline: the original on the shader's cases, every image kept.
  Suite original = suite;
  original.cases.clear();
  for (const CaseSpec& spec : suite.cases) {
    if (spec.shader == shader) original.cases.push_back(spec);
  }
  if (original.cases.empty()) {
    return Fail("shader '" + std::string(shader) + "' has no cases");
  }
  Runner baseline_runner(compiler, renderer);
  baseline_runner.set_keep_images(true);
  baseline_runner.set_precision(precision);
  const RunResult baseline = baseline_runner.Run(original, nullptr);
  for (const CaseResult& result : baseline.cases) {
    if (result.status != CaseStatus::kPass && result.status != CaseStatus::kXfail) {
      return Fail(std::string(shader) + ": the original shader does not pass case " + result.id +
                  " (" + FirstLine(Why(result)) +
                  "); the mutation check needs cases the shader passes");
    }
  }

  // 2. A scratch copy of both stages; each mutant overwrites its own.
  auto stages = ReadStages(suite, binding);
  if (!stages) return std::unexpected(stages.error());
  const ScratchFolder scratch;
  auto root = scratch.root();
  if (!root) return std::unexpected(root.error());
  const fs::path vertex_path = *root / binding.vertex_file;
  const fs::path fragment_path = *root / binding.fragment_file;

  // One suite per case, so that a mutant stops at its first killing case.
  std::vector<Suite> single_cases;
  Suite scratch_suite = original;
  scratch_suite.cases.clear();
  scratch_suite.source_folders = {*root};
  scratch_suite.falls_back_to_binding_folder = false;
  for (const CaseSpec& spec : original.cases) {
    single_cases.push_back(scratch_suite);
    single_cases.back().cases.push_back(spec);
  }

  MutationResult out;
  out.shader = std::string(shader);
  out.cases = static_cast<int>(original.cases.size());
  for (const Mutant& mutant : mutants) {
    const std::string& expected_file =
        mutant.stage == Stage::kVertex ? binding.vertex_file : binding.fragment_file;
    if (mutant.file != expected_file) {
      return Fail("a mutant of " + mutant.file + " is not of shader '" + std::string(shader) +
                  "', whose " + std::string(StageName(mutant.stage)) + " stage is " +
                  expected_file);
    }
    StageSource vertex{vertex_path.string(), stages->vertex.text};
    StageSource fragment{fragment_path.string(), stages->fragment.text};
    (mutant.stage == Stage::kVertex ? vertex : fragment).text = mutant.text;
    if (auto ok = WriteFile(vertex_path, vertex.text); !ok) return std::unexpected(ok.error());
    if (auto ok = WriteFile(fragment_path, fragment.text); !ok) return std::unexpected(ok.error());

    MutantOutcome outcome;
    outcome.mutant = mutant;
    // 3. Stillborn: the compiler rejects it, so no case could ever run it.
    if (auto compiled = compiler.Compile(vertex, fragment); !compiled) {
      outcome.status = MutantStatus::kStillborn;
      outcome.detail = FirstLine(compiled.error().message);
    } else {
      // 4. and 5. Killed at the first case whose status differs; else compare the images.
      Runner runner(compiler, renderer);
      runner.set_keep_images(true);
      runner.set_precision(precision);
      bool identical = true;
      outcome.status = MutantStatus::kEquivalent;
      for (size_t i = 0; i < single_cases.size(); ++i) {
        const RunResult run = runner.Run(single_cases[i], nullptr);
        const CaseResult& result = run.cases.front();
        const CaseResult& before = baseline.cases[i];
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
    }
    if (on_mutant) on_mutant(outcome);
    out.outcomes.push_back(std::move(outcome));
  }
  return out;
}

Result<MutationResult> MutateShader(const Suite& suite, std::string_view shader,
                                    const Compiler& compiler, Renderer& renderer,
                                    const MutantCallback& on_mutant,
                                    const HarnessPrecision& precision) {
  const auto binding = suite.bindings.find(shader);
  if (binding == suite.bindings.end()) {
    return Fail("unknown shader '" + std::string(shader) + "'");
  }
  auto stages = ReadStages(suite, binding->second);
  if (!stages) return std::unexpected(stages.error());
  auto mutants = MutateStage(Stage::kVertex, binding->second.vertex_file, stages->vertex.text);
  if (!mutants) return std::unexpected(mutants.error());
  auto fragment_mutants =
      MutateStage(Stage::kFragment, binding->second.fragment_file, stages->fragment.text);
  if (!fragment_mutants) return std::unexpected(fragment_mutants.error());
  mutants->insert(mutants->end(), std::make_move_iterator(fragment_mutants->begin()),
                  std::make_move_iterator(fragment_mutants->end()));
  return RunMutants(suite, shader, *mutants, compiler, renderer, on_mutant, precision);
}

}  // namespace shadecheck
