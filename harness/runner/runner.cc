#include "harness/runner/runner.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "harness/compare/precision.h"
#include "harness/compare/verdict_diff.h"
#include "harness/cases/toml_fields.h"
#include "harness/golden/golden_image.h"
#include "harness/runner/case_reference.h"
#include "harness/runner/definedness.h"
#include "reference/rasterizer.h"

namespace shadecheck {
namespace {

CaseResult ErrorResult(const CaseSpec& spec, std::string message) {
  return CaseResultFor(spec, CaseStatus::kError, std::move(message));
}

std::vector<float> ToFloats(const std::vector<glm::dvec4>& rgba) {
  std::vector<float> out;
  out.reserve(rgba.size() * 4);
  for (const glm::dvec4& p : rgba) {
    out.insert(out.end(), {static_cast<float>(p.r), static_cast<float>(p.g),
                           static_cast<float>(p.b), static_cast<float>(p.a)});
  }
  return out;
}

// Why a passing comparison does not meet the case's [expect] pixels, if it does not.
std::optional<std::string> UnmetPixelExpectation(PixelExpectation expectation,
                                                 const CompareResult& c) {
  switch (expectation) {
    case PixelExpectation::kAny:
      return std::nullopt;
    case PixelExpectation::kDefined:
      if (c.ambiguous + c.undefined == 0) return std::nullopt;
      return "expected every pixel defined and decided, found " + std::to_string(c.ambiguous) +
             " ambiguous and " + std::to_string(c.undefined) + " undefined";
    case PixelExpectation::kAmbiguous:
      if (c.ambiguous > 0 && c.undefined == 0) return std::nullopt;
      return "expected ambiguous pixels and none undefined, found " + std::to_string(c.ambiguous) +
             " ambiguous and " + std::to_string(c.undefined) + " undefined";
    case PixelExpectation::kUndefined:
      if (c.undefined > 0) return std::nullopt;
      return std::string("expected undefined pixels (flagged), found none");
  }
  return std::nullopt;
}

// "spirv and glsl disagree at 3 pixels: (1, 2) (5, 2) (7, 9)".
std::string DisagreementMessage(const std::vector<Frontend>& frontends, const VerdictDiff& diff) {
  std::string message = std::string(FrontendName(frontends[0])) + " and " +
                        std::string(FrontendName(frontends[1])) + " disagree at " +
                        std::to_string(diff.pixels) + (diff.pixels == 1 ? " pixel:" : " pixels:");
  for (const PixelPosition& p : diff.first) {
    message += " (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
  }
  if (diff.pixels > static_cast<std::int64_t>(diff.first.size())) message += " ...";
  return message;
}

// Where `vertex` or `fragment` declares uniform `name`: "path:line", or both paths if neither
// does on a line of its own.
std::string DeclarationSite(const StageSource& vertex, const StageSource& fragment,
                            std::string_view name) {
  for (const StageSource* stage : {&vertex, &fragment}) {
    if (const int line = UniformDeclarationLine(*stage, name); line > 0) {
      return stage->path + ":" + std::to_string(line);
    }
  }
  return vertex.path + " + " + fragment.path;
}

// "alice/phong.frag:23: uniform 'diffuse_albedo' is initialised to vec3(0.9, 0.9, 0.1), by
// shaders/phong.frag:23 to vec3(0.5, 0.2, 0.7): the cases test the latter".
std::string InitializerNote(const ChangedInitializer& changed, const CompiledProgram& program,
                            const StageSource& own_vertex, const StageSource& own_fragment) {
  return DeclarationSite(program.vertex_source, program.fragment_source, changed.uniform) +
         ": uniform '" + changed.uniform + "' is initialised to " +
         GlslSpelling(changed.submitted) + ", by " +
         DeclarationSite(own_vertex, own_fragment, changed.uniform) + " to " +
         GlslSpelling(changed.expected) + ": the cases test the latter";
}

// "alice/directional.frag:3: glslang's SPIR-V path refuses this ('#version' : ...), so the
// case runs through Mesa's GLSL front end (as with --frontend glsl)", from the first line of
// CompiledProgram::spirv_refusal.
std::string GlslFrontEndNote(std::string_view refusal) {
  const std::string_view first = refusal.substr(0, refusal.find('\n'));
  constexpr std::string_view kError = ": error: ";
  const std::size_t at = first.find(kError);
  const std::string_view where = at == std::string_view::npos ? "" : first.substr(0, at);
  const std::string_view what =
      at == std::string_view::npos ? first : first.substr(at + kError.size());
  return std::string(where) + (where.empty() ? "" : ": ") + "glslang's SPIR-V path refuses this (" +
         std::string(what) +
         "), so the case runs through Mesa's GLSL front end (as with --frontend glsl)";
}

}  // namespace

const Result<OwnShader>& Runner::OwnShaderFor(const Suite& suite, const ShaderBinding& binding,
                                              const Program& program) {
  const auto [slot, inserted] = own_shaders_.try_emplace(binding.path, Fail("not compiled"));
  Result<OwnShader>& own = slot->second;
  if (!inserted) return own;
  const std::filesystem::path folder = std::filesystem::path(binding.path).parent_path();
  const auto own_file = [&](const std::string& file) { return (folder / file).lexically_normal(); };
  const auto is_own = [&](const std::string& file) {
    return own_file(file) == FindSource(suite, binding, file).lexically_normal();
  };
  if (program.compiled && is_own(binding.vertex_file) && is_own(binding.fragment_file)) {
    own = OwnShader::Of(*program.compiled);
    return own;
  }
  auto vertex = ReadStage(own_file(binding.vertex_file).string());
  auto fragment = ReadStage(own_file(binding.fragment_file).string());
  if (!vertex || !fragment) {
    own = std::unexpected(vertex ? fragment.error() : vertex.error());
    return own;
  }
  auto compiled = compiler_.Compile(*vertex, *fragment);
  if (!compiled) {
    own = Fail(binding.path +
               ": its own shader, which gives the initialisers the "
               "cases test, does not compile: " +
               compiled.error().message);
    return own;
  }
  own = OwnShader::Of(*compiled);
  return own;
}

CaseResult CaseResultFor(const CaseSpec& spec, CaseStatus status, std::string message) {
  CaseResult result;
  result.id = spec.id;
  result.shader = spec.shader;
  result.path = spec.path;
  result.description = spec.description;
  result.status = status;
  result.message = std::move(message);
  return result;
}

std::string FrontendsName(const std::vector<Frontend>& frontends) {
  std::string name;
  for (const Frontend f : frontends)
    name += (name.empty() ? "" : "+") + std::string(FrontendName(f));
  return name;
}

namespace {

// A golden case's verdict from its comparison: at most share_over of its pixels over, its RMSE
// within the case's, if it gives one; `message` says how far it strays either way.
bool GoldenVerdict(const CaseSpec& spec, const CompareResult& comparison, double rmse,
                   std::string& message) {
  const GoldenTolerance& tolerance = spec.golden_tolerance;
  const auto allowed = static_cast<std::int64_t>(
      std::floor(tolerance.share_over * static_cast<double>(comparison.compared)));
  const bool within_rmse = !tolerance.rmse || rmse <= *tolerance.rmse;
  const bool passed = comparison.over_tolerance <= allowed && within_rmse;
  message = "golden image " + GoldenImagePath(spec).string() + " (same as before, not checked " +
            "against a formula): " + std::to_string(comparison.over_tolerance) + " of " +
            std::to_string(comparison.compared) + " pixels over (at most " +
            std::to_string(allowed) + "), RMSE " + FormatNumber(rmse, 3) +
            (tolerance.rmse ? " (at most " + FormatNumber(*tolerance.rmse) + ")" : "");
  return passed;
}

// A program's key among the compiled ones: the files its two stages are read from.
std::string ProgramKey(const Suite& suite, const ShaderBinding& binding) {
  return FindSource(suite, binding, binding.vertex_file).string() + '\n' +
         FindSource(suite, binding, binding.fragment_file).string();
}

}  // namespace

Runner::Runner(const Compiler& compiler, Renderer& renderer)
    : compiler_(compiler), renderer_(renderer) {}

Runner::~Runner() { DropPrograms(); }

void Runner::DropPrograms() {
  for (const auto& [key, program] : programs_) {
    for (const auto& handle : program->handles) {
      if (handle) renderer_.UnloadProgram(*handle);
    }
  }
  programs_.clear();
}

const Runner::Program& Runner::ProgramFor(const Suite& suite, const ShaderBinding& binding,
                                          bool* compiled) {
  auto& slot = programs_[ProgramKey(suite, binding)];
  if (slot) return *slot;
  *compiled = true;
  slot = std::make_unique<Program>();
  const auto vertex = ReadStage(FindSource(suite, binding, binding.vertex_file).string());
  const auto fragment = ReadStage(FindSource(suite, binding, binding.fragment_file).string());
  if (!vertex) {
    slot->compiled = std::unexpected(vertex.error());
  } else if (!fragment) {
    slot->compiled = std::unexpected(fragment.error());
  } else {
    slot->compiled = compiler_.Compile(*vertex, *fragment);
  }
  for (const Frontend frontend : frontends_) {
    if (slot->compiled) {
      slot->handles.push_back(renderer_.LoadProgram(*slot->compiled, frontend));
    } else {
      slot->handles.push_back(std::unexpected(slot->compiled.error()));
    }
  }
  return *slot;
}

// One case between its stages. The draws point into `meshes`, so it is never moved.
struct Runner::PreparedCase {
  const CaseSpec* spec = nullptr;
  std::optional<CaseResult> error;  // set if the case erred before it could be judged
  const Program* program = nullptr;
  CaseReference case_reference;    // its meshes never move once the draws point into them
  std::vector<std::string> notes;  // CaseResult::notes: case_reference's changed initialisers
  std::vector<DrawCall> draws;
  FrameSetup frame;
  Result<reference::ReferenceImage> expected = Fail("reference not computed");
  Result<std::vector<float>> actual = Fail("not rendered");
  std::optional<Result<std::vector<float>>> other;  // the second front end's image, if any
  // The images compared (CompareImages), on the reference's thread once both images exist.
  std::optional<CompareResult> comparison;
  std::optional<CompareResult> other_comparison;  // with `other`
  double golden_rmse = 0.0;                       // a golden case's RMSE against its image
  bool golden_recorded = false;                   // its image was recorded by this run
  StageTimes times;
};

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

std::unique_ptr<Runner::PreparedCase> Runner::Prepare(const Suite& suite, const CaseSpec& spec) {
  auto prepared = std::make_unique<PreparedCase>();
  PreparedCase& p = *prepared;
  p.spec = &spec;
  const auto fail = [&](std::string message) {
    p.error = ErrorResult(spec, std::move(message));
    return std::move(prepared);
  };
  const auto binding_it = suite.bindings.find(spec.shader);
  if (binding_it == suite.bindings.end()) {
    return fail(spec.path + ": unknown shader '" + spec.shader + "'");
  }
  const ShaderBinding& binding = binding_it->second;
  bool compiled = false;
  const auto compile_start = Clock::now();
  const Program& program = ProgramFor(suite, binding, &compiled);
  if (compiled) p.times.compile = Clock::now() - compile_start;
  for (const auto& handle : program.handles) {
    if (!handle) return fail(handle.error().message);
  }
  p.program = &program;
  const ShaderInterface& interface = program.compiled->interface;
  if (!program.compiled->spirv_refusal.empty()) {
    p.notes.push_back(GlslFrontEndNote(program.compiled->spirv_refusal));
  }

  const auto setup_start = Clock::now();
  // The binding's own shader (the lecture's) gives the values of uniforms kept at their
  // initialisers, and tells what the program adds beyond it (which keeps GL's values): needed
  // only where the program has a uniform or an input the binding does not name.
  const OwnShader* own = nullptr;
  const bool keeps_initializers =
      std::any_of(binding.uniforms.begin(), binding.uniforms.end(),
                  [](const auto& bound) { return bound.second == kInitializer; });
  const bool names_all =
      std::all_of(interface.uniforms.begin(), interface.uniforms.end(),
                  [&](const UniformInfo& u) { return binding.uniforms.contains(u.name); }) &&
      std::all_of(interface.inputs.begin(), interface.inputs.end(),
                  [&](const InputInfo& in) { return binding.attributes.contains(in.name); });
  if (keeps_initializers || !names_all) {
    const Result<OwnShader>& own_shader = OwnShaderFor(suite, binding, program);
    if (!own_shader && keeps_initializers) return fail(own_shader.error().message);
    if (own_shader) own = &*own_shader;  // else the program is judged as if it were its own
  }
  const auto attributes = BindAttributes(binding, interface, own);
  if (!attributes) return fail(attributes.error().message);
  auto built =
      BuildCaseReference(binding, interface, spec, {.own_shader = own, .effects = std::nullopt});
  if (!built) return fail(built.error().message);
  p.case_reference = std::move(*built);
  for (const ChangedInitializer& changed : p.case_reference.changed_initializers) {
    p.notes.push_back(InitializerNote(changed, *program.compiled, own->vertex, own->fragment));
  }
  p.draws = DrawCallsOf(p.case_reference, *attributes);

  const Scene& scene = spec.scene;
  p.frame.width = scene.width;
  p.frame.height = scene.height;
  p.frame.clear_color = scene.clear_color;
  p.frame.depth_test = p.case_reference.depth_test;
  p.frame.clear_depth = scene.clear_depth;
  p.frame.provoking_first = scene.provoking_vertex == ProvokingVertex::kFirst;
  p.frame.unorm8 = precision_.unorm8;
  p.times.setup = Clock::now() - setup_start;
  return prepared;
}

bool Runner::ChecksCheaply() const {
  // The cheap check judges against one image at full precision; a second front end's image, an
  // 8-bit framebuffer or probes need every band.
  return !exhaustive_bands_ && frontends_.size() == 1 && precision_.bands && !precision_.unorm8 &&
         precision_.probes == 0;
}

void Runner::ComputeReference(PreparedCase& p) const {
  const auto start = Clock::now();
  if (p.spec->golden) {
    p.expected = GoldenExpected(p);
    p.times.reference += Clock::now() - start;
    CompareImages(p);
    return;
  }
  CaseDrawOptions options;
  options.bands = precision_.bands;
  if (ChecksCheaply() && p.actual) options.actual = &*p.actual;
  p.expected = [&]() -> Result<reference::ReferenceImage> {
    auto expected = DrawCaseReference(p.case_reference, *p.spec, options);
    if (!expected) return expected;
    if (precision_.unorm8) QuantizeToUnorm8(*expected);
    KeepProbes(*expected, precision_.probes);
    return expected;
  }();
  p.times.reference += Clock::now() - start;
  CompareImages(p);
}

Result<reference::ReferenceImage> Runner::GoldenExpected(PreparedCase& p) const {
  const CaseSpec& spec = *p.spec;
  const std::filesystem::path path = GoldenImagePath(spec);
  if (record_golden_) {
    if (!p.actual) return std::unexpected(p.actual.error());
    SHADECHECK_RETURN_IF_ERROR(
        WriteGoldenImage(path, GoldenImage{spec.scene.width, spec.scene.height, *p.actual}));
    p.golden_recorded = true;
  }
  auto golden = ReadGoldenImage(path, spec.scene.width, spec.scene.height);
  if (!golden) return Fail(At(spec.where, golden.error().message));
  if (p.actual) p.golden_rmse = GoldenRmse(*golden, *p.actual);
  return GoldenReference(spec, *golden);
}

void Runner::CompareImages(PreparedCase& p) const {
  if (!p.expected || !p.actual || (p.other && !*p.other)) return;
  const auto start = Clock::now();
  CompareConfig config = compare_config_;
  if (precision_.unorm8) config.abs_tolerance += 1.0 / kUnorm8Max;  // either rounding
  p.comparison = Compare(*p.expected, *p.actual, config);
  if (p.other) p.other_comparison = Compare(*p.expected, **p.other, config);
  p.times.compare += Clock::now() - start;
}

void Runner::Render(PreparedCase& p) {
  const auto start = Clock::now();
  p.actual = renderer_.Render(*p.program->handles.front(), p.frame, p.draws);
  StageTimes::Duration readback = renderer_.last_render_times().readback;
  if (p.program->handles.size() > 1) {
    p.other = renderer_.Render(*p.program->handles[1], p.frame, p.draws);
    readback += renderer_.last_render_times().readback;
  }
  const StageTimes::Duration total = Clock::now() - start;
  p.times.readback = std::min(readback, total);
  p.times.render = total - p.times.readback;
}

CaseResult Runner::Finish(PreparedCase& p) {
  const CaseSpec& spec = *p.spec;
  const auto erred = [&](std::string message) {
    CaseResult error = ErrorResult(spec, std::move(message));
    error.times = p.times;
    return error;
  };
  if (p.error) {
    p.error->times = p.times;
    return std::move(*p.error);
  }
  if (!p.expected) return erred(p.expected.error().message);
  if (!p.actual) return erred(p.actual.error().message);
  if (p.other && !*p.other) return erred(p.other->error().message);
  const reference::ReferenceImage& expected = *p.expected;
  if (!p.comparison) CompareImages(p);  // the reference ran before the render (Explain)
  const auto compare_start = Clock::now();

  CaseResult result = CaseResultFor(spec, CaseStatus::kFail);  // the status is decided below
  result.effects = std::move(p.case_reference.effects);
  result.comparison = std::move(p.comparison);
  result.depth_ties = expected.depth_ties;
  std::optional<VerdictDiff> disagreement;
  if (p.other) {
    VerdictDiff diff = CompareVerdicts(*result.comparison, *p.other_comparison, spec.scene.width);
    if (diff.pixels > 0) disagreement = std::move(diff);
  }
  // The rule that a case has a defined pixel (definedness.h), checked here too, for suites that
  // skip the check at load; where it fails, line 1 of the file is blamed.
  if (precision_.bands && precision_.probes == 0 && !spec.informational &&
      !HasDefinedPixel(expected)) {
    result.status = CaseStatus::kError;
    result.message = At(SourcePos{spec.path, 1, 1}, kNoDefinedPixel);
    p.times.compare += Clock::now() - compare_start;
    result.times = p.times;
    return result;
  }
  bool passed = result.comparison->passed;
  if (spec.golden) {
    result.golden = true;
    passed = GoldenVerdict(spec, *result.comparison, p.golden_rmse, result.message);
    if (p.golden_recorded) {
      result.notes.push_back("recorded its golden image " + GoldenImagePath(spec).string());
    }
  } else if (passed) {
    if (auto unmet = UnmetPixelExpectation(spec.expect_pixels, *result.comparison)) {
      passed = false;
      result.message = *unmet;
    }
  }
  if (!spec.expect_xfail) {
    result.status = passed ? CaseStatus::kPass : CaseStatus::kFail;
  } else if (passed) {
    result.status = CaseStatus::kFail;
    result.message = "expected to fail (" + spec.expect_reason + ") but passed";
  } else {
    result.status = CaseStatus::kXfail;
    result.message = spec.expect_reason;
  }
  if (disagreement) {
    result.status = CaseStatus::kDisagree;
    result.message = DisagreementMessage(frontends_, *disagreement);
  }
  result.notes.insert(result.notes.end(), p.notes.begin(), p.notes.end());
  const std::vector<ChangedInitializer>& changed = p.case_reference.changed_initializers;
  if (initializers_graded_ && !changed.empty() &&
      (result.status == CaseStatus::kPass || result.status == CaseStatus::kXfail)) {
    result.status = CaseStatus::kFail;
    std::string uniforms;
    for (const ChangedInitializer& c : changed) {
      uniforms += (uniforms.empty() ? "'" : ", '") + c.uniform + "'";
    }
    result.message = "the shader initialises " + uniforms +
                     " otherwise than the lecture, and the rubric grades initialisers (" +
                     result.notes.front() + ")";
  }
  const auto report_start = Clock::now();
  p.times.compare += report_start - compare_start;
  if (result.status != CaseStatus::kPass || keep_images_) {
    result.width = spec.scene.width;
    result.height = spec.scene.height;
    result.expected = ToFloats(expected.rgba);
    result.actual = std::move(*p.actual);
  }
  p.times.report = Clock::now() - report_start;
  result.times = p.times;
  return result;
}

Result<CaseReference> Runner::Reference(const Suite& suite, const CaseSpec& spec) {
  const std::unique_ptr<PreparedCase> p = Prepare(suite, spec);
  if (p->error) return Fail(p->error->message);
  return std::move(p->case_reference);  // the draws that point into it go with `p`
}

Result<std::vector<float>> Runner::Draw(const Suite& suite, const CaseSpec& spec) {
  const std::unique_ptr<PreparedCase> p = Prepare(suite, spec);
  if (p->error) return Fail(p->error->message);
  Render(*p);
  return std::move(p->actual);
}

Result<CaseDraws> Runner::Draws(const Suite& suite, const CaseSpec& spec) {
  const std::unique_ptr<PreparedCase> p = Prepare(suite, spec);
  if (p->error) return Fail(p->error->message);
  return CaseDraws{
      .reference = std::move(p->case_reference), .frame = p->frame, .draws = std::move(p->draws)};
}

Result<PixelExplanation> Runner::Explain(const Suite& suite, const CaseSpec& spec, int x, int y) {
  if (spec.golden) {
    return Fail(spec.id + " is a golden case: no formula to explain; its report's " +
                "images show where the output differs from " + GoldenImagePath(spec).string());
  }
  if (x < 0 || y < 0 || x >= spec.scene.width || y >= spec.scene.height) {
    return Fail("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside case " +
                spec.id + "'s " + std::to_string(spec.scene.width) + " x " +
                std::to_string(spec.scene.height) + " image");
  }
  PixelExplanation explanation;
  explanation.x = x;
  explanation.y = y;
  const std::unique_ptr<PreparedCase> p = Prepare(suite, spec);
  if (!p->error) {
    ComputeReference(*p);
    for (std::size_t i = 0; i < p->case_reference.models.size(); ++i) {
      const CaseReference& drawn = p->case_reference;
      auto trace = reference::TracePixel(*drawn.models[i], drawn.meshes[i], spec.scene.width,
                                         spec.scene.height, DrawStateOf(drawn), x, y);
      if (trace && *trace) {
        explanation.object = static_cast<int>(i);
        explanation.trace = **trace;
        explanation.uniforms = drawn.reference_uniforms[i];
      }
    }
    Render(*p);
    if (p->expected && p->actual) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(spec.scene.width) + x;
      explanation.coverage = p->expected->coverage[i];
      explanation.expected = p->expected->rgba[i];
      if (!p->expected->bands.empty()) {
        explanation.band = p->expected->bands[i];
        explanation.branches = reference::BranchBandsOf(*p->expected, *explanation.band);
      }
      for (std::size_t c = 0; c < 4; ++c) explanation.actual[c] = (*p->actual)[i * 4 + c];
    }
  }
  explanation.result = Finish(*p);
  if (explanation.result.status == CaseStatus::kError) {
    return Fail(explanation.result.message);
  }
  return explanation;
}

