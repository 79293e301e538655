#include "harness/tradeoff/sweep.h"

#include <algorithm>
#include <ctime>
#include <map>

#include "harness/scene/mesh_builder.h"
#include "harness/scene/quantities.h"
#include "reference/effects.h"
#include "reference/rasterizer.h"

namespace shadecheck::tradeoff {
namespace {

// The cap's surface colour: unsaturated, so the point formula's clamp at 1 is reached only in
// the highlight.
constexpr glm::dvec4 kSurfaceColor{0.8, 0.6, 0.4, 1.0};
// A light about one unit above the cap's upper right quarter: near enough that its direction
// and distance change across the quad.
constexpr glm::dvec3 kLightPosition{0.5, 0.5, 1.0};
// Quadratic fall-off, mild, so that attenuation varies across the quad without darkening it.
constexpr glm::dvec3 kAttenuation{1.0, 0.0, 0.2};
// The full sweep: tessellations 1 ... kMaxTessellation, sizes kMinSize ... kMaxSize (powers of 2).
constexpr int kMaxTessellation = 256;
constexpr int kMinSize = 128;
constexpr int kMaxSize = 1024;

// The CPU time of the whole process (every llvmpipe thread), in seconds. Unlike the wall clock it
// does not count the time the process waits for a core while other jobs run, so a loaded machine
// does not reorder the points (docs/tradeoff.md says by how much the wall clock would).
double CpuSeconds() {
  timespec now{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// Whether the formula lights with the SuperBible's albedos (no light colour): the ideal is then
/// lit by its uniforms, not by the scene's light.
bool LitByAlbedos(const reference::Composition& c) { return c.lit() && c.light.color.empty(); }

/// Whether the formula writes the colour attribute unlit, flat: the ideal's colours are then
/// shaded into the mesh's vertices.
bool FlatColour(const reference::Composition& c) {
  return !c.lit() && c.ambient.source == reference::AmbientSource::kNone &&
         c.interpolation == reference::Interpolation::kFlat;
}

Result<glm::dvec3> Vec3Of(const ValueMap& values, const std::string& name) {
  const auto found = values.find(name);
  if (found == values.end()) return Fail("tradeoff: no value for '" + name + "'");
  return found->second.AsVec3();
}

Result<double> FloatOf(const ValueMap& values, const std::string& name) {
  const auto found = values.find(name);
  if (found == values.end()) return Fail("tradeoff: no value for '" + name + "'");
  return found->second.v[0];
}

Result<Lighting> SuperBibleFrom(const ValueMap& uniforms, bool with_ambient) {
  SuperBibleLighting l;
  auto light = Vec3Of(uniforms, "light_pos");
  auto diffuse = Vec3Of(uniforms, "diffuse_albedo");
  auto specular = Vec3Of(uniforms, "specular_albedo");
  auto power = FloatOf(uniforms, "specular_power");
  if (!light) return std::unexpected(light.error());
  if (!diffuse) return std::unexpected(diffuse.error());
  if (!specular) return std::unexpected(specular.error());
  if (!power) return std::unexpected(power.error());
  l.light_position = *light;
  l.diffuse_albedo = *diffuse;
  l.specular_albedo = *specular;
  l.specular_power = *power;
  if (with_ambient) {
    auto ambient = Vec3Of(uniforms, "ambient");
    if (!ambient) return std::unexpected(ambient.error());
    l.ambient = *ambient;
  }
  return l;
}

// The point formula with the scene's quantities as the GPU receives them (rounded to float).
Lighting PointFrom(const ValueMap& quantities, const glm::dvec4& color) {
  const auto get = [&quantities](const char* name) { return quantities.at(name).RoundedToFloat(); };
  PointLighting l;
  l.ambient = get("ambient.rgb").AsVec3();
  l.light_color = get("light.color").AsVec3();
  l.light_position = get("light.position_eye").AsVec3();
  l.eye_direction = get("eye_direction").AsVec3();
  l.shininess = get("material.shininess").v[0];
  l.strength = get("material.strength").v[0];
  l.attenuation = {get("light.constant_attenuation").v[0], get("light.linear_attenuation").v[0],
                   get("light.quadratic_attenuation").v[0]};
  l.color = glm::dvec4(glm::vec4(color));
  return l;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

Scene TradeoffScene(int size, int tessellation) {
  Scene scene;
  scene.width = size;
  scene.height = size;
  Object object;
  object.quad.tessellation_x = tessellation;
  object.quad.tessellation_y = tessellation;
  object.quad.normal_field = NormalField::kCap;
  object.quad.amplitude = kCapAmplitude;
  object.quad.curved = true;
  object.quad.color_a = kSurfaceColor;
  object.quad.color_b = kSurfaceColor;
  scene.objects.push_back(object);
  Light light;
  light.kind = LightKind::kPoint;
  light.position = kLightPosition;
  light.attenuation = kAttenuation;
  scene.lights.push_back(light);
  return scene;
}

CaseSpec TradeoffCase(const ShaderBinding& binding, int size, int tessellation) {
  CaseSpec spec;
  spec.id = "tradeoff/" + binding.name;
  spec.shader = binding.name;
  spec.path = binding.path;
  spec.scene = TradeoffScene(size, tessellation);
  return spec;
}

Result<ModelDraw> PrepareDraw(const ShaderBinding& binding, const ShaderInterface& interface,
                              int size, int tessellation) {
  if (std::find(kShadingModels.begin(), kShadingModels.end(), binding.name) ==
      kShadingModels.end()) {
    return Fail("tradeoff: shader '" + binding.name + "' is not a shading model it compares");
  }
  if (!binding.model) return Fail("tradeoff: shader '" + binding.name + "' has no formula");
  ModelDraw draw;
  draw.spec = TradeoffCase(binding, size, tessellation);
  // Every term of each formula: the shading models are compared whole.
  auto built = BuildCaseReference(binding, interface, draw.spec,
                                  {.own_shader = nullptr, .effects = reference::EffectSet::All()});
  if (!built) return std::unexpected(built.error());
  draw.reference = std::move(*built);
  auto attributes = BindAttributes(binding, interface);
  if (!attributes) return std::unexpected(attributes.error());
  draw.attributes = std::move(*attributes);
  const Object& object = draw.spec.scene.objects.front();
  const ValueMap quantities = ComputeQuantities(draw.spec.scene, object);
  const reference::Composition& formula = *binding.model;
  if (LitByAlbedos(formula)) {
    auto lighting = SuperBibleFrom(draw.reference.reference_uniforms.front(),
                                   formula.ambient.source != reference::AmbientSource::kNone);
    if (!lighting) return std::unexpected(lighting.error());
    draw.lighting = *lighting;
  } else {
    draw.lighting = PointFrom(quantities, object.quad.color_a);
  }
  if (FlatColour(formula)) {
    const glm::dmat4 model_view = quantities.at("model_view").AsMat4();
    for (Vertex& vertex : draw.reference.meshes.front().vertices) {
      const SurfacePoint p =
          CapSurfacePoint(object.quad, model_view, vertex.position.x, vertex.position.y);
      vertex.color = glm::vec4(Shade(draw.lighting, p.position, p.normal));
    }
  }
  return draw;
}

Result<ErrorStats> ReferenceError(const ModelDraw& draw, const IdealImage& ideal) {
  CaseDrawOptions value_alone;
  value_alone.bands = false;
  auto image = DrawCaseReference(draw.reference, draw.spec, value_alone);
  if (!image) return std::unexpected(image.error());
  return ErrorAgainstIdeal(ideal, std::span<const glm::dvec4>(image->rgba));
}

std::vector<SweepPoint> DefaultSweepPoints(bool quick) {
  if (quick) return {{128, 1}, {128, 4}, {128, 16}};
  std::vector<SweepPoint> points;
  for (int size = kMinSize; size <= kMaxSize; size *= 2) {
    for (int n = 1; n <= kMaxTessellation; n *= 2) points.push_back({size, n});
  }
  return points;
}

Result<SweepResult> RunSweep(const Suite& suite, const SweepOptions& options,
                             const Compiler& compiler, Renderer& renderer,
                             const std::function<void(const SweepRow&)>& on_row) {
  // Every shading model compiled and loaded once, for all rounds.
  struct Program {
    const ShaderBinding* binding = nullptr;
    CompiledProgram compiled;
  };
  std::vector<Program> programs;
  std::vector<ProgramHandle> handles;
  const auto unload = [&renderer, &handles] {
    for (const ProgramHandle handle : handles) renderer.UnloadProgram(handle);
  };
  for (const std::string& shader : options.shaders) {  // nothing is loaded yet
    const auto binding = suite.bindings.find(shader);
    if (binding == suite.bindings.end()) {
      return Fail("tradeoff: unknown shader '" + shader + "'");
    }
    const auto vertex =
        ReadStage(FindSource(suite, binding->second, binding->second.vertex_file).string());
    if (!vertex) return std::unexpected(vertex.error());
    const auto fragment =
        ReadStage(FindSource(suite, binding->second, binding->second.fragment_file).string());
    if (!fragment) return std::unexpected(fragment.error());
    auto compiled = compiler.Compile(*vertex, *fragment);
    if (!compiled) return std::unexpected(compiled.error());
    programs.push_back({&binding->second, std::move(*compiled)});
  }
  for (const Program& program : programs) {
    const auto handle = renderer.LoadProgram(program.compiled);
    if (!handle) {
      unload();
      return std::unexpected(handle.error());
    }
    handles.push_back(*handle);
  }

  const std::size_t points = options.points.size();
  const int rounds = std::max(1, options.rounds);
  const int repetitions = std::max(1, options.repetitions);
  const auto render = [&renderer, &handles](std::size_t s, const ModelDraw& draw, int size) {
    FrameSetup frame;
    frame.width = size;
    frame.height = size;
    frame.clear_color = draw.spec.scene.clear_color;
    return renderer.Render(handles[s], frame, DrawCallsOf(draw.reference, draw.attributes));
  };

  // 1. The errors: every point drawn once and compared with the ideal of its size.
  SweepResult result;
  std::vector<int> sizes;  // in order of first use
  for (std::size_t s = 0; s < programs.size(); ++s) {
    const ShaderBinding& binding = *programs[s].binding;
    std::map<int, IdealImage> ideals;  // by size: the lighting does not depend on tessellation
    for (const SweepPoint& point : options.points) {
      const auto draw =
          PrepareDraw(binding, programs[s].compiled.interface, point.size, point.tessellation);
      if (!draw) {
        unload();
        return std::unexpected(draw.error());
      }
      if (!ideals.contains(point.size)) {
        auto ideal = RenderIdeal(draw->spec.scene, draw->lighting);
        if (!ideal) {
          unload();
          return std::unexpected(ideal.error());
        }
        ideals.emplace(point.size, std::move(*ideal));
      }
      if (std::find(sizes.begin(), sizes.end(), point.size) == sizes.end()) {
        sizes.push_back(point.size);
      }
      const auto image = render(s, *draw, point.size);
      if (!image) {
        unload();
        return std::unexpected(image.error());
      }
      SweepRow row;
      row.shader = binding.name;
      row.size = point.size;
      row.tessellation = point.tessellation;
      row.triangles = static_cast<std::int64_t>(draw->reference.meshes.front().indices.size() / 3);
      row.error = ErrorAgainstIdeal(ideals.at(point.size), std::span<const float>(*image));
      result.rows.push_back(row);
    }
  }

  // 2. The render times: rounds over the whole grid, with no ray-casting between the renders
  // (it would leave the caches cold for the point after it).
  std::vector<std::vector<double>> seconds(result.rows.size());
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t s = 0; s < programs.size(); ++s) {
      for (std::size_t p = 0; p < points; ++p) {
        const SweepPoint& point = options.points[p];
        const auto draw = PrepareDraw(*programs[s].binding, programs[s].compiled.interface,
                                      point.size, point.tessellation);
        if (!draw) {
          unload();
          return std::unexpected(draw.error());
        }
        for (int w = 0; w < kWarmUpRenders; ++w) {
          if (auto warm = render(s, *draw, point.size); !warm) {
            unload();
            return std::unexpected(warm.error());
          }
        }
        for (int r = 0; r < repetitions; ++r) {
          const double start = CpuSeconds();
          const auto again = render(s, *draw, point.size);
          seconds[s * points + p].push_back(CpuSeconds() - start);
          if (!again) {
            unload();
            return std::unexpected(again.error());
          }
        }
        if (round == rounds - 1) {
          SweepRow& row = result.rows[s * points + p];
          row.render_seconds = Median(seconds[s * points + p]);
          if (on_row) on_row(row);
        }
      }
    }
  }
  unload();

  // 3. The ideals' times: as many rounds, each ray-casting every model's ideal at every size.
  std::vector<std::string> formulas;                                         // by first use
  std::map<std::pair<std::string, int>, std::vector<double>> ideal_seconds;  // (formula, size)
  for (int round = 0; round < rounds; ++round) {
    for (const Program& program : programs) {
      for (const int size : sizes) {
        const auto draw = PrepareDraw(*program.binding, program.compiled.interface, size, 1);
        if (!draw) return std::unexpected(draw.error());
        const double start = CpuSeconds();
        const auto ideal = RenderIdeal(draw->spec.scene, draw->lighting);
        const double elapsed = CpuSeconds() - start;
        if (!ideal) return std::unexpected(ideal.error());
        const std::string formula(FormulaName(draw->lighting));
        if (std::find(formulas.begin(), formulas.end(), formula) == formulas.end()) {
          formulas.push_back(formula);
        }
        ideal_seconds[{formula, size}].push_back(elapsed);
      }
    }
  }
  for (const std::string& formula : formulas) {
    for (const auto& [key, samples] : ideal_seconds) {
      if (key.first == formula) result.ideals.push_back({formula, key.second, Median(samples)});
    }
  }
  return result;
}

}  // namespace shadecheck::tradeoff
