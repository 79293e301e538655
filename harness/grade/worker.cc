#include "harness/grade/worker.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <string>

#include "harness/grade/feedback.h"
#include "harness/grade/mutant_images.h"
#include "harness/grade/render_cache.h"
#include "harness/runner/definedness.h"
#include "harness/grade/formulas.h"
#include "harness/grade/grader.h"
#include "harness/grade/worker_protocol.h"

namespace shadecheck {
namespace {

// CPU seconds the process has used, all threads (llvmpipe's included).
double CpuSecondsUsed() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Lets the next case use `budget` more CPU seconds before the kernel sends SIGXCPU.
void LimitCpu(double budget) {
  if (budget <= 0.0) return;
  rlimit limit{};
  ::getrlimit(RLIMIT_CPU, &limit);
  limit.rlim_cur = static_cast<rlim_t>(std::ceil(CpuSecondsUsed() + budget));
  if (limit.rlim_max != RLIM_INFINITY && limit.rlim_cur > limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
  }
  ::setrlimit(RLIMIT_CPU, &limit);
}

// The text of the shader file `path` as ReadStage reads it (never a FIFO, never outside its
// folder); empty if it cannot be read.
std::string TextOf(const std::filesystem::path& path) {
  auto stage = ReadStage(path.string());
  return stage ? std::move(stage->text) : std::string();
}

// An error about a uniform ("uniform 'Shininess' (int) is bound to ...", located in the binding
// file) located where the submission's own file of `spec`'s shader declares it, so the student
// sees their line: "sub/directional.frag:13: error: uniform ...". Unchanged if not found.
std::string LocateInSubmission(const Suite& suite, const CaseSpec& spec,
                               const std::string& message) {
  static const std::regex kUniform("uniform '([A-Za-z_][A-Za-z0-9_]*)'");
  std::smatch match;
  if (!std::regex_search(message, match, kUniform)) return message;
  const auto binding = suite.bindings.find(spec.shader);
  if (binding == suite.bindings.end()) return message;
  for (const std::string& file : {binding->second.vertex_file, binding->second.fragment_file}) {
    const std::filesystem::path path = PrimarySourceFolder(suite, binding->second) / file;
    if (const int line = UniformDeclarationLine({path.string(), TextOf(path)}, match[1].str())) {
      return path.string() + ":" + std::to_string(line) + ": error: " + message;
    }
  }
  return message;
}

// The interface check of failing cases: the first uniform of the lecture's program of a shader
// that the submission's program lacks or types differently, per shader.
class InterfaceCheck {
 public:
  InterfaceCheck(const Compiler& compiler, const Suite& suite, bool enabled)
      : compiler_(compiler), suite_(suite), enabled_(enabled) {}

  /// What is wrong with the submission's interface of `spec`'s shader, if anything.
  std::optional<std::string> Check(const CaseSpec& spec) {
    if (!enabled_) return std::nullopt;
    const auto found = checked_.find(spec.shader);
    if (found != checked_.end()) return found->second;
    std::optional<std::string>& verdict = checked_[spec.shader];
    const auto binding = suite_.bindings.find(spec.shader);
    if (binding == suite_.bindings.end()) return verdict;
    const ShaderBinding& b = binding->second;
    const auto program =
        [this, &b](const std::filesystem::path& vertex,
                   const std::filesystem::path& fragment) -> std::optional<ShaderInterface> {
      const auto v = ReadStage(vertex.string());
      const auto f = ReadStage(fragment.string());
      if (!v || !f) return std::nullopt;
      auto compiled = compiler_.Compile(*v, *f);
      if (!compiled) return std::nullopt;
      return compiled->interface;
    };
    const auto lecture = program(b.folder / b.vertex_file, b.folder / b.fragment_file);
    const auto submitted =
        program(FindSource(suite_, b, b.vertex_file), FindSource(suite_, b, b.fragment_file));
    if (!lecture || !submitted) return verdict;
    std::string files;
    for (const std::string& file : {b.vertex_file, b.fragment_file}) {
      const std::filesystem::path path = PrimarySourceFolder(suite_, b) / file;
      if (!HasSourceEntry(path)) continue;
      files += (files.empty() ? "" : " + ") + path.string();
    }
    for (const UniformInfo& expected : lecture->uniforms) {
      const UniformInfo* actual = submitted->FindUniform(expected.name);
      if (actual == nullptr && !Declares(b, expected.name)) {
        verdict = files + ": error: no uniform '" + expected.name + "' (" + expected.type_name +
                  "), which " + std::string(OwnShadersOwner(suite_)) + " " + b.name +
                  " shader has: declare it as that shader does";
        break;
      }
      if (actual != nullptr && actual->type_name != expected.type_name) {
        verdict = files + ": error: uniform '" + expected.name + "' is a " + actual->type_name +
                  ", " + std::string(OwnShadersOwner(suite_)) + " " + b.name + " shader has a " +
                  expected.type_name;
        break;
      }
    }
    return verdict;
  }

 private:
  // Whether the stage sources the submission is graded with declare uniform `name` (one left
  // unused, which the compiler drops, is the submission's choice).
  bool Declares(const ShaderBinding& b, const std::string& name) const {
    for (const std::string& file : {b.vertex_file, b.fragment_file}) {
      const std::filesystem::path path = FindSource(suite_, b, file);
      if (UniformDeclarationLine({path.string(), TextOf(path)}, name) > 0) return true;
    }
    return false;
  }

