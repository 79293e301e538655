#include "harness/runner/runner.h"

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
  CaseResult result;
  result.id = spec.id;
  result.shader = spec.shader;
  result.path = spec.path;
  result.description = spec.description;
  result.status = CaseStatus::kError;
  result.message = std::move(message);
  return result;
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
    if (!std::filesystem::exists(suite.shader_sources / file) &&
        std::filesystem::exists(folder / file)) {
      return folder / file;
    }
  }
  return suite.shader_sources / file;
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

CaseResult Runner::RunCase(const Suite& suite, const CaseSpec& spec, PixelExplanation* explain) {
  const auto binding_it = suite.bindings.find(spec.shader);
  if (binding_it == suite.bindings.end()) {
    return ErrorResult(spec, spec.path + ": unknown shader '" + spec.shader + "'");
  }
  const ShaderBinding& binding = binding_it->second;
  const Program& program = ProgramFor(suite, binding);
  for (const auto& handle : program.handles) {
    if (!handle) return ErrorResult(spec, handle.error().message);
  }
  const ShaderInterface& interface = program.compiled->interface;

  std::vector<AttributeBinding> attributes;
  for (const InputInfo& input : interface.inputs) {
    const auto attribute = binding.attributes.find(input.name);
    if (attribute == binding.attributes.end()) {
      return ErrorResult(
          spec, binding.path + ": vertex input '" + input.name + "' has no entry in [attributes]");
    }
    attributes.push_back({input.location, attribute->second});
  }

  Reference setup = ReferenceSetup(spec);
  setup.state.bands = precision_.bands;
  const auto effects = CaseEffects(spec, binding);
  if (!effects) return ErrorResult(spec, effects.error().message);
  const reference::EffectSet model_effects =
      *effects - reference::EffectSet{reference::Effect::kDepthTest};
  const bool depth_test = effects->Has(reference::Effect::kDepthTest);

  const Scene& scene = spec.scene;
  std::vector<Mesh> meshes;
  meshes.reserve(scene.objects.size());
  std::vector<DrawCall> draws;
  reference::ReferenceImage expected =
      reference::ClearedImage(scene.width, scene.height, scene.clear_color,
                              depth_test ? std::optional<double>(scene.clear_depth) : std::nullopt);
  for (const Object& object : scene.objects) {
    const ValueMap quantities = ComputeQuantities(scene, object);
    auto uniforms = ResolveUniforms(binding, interface, spec, quantities);
    if (!uniforms) return ErrorResult(spec, uniforms.error().message);
    // The reference may also read the scene itself (the defect options need it).
    for (const auto& [name, value] : quantities) {
      uniforms->reference["scene." + name] = value.RoundedToFloat();
    }
    auto model =
        reference::MakeModel(binding.model, uniforms->reference, setup.options, model_effects);
    if (!model) return ErrorResult(spec, LocateModelError(spec, binding, model.error().message));
    meshes.push_back(BuildMesh(object.quad));
    if (auto drawn = reference::Draw(**model, meshes.back(), expected, setup.state); !drawn) {
      return ErrorResult(spec, spec.path + ": " + drawn.error().message);
    }
    if (explain != nullptr) {
      auto trace = reference::TracePixel(**model, meshes.back(), scene.width, scene.height,
                                         setup.state, explain->x, explain->y);
      if (trace && *trace) {
        explain->object = static_cast<int>(meshes.size()) - 1;
        explain->trace = **trace;
        explain->uniforms = uniforms->reference;
      }
    }
    draws.push_back(DrawCall{&meshes.back(), std::move(uniforms->program), attributes});
  }

  FrameSetup frame;
  frame.width = scene.width;
  frame.height = scene.height;
  frame.clear_color = scene.clear_color;
  frame.depth_test = depth_test;
  frame.clear_depth = scene.clear_depth;
  frame.provoking_first = scene.provoking_vertex == ProvokingVertex::kFirst;
  frame.unorm8 = precision_.unorm8;
  CompareConfig compare_config = compare_config_;
  if (precision_.unorm8) {
    QuantizeToUnorm8(expected);
    compare_config.abs_tolerance += 1.0 / kUnorm8Max;  // without bands: either rounding
  }
  KeepProbes(expected, precision_.probes);
  auto actual = renderer_.Render(*program.handles.front(), frame, draws);
  if (!actual) return ErrorResult(spec, actual.error().message);

  if (explain != nullptr) {
    const std::size_t i =
        static_cast<std::size_t>(explain->y) * static_cast<std::size_t>(scene.width) + explain->x;
    explain->coverage = expected.coverage[i];
    explain->expected = expected.rgba[i];
    if (!expected.bands.empty()) explain->band = expected.bands[i];
    for (std::size_t c = 0; c < 4; ++c) explain->actual[c] = (*actual)[i * 4 + c];
  }

  CaseResult result;
  result.id = spec.id;
  result.shader = spec.shader;
  result.path = spec.path;
  result.description = spec.description;
  for (const std::string_view effect : effects->Names()) result.effects.emplace_back(effect);
  result.comparison = Compare(expected, *actual, compare_config);
  result.depth_ties = expected.depth_ties;
  std::optional<VerdictDiff> disagreement;
  if (program.handles.size() > 1) {
    auto other = renderer_.Render(*program.handles[1], frame, draws);
    if (!other) return ErrorResult(spec, other.error().message);
    VerdictDiff diff = CompareVerdicts(*result.comparison,
                                       Compare(expected, *other, compare_config_), scene.width);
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
  if (result.status != CaseStatus::kPass || keep_images_) {
    result.width = scene.width;
    result.height = scene.height;
    result.expected = ToFloats(expected.rgba);
    result.actual = std::move(*actual);
  }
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
  explanation.result = RunCase(suite, spec, &explanation);
  if (explanation.result.status == CaseStatus::kError) {
    return Fail(explanation.result.message);
  }
  return explanation;
}

RunResult Runner::Run(const Suite& suite, const std::function<void(const CaseResult&)>& on_case) {
  RunResult run;
  run.environment = Environment{renderer_.name(),           FrontendsName(frontends_),
                                renderer_.gl_renderer(),    renderer_.gl_version(),
                                Compiler::GlslangVersion(), Compiler::SpirvToolsVersion()};
  for (const CaseSpec& spec : suite.cases) {
    run.cases.push_back(RunCase(suite, spec));
    if (on_case) on_case(run.cases.back());
  }
  return run;
}

}  // namespace shadecheck