RunResult Runner::Run(const Suite& suite, const std::function<void(CaseResult&)>& on_case) {
  const auto run_start = Clock::now();
  RunResult run;
  run.environment = Environment{renderer_.name(),           FrontendsName(frontends_),
                                renderer_.gl_renderer(),    renderer_.gl_version(),
                                Compiler::GlslangVersion(), Compiler::SpirvToolsVersion()};
  run.threads = threads_;
  const std::size_t count = suite.cases.size();
  // Cases are prepared this far ahead of the one being rendered, so that the other threads have
  // references to compute, also while this thread waits for a new program's first draw (llvmpipe
  // generates its code then, which without a shader cache takes longer than several cases'
  // references). It bounds the images alive at once.
  const std::size_t lookahead = 6 * static_cast<std::size_t>(threads_);

  std::vector<std::unique_ptr<PreparedCase>> slots(count);
  std::vector<char> done(count, 0);  // guarded by `mutex`
  std::deque<std::size_t> queue;     // cases whose reference nobody has started; by `mutex`
  bool stop = false;                 // by `mutex`
  std::mutex mutex;
  std::condition_variable changed;

  const auto compute = [&](std::size_t i) {
    ComputeReference(*slots[i]);
    const std::lock_guard lock(mutex);
    done[i] = 1;
    changed.notify_all();
  };
  std::vector<std::jthread> workers;
  for (int w = 1; w < threads_; ++w) {
    workers.emplace_back([&] {
      std::unique_lock lock(mutex);
      for (;;) {
        changed.wait(lock, [&] { return stop || !queue.empty(); });
        if (queue.empty()) return;
        const std::size_t i = queue.front();
        queue.pop_front();
        lock.unlock();
        compute(i);
        lock.lock();
      }
    });
  }

  std::size_t next_prepared = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (cancelled_ && cancelled_()) break;
    // Cases ahead are prepared and rendered here, then their references queued: the reference
    // reads the rendered image (the cheap check).
    for (; next_prepared < count && next_prepared <= i + lookahead; ++next_prepared) {
      slots[next_prepared] = Prepare(suite, suite.cases[next_prepared]);
      if (slots[next_prepared]->error) continue;
      Render(*slots[next_prepared]);
      const std::lock_guard lock(mutex);
      queue.push_back(next_prepared);
      changed.notify_one();
    }
    PreparedCase& p = *slots[i];
    if (!p.error) {
      // Help with the queued references until this case's is done.
      std::unique_lock lock(mutex);
      while (!done[i]) {
        if (queue.empty()) {
          changed.wait(lock);
          continue;
        }
        const std::size_t j = queue.front();
        queue.pop_front();
        lock.unlock();
        compute(j);
        lock.lock();
      }
    }
    run.cases.push_back(Finish(p));
    slots[i].reset();
    const auto report_start = Clock::now();
    if (on_case) on_case(run.cases.back());
    run.cases.back().times.report += Clock::now() - report_start;
    run.totals += run.cases.back().times;
  }
  {
    const std::lock_guard lock(mutex);
    stop = true;
    queue.clear();  // a cancelled run's cases not started
    changed.notify_all();
  }
  workers.clear();  // joins
  run.wall = Clock::now() - run_start;
  return run;
}

}  // namespace shadecheck