  const Compiler& compiler_;
  const Suite& suite_;
  bool enabled_;
  std::map<std::string, std::optional<std::string>, std::less<>> checked_;
};

// The formulas `options` accepts for `shader`.
std::vector<std::string> AcceptedFor(const WorkerOptions& options, const std::string& shader) {
  const auto found = options.formulas.find(shader);
  return found != options.formulas.end() ? found->second : DefaultFormulas();
}

// A case's result under grade, and the formula's case it was judged by.
struct Judged {
  CaseResult result;
  CaseSpec spec;
};

// `spec` judged by each formula the grader accepts, in order, until one passes: that result,
// naming the formula; else the first formula's, which the feedback then describes. `one` is the
// suite the case runs in alone (its cases are replaced).
Judged JudgeByFormulas(Runner& runner, Suite& one, const CaseSpec& spec,
                       const WorkerOptions& options) {
  std::vector<CaseFormula> formulas;
  if (const auto binding = one.bindings.find(spec.shader);
      binding != one.bindings.end() && !spec.golden) {  // a golden case has no formula
    formulas = FormulasFor(spec, binding->second, AcceptedFor(options, spec.shader));
  }
  if (formulas.empty()) formulas.push_back({std::string(kAsWrittenFormula), {}, spec});
  std::optional<Judged> first;
  StageTimes times;  // of every formula tried
  for (CaseFormula& formula : formulas) {
    one.cases = {formula.spec};
    RunResult run = runner.Run(one, nullptr);
    CaseResult& result = run.cases.at(0);
    times += result.times;
    result.times = times;
    if (result.status == CaseStatus::kPass) {
      result.grade.matched = formula.name;
      result.grade.corrections = std::move(formula.corrections);
      if (formula.name == kFixedFormula) {
        std::string made;
        for (const std::string& c : result.grade.corrections) {
          made += (made.empty() ? "" : ", ") + c;
        }
        result.message =
            "matches " + std::string(OwnShadersOwner(one)) + " formula corrected (" + made + ")";
      }
      return {std::move(result), std::move(formula.spec)};
    }
    if (!first) first = Judged{std::move(result), formula.spec};
    if (first->result.status != CaseStatus::kFail) break;  // an error no formula mends
  }
  first->result.times = times;
  return std::move(*first);
}

}  // namespace

/// The rendered images a worker keeps for the feedback: the submission's images of a shader's
/// cases (each width x height RGBA floats), drawn when judged
/// and asked for again when a mutant is checked against every case.
constexpr std::size_t kFeedbackRenderCacheBytes = std::size_t{64} << 20;

Result<void> ServeWorker(const Suite& suite, const WorkerOptions& options, int out_fd) {
  auto renderer = CreateOsMesaRenderer();
  if (!renderer) return std::unexpected(renderer.error());
  const Compiler compiler;
  // The feedback compares the submission's image of every case of a failing case's shader with
  // its mutants': with it, the images drawn when the cases were judged are taken again.
  CachingRenderer drawn_once(**renderer, options.feedback ? kFeedbackRenderCacheBytes : 0);
  Runner runner(compiler, drawn_once);
  const Environment environment{(*renderer)->name(),        FrontendsName({Frontend::kSpirv}),
                                (*renderer)->gl_renderer(), (*renderer)->gl_version(),
                                Compiler::GlslangVersion(), Compiler::SpirvToolsVersion()};
  if (auto sent = WriteMessage(out_fd, HelloMessage(environment)); !sent) return sent;

  InterfaceCheck interface(compiler, suite, options.interface_check);
  MutantImages mutant_images(compiler, **renderer, suite, options.feedback_cache,
                             (*renderer)->gl_renderer() + "\n" + (*renderer)->gl_version());
  FeedbackInputs feedback_inputs{runner, suite, mutant_images, options.all_cases};
  FeedbackMemory feedback_memory;
  runner.set_initializers_graded(options.initializers_graded);
  Suite one = suite;
  one.cases.clear();  // each case runs alone in it
  for (const CaseSpec& case_spec : suite.cases) {
    LimitCpu(options.cpu_seconds);
    auto [result, spec] = JudgeByFormulas(runner, one, case_spec, options);
    one.cases = {spec};
    if (result.status == CaseStatus::kError) {
      result.message = LocateInSubmission(suite, spec, result.message);
    }
    if (result.status == CaseStatus::kFail) {
      if (auto mismatch = interface.Check(spec)) {
        result.status = CaseStatus::kError;
        result.message = *mismatch;
        result.comparison.reset();
        result.width = result.height = 0;
        result.expected.clear();
        result.actual.clear();
      }
    }
    if (options.feedback && result.status == CaseStatus::kFail) {
      if (auto sent = WriteMessage(out_fd, JudgedMessage(result)); !sent) return sent;
      LimitCpu(kFeedbackTimeouts * options.cpu_seconds);
      const auto feedback_start = std::chrono::steady_clock::now();
      if (auto described = DescribeFailure(feedback_inputs, case_spec, result, feedback_memory)) {
        result.grade.feedback = {.sentence = std::move(described->sentence),
                                 .edits = std::move(described->edits)};
      }
      result.times.feedback = std::chrono::steady_clock::now() - feedback_start;
    }
    if (auto sent = WriteMessage(out_fd, ResultMessage(result)); !sent) return sent;
  }
  return {};
}

}  // namespace shadecheck
