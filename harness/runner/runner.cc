#include "harness/runner/runner.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "harness/compare/precision.h"
#include "harness/compare/verdict_diff.h"
#include "harness/runner/effects.h"
#include "harness/scene/mesh_builder.h"
#include "harness/scene/quantities.h"
#include "reference/rasterizer.h"

namespace shadecheck {
namespace {

// An override of a different but convertible type: an integer literal for a float uniform, or
// an integral float for an int uniform.
std::optional<Value> Coerce(const Value& value, ValueType type) {
  if (value.type == type) return value;
  if (value.type == ValueType::kInt && type == ValueType::kFloat) return Value::Float(value.v[0]);
  if (value.type == ValueType::kFloat && type == ValueType::kInt &&
      value.v[0] == static_cast<double>(static_cast<int>(value.v[0]))) {
    return Value::Int(static_cast<int>(value.v[0]));
  }
  return std::nullopt;
}

std::string Describe(const UniformInfo& u) { return "'" + u.name + "' (" + u.type_name + ")"; }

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

// The reference option the runner consumes itself: the provoking vertex the reference assumes.
constexpr std::string_view kProvokingOption = "provoking_vertex";

struct Reference {
  reference::ModelOptions options;  // for the model
  reference::DrawState state;
};

// Splits a case's [reference] options into the model's and the rasteriser's.
Reference ReferenceSetup(const CaseSpec& spec) {
  Reference out;
  out.state.depth_test = spec.scene.depth_test;
  out.state.bands = true;  // the verdict comes from each pixel's band
  out.state.provoking_first = spec.scene.provoking_vertex == ProvokingVertex::kFirst;
  for (const auto& [name, value] : spec.reference_options) {
    if (name != kProvokingOption) {
      out.options[name] = value;
      continue;
    }
    out.state.provoking_first = value == "first";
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

// A model's complaint about an option, located at that option in the case file.
std::string LocateModelError(const CaseSpec& spec, const ShaderBinding& binding,
                             const std::string& message) {
  for (const auto& [name, where] : spec.reference_option_pos) {
    if (message.find("option '" + name + "'") != std::string::npos) return At(where, message);
  }
  return binding.path + ": " + message;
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

}  // namespace

Result<ResolvedUniforms> ResolveUniforms(const ShaderBinding& binding,
                                         const ShaderInterface& interface, const CaseSpec& spec,
                                         const ValueMap& quantities) {
  ResolvedUniforms out;
  // What the binding file gives, whether or not the program kept the uniform alive.
  for (const auto& [uniform, quantity] : binding.uniforms) {
    if (quantity == kInitializer) continue;
    const auto found = quantities.find(quantity);
    if (found == quantities.end()) {
      return Fail(At(binding.uniform_pos.at(uniform),
                     "uniform '" + uniform + "' is bound to '" + quantity + "', which case " +
                         spec.id + " does not define (its scene has no light?)"));
    }
    out.reference[uniform] = found->second;
  }
  for (const auto& [uniform, override_value] : spec.overrides) {
    out.reference[uniform] = override_value.value;
  }

  for (const UniformInfo& u : interface.uniforms) {
    if (!u.type) {
      return Fail(binding.path + ": shader uniform " + Describe(u) +
                  " has a type shadecheck cannot set");
    }
    const auto override_value = spec.overrides.find(u.name);
    const auto bound = binding.uniforms.find(u.name);
    Value value;
    if (override_value != spec.overrides.end()) {
      const auto coerced = Coerce(override_value->second.value, *u.type);
      if (!coerced) {
        return Fail(At(override_value->second.where,
                       "uniform " + Describe(u) + " cannot take a " +
                           std::string(TypeName(override_value->second.value.type))));
      }
      value = *coerced;
    } else if (bound != binding.uniforms.end() && bound->second != kInitializer) {
      value = out.reference.at(u.name);
      if (value.type != *u.type) {
        return Fail(At(binding.uniform_pos.at(u.name), "uniform " + Describe(u) + " is bound to '" +
                                                           bound->second + "', which is a " +
                                                           std::string(TypeName(value.type))));
      }
    } else if (u.initializer) {
      value = *u.initializer;
    } else {
      return Fail(binding.path + ": uniform " + Describe(u) +
                  " has no value: bind it in [uniforms], set it in the case's [uniforms], or "
                  "give it an initialiser in the shader");
    }
    value = value.RoundedToFloat();
    out.program[u.name] = value;
    out.reference[u.name] = value;
  }
  for (auto& [name, value] : out.reference) value = value.RoundedToFloat();
  return out;
}

std::filesystem::path FindSource(const Suite& suite, const std::string& file) {
  for (const std::filesystem::path& folder : suite.fallback_sources) {
    if (!HasSourceEntry(suite.shader_sources / file) && HasSourceEntry(folder / file)) {
      return folder / file;
    }
  }
  return suite.shader_sources / file;
}

bool HasSourceEntry(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::symlink_status(path, error).type() !=
         std::filesystem::file_type::not_found;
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

Runner::Runner(const Compiler& compiler, Renderer& renderer)
    : compiler_(compiler), renderer_(renderer) {}

Runner::~Runner() {
  for (const auto& [key, program] : programs_) {
    for (const auto& handle : program->handles) {
      if (handle) renderer_.UnloadProgram(*handle);
    }
  }
}

const Runner::Program& Runner::ProgramFor(const Suite& suite, const ShaderBinding& binding) {
  auto& slot = programs_[(suite.shader_sources / binding.name).string()];
  if (slot) return *slot;
  slot = std::make_unique<Program>();
  const auto vertex = ReadStage(FindSource(suite, binding.vertex_file).string());
  const auto fragment = ReadStage(FindSource(suite, binding.fragment_file).string());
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
  Reference setup;
  std::vector<std::string> effects;  // the case's effect names, for the report
  std::vector<Mesh> meshes;          // one per object, reserved up front
  std::vector<std::unique_ptr<reference::ShaderModel>> models;  // one per object
  std::vector<ValueMap> reference_uniforms;                     // one per object, for explain
  std::vector<DrawCall> draws;
  FrameSetup frame;
  Result<reference::ReferenceImage> expected = Fail("reference not computed");
  Result<std::vector<float>> actual = Fail("not rendered");
  std::optional<Result<std::vector<float>>> other;  // the second front end's image, if any
  // The images compared (CompareImages), on the reference's thread once both images exist.
  std::optional<CompareResult> comparison;
  std::optional<CompareResult> other_comparison;  // with `other`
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
  const bool compiled_before = programs_.contains((suite.shader_sources / binding.name).string());
  const auto compile_start = Clock::now();
  const Program& program = ProgramFor(suite, binding);
  if (!compiled_before) p.times.compile = Clock::now() - compile_start;
  for (const auto& handle : program.handles) {
    if (!handle) return fail(handle.error().message);
  }
  p.program = &program;
  const ShaderInterface& interface = program.compiled->interface;

  std::vector<AttributeBinding> attributes;
  for (const InputInfo& input : interface.inputs) {
    const auto attribute = binding.attributes.find(input.name);
    if (attribute == binding.attributes.end()) {
      return fail(binding.path + ": vertex input '" + input.name +
                  "' has no entry in [attributes]");
    }
    attributes.push_back({input.location, attribute->second});
  }

  const auto setup_start = Clock::now();
  p.setup = ReferenceSetup(spec);
  p.setup.state.bands = precision_.bands;
  const auto effects = CaseEffects(spec, binding);
  if (!effects) return fail(effects.error().message);
  for (const std::string_view effect : effects->Names()) p.effects.emplace_back(effect);
  const reference::EffectSet model_effects =
      *effects - reference::EffectSet{reference::Effect::kDepthTest};
  p.setup.state.depth_test = effects->Has(reference::Effect::kDepthTest);

  const Scene& scene = spec.scene;
  p.meshes.reserve(scene.objects.size());
  for (const Object& object : scene.objects) {
    const ValueMap quantities = ComputeQuantities(scene, object);
    auto uniforms = ResolveUniforms(binding, interface, spec, quantities);
    if (!uniforms) return fail(uniforms.error().message);
    // The reference may also read the scene itself (the defect options need it).
    for (const auto& [name, value] : quantities) {
      uniforms->reference["scene." + name] = value.RoundedToFloat();
    }
    auto model =
        reference::MakeModel(binding.model, uniforms->reference, p.setup.options, model_effects);
    if (!model) return fail(LocateModelError(spec, binding, model.error().message));
    p.models.push_back(std::move(*model));
    p.meshes.push_back(BuildMesh(object.quad));
    p.reference_uniforms.push_back(uniforms->reference);
    p.draws.push_back(DrawCall{&p.meshes.back(), std::move(uniforms->program), attributes});
  }

  p.frame.width = scene.width;
  p.frame.height = scene.height;
  p.frame.clear_color = scene.clear_color;
  p.frame.depth_test = p.setup.state.depth_test;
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
  reference::DrawState state = p.setup.state;
  if (ChecksCheaply() && p.actual) state.actual = &*p.actual;
  const Scene& scene = p.spec->scene;
  reference::ReferenceImage expected = reference::ClearedImage(
      scene.width, scene.height, scene.clear_color,
      p.setup.state.depth_test ? std::optional<double>(scene.clear_depth) : std::nullopt);
  p.expected = [&]() -> Result<reference::ReferenceImage> {
    for (std::size_t i = 0; i < p.models.size(); ++i) {
      if (auto drawn = reference::Draw(*p.models[i], p.meshes[i], expected, state); !drawn) {
        return Fail(p.spec->path + ": " + drawn.error().message);
      }
    }
    if (precision_.unorm8) QuantizeToUnorm8(expected);
    KeepProbes(expected, precision_.probes);
    return std::move(expected);
  }();
  p.times.reference += Clock::now() - start;
  CompareImages(p);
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
  result.effects = std::move(p.effects);
  result.comparison = std::move(p.comparison);
  result.depth_ties = expected.depth_ties;
  std::optional<VerdictDiff> disagreement;
  if (p.other) {
    VerdictDiff diff = CompareVerdicts(*result.comparison, *p.other_comparison, spec.scene.width);
    if (diff.pixels > 0) disagreement = std::move(diff);
  }
  bool passed = result.comparison->passed;
  if (passed) {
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

Result<PixelExplanation> Runner::Explain(const Suite& suite, const CaseSpec& spec, int x, int y) {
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
    for (std::size_t i = 0; i < p->models.size(); ++i) {
      auto trace = reference::TracePixel(*p->models[i], p->meshes[i], spec.scene.width,
                                         spec.scene.height, p->setup.state, x, y);
      if (trace && *trace) {
        explanation.object = static_cast<int>(i);
        explanation.trace = **trace;
        explanation.uniforms = p->reference_uniforms[i];
      }
    }
    Render(*p);
    if (p->expected && p->actual) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(spec.scene.width) + x;
      explanation.coverage = p->expected->coverage[i];
      explanation.expected = p->expected->rgba[i];
      if (!p->expected->bands.empty()) explanation.band = p->expected->bands[i];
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
  // generates its code then: tens of ms without a shader cache, several cases' references). It
  // bounds the images alive at once (a few MB each at 256 x 256).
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
