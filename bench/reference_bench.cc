// What the reference's interval band costs against its double value, and how tight the band is.
//
// Run from the project root after a Release build:
//   build/bench/reference_bench
// The defaults are --benchmark_min_time=0.05 --benchmark_repetitions=5 (times are medians of the
// 5 repetitions); --benchmark_* flags given on the command line override them. Everything runs
// single-threaded, on the main thread.
//
// Per model (spot, directional, phong, fog), on one 512 x 512 scene built here (a perspective
// camera on a rotated quad tessellated 64 x 64 with cap normals of amplitude 0.5, under a spot
// light that the directional and phong models see as a direction and a position):
//   BM_Reference_Double/MODEL    reference::Draw with DrawState::bands = false
//   BM_Reference_Interval/MODEL  reference::Draw with DrawState::bands = true (the double value
//                                plus the band: the interval cost comes on top of the double)
//   BM_Reference_Checked/MODEL   reference::Draw with bands and DrawState::actual, the path `run`
//                                takes (the cheap check clears most pixels without their band),
//                                against a stand-in GPU image: the double value as a float moved
//                                by -2 to +2 float ULPs per channel (a fixed pattern; the
//                                counter `cleared` is the share of pixels the check cleared)
//   BM_Reference_CheckedPerPixel/MODEL  the same with the model's fragment values (value and
//                                corners) one pixel at a time, as before reference/lanes.h: the
//                                old path against the new
// all over the whole image, with time per image pixel as the counter `time/px`; and the
// effect ladder BM_Reference_{Double,Interval}/effects/N_STEP, the same scene simulating more
// effects step by step (ambient, + diffuse, + specular, + attenuation, + spot cone; fog alone and
// without fog on the fog model). After the
// benchmarks a table gives the median times, their ratio, and the band width over the covered
// pixels' 4 channels (undefined pixels skipped): absolute, and in float ULPs of the double value;
// and, as "arith", the same ULP widths drawn with DrawQuery::exact_interpolation (the varyings
// without interpolation and position error: what the stages' arithmetic alone contributes).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <unistd.h>

#include <glm/glm.hpp>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/compile/compiler.h"
#include "core/mesh.h"
#include "core/result.h"
#include "harness/runner/case_reference.h"
#include "harness/scene/scene.h"
#include "reference/model.h"
#include "reference/rasterizer.h"

namespace shadecheck::bench {
namespace {

constexpr int kImageSize = 512;
constexpr double kImagePixels = static_cast<double>(kImageSize) * kImageSize;
constexpr std::string_view kModels[] = {"spot", "directional", "phong", "fog"};

/// The one scene every model draws.
Scene BenchScene() {
  Scene scene;
  scene.width = kImageSize;
  scene.height = kImageSize;
  scene.camera.projection = Projection::kPerspective;
  scene.camera.eye = {0.0, 0.8, 3.2};
  scene.camera.fov_y_degrees = 45.0;
  scene.camera.near = 1.0;
  scene.camera.far = 10.0;

  Object object;
  object.model.rotate_degrees = {-30.0, 20.0, 0.0};
  object.quad.size = {2.5, 2.5};
  object.quad.tessellation_x = 64;
  object.quad.tessellation_y = 64;
  object.quad.normal_field = NormalField::kCap;
  object.quad.amplitude = 0.5;
  object.quad.color_field = ColorField::kGradient;
  object.quad.color_a = {0.9, 0.4, 0.2, 1.0};
  object.quad.color_b = {0.2, 0.6, 0.9, 1.0};
  scene.objects.push_back(object);

  // A spot aimed at the quad's centre; its direction towards the light is the directional
  // model's light, its position the phong model's.
  Light light;
  light.kind = LightKind::kSpot;
  light.position = {-0.8, 1.2, 2.0};
  light.direction = glm::normalize(light.position);
  light.cone_direction = -glm::normalize(light.position);
  light.cutoff_degrees = 30.0;
  light.exponent = 4.0;
  light.attenuation = {0.6, 0.15, 0.05};
  scene.lights.push_back(light);
  scene.material.shininess = 32.0;
  scene.material.strength = 1.0;
  return scene;
}

/// One model's scene, mesh and reference model.
struct ModelSetup {
  std::string name;    // the benchmark's label: the model's name, or an effect step's
  std::string shader;  // the shader and its reference model
  Scene scene;
  Mesh mesh;
  std::unique_ptr<reference::ShaderModel> model;
};

/// The setup of shader `shader` (shaders/NAME.toml, its own GLSL compiled by `compiler` for its
/// interface and initialisers) drawing BenchScene() as `run` draws a case, simulating `effects`.
Result<ModelSetup> MakeSetup(const Compiler& compiler, std::string_view shader,
                             reference::EffectSet effects = reference::EffectSet::All(),
                             std::string_view label = {}) {
  ModelSetup setup;
  setup.name = std::string(label.empty() ? shader : label);
  setup.shader = std::string(shader);
  setup.scene = BenchScene();

  const std::filesystem::path shaders = std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders";
  auto binding = LoadBinding(shaders / (setup.shader + ".toml"));
  if (!binding) return std::unexpected(binding.error());
  const auto vertex = ReadStage((shaders / binding->vertex_file).string());
  if (!vertex) return std::unexpected(vertex.error());
  const auto fragment = ReadStage((shaders / binding->fragment_file).string());
  if (!fragment) return std::unexpected(fragment.error());
  const auto program = compiler.Compile(*vertex, *fragment);
  if (!program) return std::unexpected(program.error());

  CaseSpec spec;
  spec.id = "reference_bench/" + setup.name;
  spec.shader = setup.shader;
  spec.path = binding->path;
  spec.scene = setup.scene;
  auto built = BuildCaseReference(*binding, program->interface, spec,
                                  {.own_shader = nullptr, .effects = effects});
  if (!built) return std::unexpected(built.error());
  setup.model = std::move(built->models.front());
  setup.mesh = std::move(built->meshes.front());
  return setup;
}

reference::ReferenceImage ClearedFor(const Scene& scene) {
  return reference::ClearedImage(scene.width, scene.height, scene.clear_color);
}

reference::DrawState StateFor(const Scene& scene, bool bands) {
  return {.depth_test = false,
          .provoking_first = scene.provoking_vertex == ProvokingVertex::kFirst,
          .bands = bands};
}

/// `model` with its fragment stage evaluated one pixel at a time: ShaderModel's own
/// FragmentLanes, a loop over Fragment, instead of the composed model's lanes (what every pixel
/// cost before them; BM_Reference_CheckedPerPixel).
class OnePixelAtATime final : public reference::ShaderModel {
 public:
  explicit OnePixelAtATime(const reference::ShaderModel& model) : model_(model) {}
  std::string_view name() const override { return model_.name(); }
  const std::vector<reference::Interpolation>& varyings() const override {
    return model_.varyings();
  }
  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    return model_.Vertex(in, varyings_out);
  }
  glm::dvec4 Fragment(const double* varyings) const override { return model_.Fragment(varyings); }
  void VertexBand(const shadecheck::Vertex& in, reference::Interval* varyings_out) const override {
    model_.VertexBand(in, varyings_out);
  }
  reference::IntervalVec4 FragmentBand(const reference::Interval* varyings,
                                       reference::SelectLog* log) const override {
    return model_.FragmentBand(varyings, log);
  }

 private:
  const reference::ShaderModel& model_;
};

/// Draws `setup` (with `model` instead of its own, if given) with `draw` once per iteration into
/// `image`, which is kept across repetitions (drawn once before timing, so its pages and band
/// storage exist; a redraw overwrites the same pixels). False, the benchmark skipped with the
/// error, if the first draw fails.
bool TimeDraws(benchmark::State& state, const ModelSetup& setup, const reference::DrawState& draw,
               reference::ReferenceImage* image, const reference::ShaderModel* model = nullptr) {
  const reference::ShaderModel& drawn_model = model != nullptr ? *model : *setup.model;
  if (image->rgba.empty()) {
    *image = ClearedFor(setup.scene);
    if (auto drawn = reference::Draw(drawn_model, setup.mesh, *image, draw); !drawn) {
      state.SkipWithError(drawn.error().message.c_str());
      return false;
    }
  }
  for (auto _ : state) {
    auto drawn = reference::Draw(drawn_model, setup.mesh, *image, draw);
    benchmark::DoNotOptimize(drawn);
    benchmark::ClobberMemory();
  }
  return true;
}

/// One Draw of the whole image per iteration (TimeDraws).
void BM_Reference(benchmark::State& state, const ModelSetup* setup, bool bands,
                  reference::ReferenceImage* image) {
  const reference::DrawState draw = StateFor(setup->scene, bands);
  if (!TimeDraws(state, *setup, draw, image)) return;
  const double pixels = static_cast<double>(state.iterations()) * kImagePixels;
  state.counters["time/px"] =
      benchmark::Counter(pixels, static_cast<benchmark::Counter::Flags>(
                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert));
  state.SetItemsProcessed(static_cast<std::int64_t>(pixels));
}

/// The stand-in GPU image of BM_Reference_Checked: `setup` drawn in double, each channel of each
/// pixel as a float moved by ((pixel + 3 * channel) % 5) - 2 float ULPs (the clear colour too;
/// the check treats every pixel alike).
Result<std::vector<float>> StandInImage(const ModelSetup& setup) {
  reference::ReferenceImage image = ClearedFor(setup.scene);
  if (auto drawn = reference::Draw(*setup.model, setup.mesh, image, StateFor(setup.scene, false));
      !drawn) {
    return std::unexpected(drawn.error());
  }
  std::vector<float> out(image.rgba.size() * 4);
  for (std::size_t pixel = 0; pixel < image.rgba.size(); ++pixel) {
    for (std::size_t c = 0; c < 4; ++c) {
      float f = static_cast<float>(image.rgba[pixel][static_cast<glm::length_t>(c)]);
      const int steps = static_cast<int>((pixel + 3 * c) % 5) - 2;
      for (int i = 0; i < std::abs(steps); ++i) {
        f = std::nextafter(f, steps > 0 ? INFINITY : -INFINITY);
      }
      out[pixel * 4 + c] = f;
    }
  }
  return out;
}

/// BM_Reference with the cheap check: bands on, `actual` the stand-in GPU image; the counter
/// `cleared` is the share of shaded pixels the check cleared. With `per_pixel`, the fragment
/// values one pixel at a time (OnePixelAtATime).
void BM_Checked(benchmark::State& state, const ModelSetup* setup, const std::vector<float>* actual,
                reference::ReferenceImage* image, bool per_pixel) {
  reference::DrawState draw = StateFor(setup->scene, true);
  draw.actual = actual;
  const OnePixelAtATime one_at_a_time(*setup->model);
  if (!TimeDraws(state, *setup, draw, image, per_pixel ? &one_at_a_time : nullptr)) return;
  std::size_t cleared = 0;
  for (const reference::PixelBand& band : image->bands) cleared += band.cleared ? 1 : 0;
  const double pixels = static_cast<double>(state.iterations()) * kImagePixels;
  state.counters["time/px"] =
      benchmark::Counter(pixels, static_cast<benchmark::Counter::Flags>(
                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert));
  state.counters["cleared"] = static_cast<double>(cleared) / kImagePixels;
  state.SetItemsProcessed(static_cast<std::int64_t>(pixels));
}

/// The console output, plus each benchmark's median real time in ms: the "median" aggregate of
/// the repetitions, or (without aggregates) the median of the runs reported.
class MedianCollector : public benchmark::ConsoleReporter {
 public:
  /// Coloured on a terminal, plain into a pipe or file.
  MedianCollector() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const double ms =
          run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e3;
      const std::string& name = run.run_name.function_name;
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "median") medians_[name] = ms;
      } else {
        samples_[name].push_back(ms);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }

  /// The median time of `name` in ms and the number of runs it is the median of.
  std::optional<std::pair<double, std::size_t>> Median(const std::string& name) const {
    const auto samples = samples_.find(name);
    const std::size_t count = samples == samples_.end() ? 0 : samples->second.size();
    if (const auto found = medians_.find(name); found != medians_.end()) {
      return std::pair(found->second, count);
    }
    if (count == 0) return std::nullopt;
    std::vector<double> sorted = samples->second;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    return std::pair(median, count);
  }

 private:
  std::map<std::string, double> medians_;
  std::map<std::string, std::vector<double>> samples_;
};

/// The gap between floats at |value|: 2^(e - 23) for a normal float of exponent e, 2^-149 in
/// the denormal range.
double FloatUlpAt(double value) {
  const double magnitude = std::fabs(value);
  if (!(magnitude >= 0x1p-126)) return 0x1p-149;
  int exponent = 0;
  std::frexp(magnitude, &exponent);  // magnitude = m * 2^exponent, m in [0.5, 1)
  return std::ldexp(1.0, exponent - 24);
}

/// The `q` quantile of sorted `values` by nearest rank; NaN when empty.
double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

/// Band widths over the covered (not kUncertain) pixels' 4 channels, undefined pixels skipped.
struct BandStats {
  std::size_t covered = 0;    // kCovered pixels
  std::size_t undefined = 0;  // of them, undefined (skipped)
  std::size_t ambiguous = 0;  // of the rest, ambiguous
  std::size_t unbounded = 0;  // channels whose band is unbounded (counted as infinite width)
  double median = 0, p99 = 0, max = 0;   // absolute width
  double median_ulps = 0, p99_ulps = 0;  // width in float ULPs of the double value
};

/// With `exact_interpolation`, the bands of DrawQuery::exact_interpolation: the stages'
/// arithmetic alone, without the interpolation and position error of the varyings.
Result<BandStats> MeasureBands(const ModelSetup& setup, bool exact_interpolation = false) {
  reference::ReferenceImage image = ClearedFor(setup.scene);
  reference::DrawQuery query;
  query.exact_interpolation = exact_interpolation;
  if (auto drawn = reference::Draw(*setup.model, setup.mesh, image, StateFor(setup.scene, true),
                                   query);
      !drawn) {
    return std::unexpected(drawn.error());
  }
  BandStats stats;
  std::vector<double> widths, ulps;
  for (std::size_t pixel = 0; pixel < image.coverage.size(); ++pixel) {
    if (image.coverage[pixel] != reference::Coverage::kCovered) continue;
    ++stats.covered;
    const reference::PixelBand& band = image.bands[pixel];
    if (band.undefined) {
      ++stats.undefined;
      continue;
    }
    if (band.ambiguous) ++stats.ambiguous;
    for (std::size_t c = 0; c < 4; ++c) {
      const double width = static_cast<double>(band.hi[c]) - static_cast<double>(band.lo[c]);
      if (!std::isfinite(width)) ++stats.unbounded;
      widths.push_back(width);
      ulps.push_back(width / FloatUlpAt(image.rgba[pixel][static_cast<glm::length_t>(c)]));
    }
  }
  std::sort(widths.begin(), widths.end());
  std::sort(ulps.begin(), ulps.end());
  stats.median = Quantile(widths, 0.5);
  stats.p99 = Quantile(widths, 0.99);
  stats.max = Quantile(widths, 1.0);
  stats.median_ulps = Quantile(ulps, 0.5);
  stats.p99_ulps = Quantile(ulps, 0.99);
  return stats;
}

std::string DoubleName(std::string_view model) {
  return "BM_Reference_Double/" + std::string(model);
}
std::string IntervalName(std::string_view model) {
  return "BM_Reference_Interval/" + std::string(model);
}
std::string CheckedName(std::string_view model) {
  return "BM_Reference_Checked/" + std::string(model);
}
std::string PerPixelName(std::string_view model) {
  return "BM_Reference_CheckedPerPixel/" + std::string(model);
}

void PrintTable(std::span<const ModelSetup> setups, const MedianCollector& times) {
  std::size_t repetitions = 0;
  for (const ModelSetup& setup : setups) {
    for (const std::string& name : {DoubleName(setup.name), IntervalName(setup.name)}) {
      if (const auto median = times.Median(name))
        repetitions = std::max(repetitions, median->second);
    }
  }
  std::printf(
      "\nReference band cost and tightness: %dx%d image, perspective camera, 64x64 cap quad "
      "(amplitude 0.5)\n",
      kImageSize, kImageSize);
  std::printf("Machine: %u hardware threads; every measurement is single-threaded (main thread).\n",
              std::thread::hardware_concurrency());
  std::printf(
      "Times: wall clock per whole-image Draw, median of %zu repetitions; interval = "
      "Draw with bands (double value + band); checked = Draw with bands and the cheap check "
      "against a stand-in GPU image (BM_Reference_Checked); per-pixel = the same with the "
      "fragment values one pixel at a time (BM_Reference_CheckedPerPixel), lanes = per-pixel / "
      "checked.\n",
      repetitions);
  std::printf(
      "Band width: hi - lo over covered pixels' 4 channels, undefined pixels skipped; ULPs "
      "are float ULPs of the double value.\n");
  std::printf(
      "arith: the median and p99 in ULPs without the varyings' interpolation and position "
      "error (DrawQuery::exact_interpolation), the arithmetic's share alone.\n\n");
  std::printf("%-12s %10s %12s %7s %11s %12s %8s %12s %12s %10s %10s %10s %10s %8s %6s %6s %6s\n",
              "model", "double ms", "interval ms", "ratio", "checked ms", "per-pixel ms", "lanes",
              "band median", "band p99", "ulp median", "ulp p99", "arith med", "arith p99",
              "covered", "undef", "ambig", "unbnd");
  for (const ModelSetup& setup : setups) {
    const auto double_ms = times.Median(DoubleName(setup.name));
    const auto interval_ms = times.Median(IntervalName(setup.name));
    const auto stats = MeasureBands(setup);
    const auto arithmetic = MeasureBands(setup, /*exact_interpolation=*/true);
    if (!stats || !arithmetic) {
      std::printf("%-12s error: %s\n", setup.name.c_str(),
                  (stats ? arithmetic : stats).error().message.c_str());
      continue;
    }
    const auto checked_ms = times.Median(CheckedName(setup.name));
    const auto per_pixel_ms = times.Median(PerPixelName(setup.name));
    char double_text[32] = "-", interval_text[32] = "-", ratio_text[32] = "-";
    char checked_text[32] = "-", per_pixel_text[32] = "-", lanes_text[32] = "-";
    if (checked_ms) std::snprintf(checked_text, sizeof checked_text, "%.2f", checked_ms->first);
    if (per_pixel_ms) {
      std::snprintf(per_pixel_text, sizeof per_pixel_text, "%.2f", per_pixel_ms->first);
    }
    if (checked_ms && per_pixel_ms) {
      std::snprintf(lanes_text, sizeof lanes_text, "%.2fx",
                    per_pixel_ms->first / checked_ms->first);
    }
    if (double_ms) std::snprintf(double_text, sizeof double_text, "%.2f", double_ms->first);
    if (interval_ms) std::snprintf(interval_text, sizeof interval_text, "%.2f", interval_ms->first);
    if (double_ms && interval_ms) {
      std::snprintf(ratio_text, sizeof ratio_text, "%.1f", interval_ms->first / double_ms->first);
    }
    std::printf(
        "%-12s %10s %12s %7s %11s %12s %8s %12.3g %12.3g %10.3g %10.3g %10.3g %10.3g %8zu %6zu "
        "%6zu %6zu\n",
        setup.name.c_str(), double_text, interval_text, ratio_text, checked_text, per_pixel_text,
        lanes_text, stats->median, stats->p99, stats->median_ulps, stats->p99_ulps,
        arithmetic->median_ulps, arithmetic->p99_ulps, stats->covered, stats->undefined,
        stats->ambiguous, stats->unbounded);
  }
  std::printf(
      "\n(covered: pixels of %d fully covered; undef: undefined pixels skipped; ambig: "
      "pixels with an undecided branch; unbnd: channels with an unbounded band)\n",
      kImageSize * kImageSize);
}

/// The effect ladder: the reference's cost as a scene declares more effects. Ambient to
/// attenuation on the point model, the spot cone on the spot model (which has everything), fog on
/// the fog model (its own formula, on the colour alone).
struct EffectStep {
  std::string_view label;
  std::string_view model;
  reference::EffectSet effects;
};

std::vector<EffectStep> EffectSteps() {
  using enum reference::Effect;
  const reference::EffectSet base{kAmbient, kSaturation, kSmooth};
  return {
      {"effects/1_ambient", "point", base},
      {"effects/2_+diffuse", "point", base | reference::EffectSet{kDiffuse}},
      {"effects/3_+specular", "point", base | reference::EffectSet{kDiffuse, kSpecular}},
      {"effects/4_+attenuation", "point",
       base | reference::EffectSet{kDiffuse, kSpecular, kAttenuation}},
      {"effects/5_+spot_cone", "spot",
       base | reference::EffectSet{kDiffuse, kSpecular, kAttenuation, kSpotCone}},
      {"effects/6_fog_only", "fog", reference::EffectSet{kFog, kSmooth}},
      {"effects/6_no_fog", "fog", reference::EffectSet{kSmooth}},
  };
}

void PrintEffectTable(const MedianCollector& times) {
  std::printf(
      "\nReference cost per effect (same scene and image; time per image pixel, median):\n");
  std::printf("%-24s %-6s %-72s %12s %14s\n", "step", "model", "effects simulated", "double ns/px",
              "interval ns/px");
  for (const EffectStep& step : EffectSteps()) {
    const auto double_ms = times.Median(DoubleName(step.label));
    const auto interval_ms = times.Median(IntervalName(step.label));
    auto per_pixel = [](const std::optional<std::pair<double, std::size_t>>& ms) {
      return ms ? ms->first * 1e6 / kImagePixels : std::numeric_limits<double>::quiet_NaN();
    };
    std::printf("%-24s %-6s %-72s %12.1f %14.1f\n", std::string(step.label).c_str(),
                std::string(step.model).c_str(), step.effects.Describe().c_str(),
                per_pixel(double_ms), per_pixel(interval_ms));
  }
}

}  // namespace
}  // namespace shadecheck::bench

int main(int argc, char** argv) {
  using namespace shadecheck::bench;
  // The defaults go ahead of the command line's flags, which override them.
  std::string min_time = "--benchmark_min_time=0.05";
  std::string repetitions = "--benchmark_repetitions=5";
  std::vector<char*> args = {argv[0], min_time.data(), repetitions.data()};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;

  const shadecheck::Compiler compiler;
  std::vector<ModelSetup> setups;
  for (std::string_view name : kModels) {
    auto setup = MakeSetup(compiler, name);
    if (!setup) {
      std::fprintf(stderr, "reference_bench: %s\n", setup.error().message.c_str());
      return 1;
    }
    setups.push_back(std::move(*setup));
  }
  const std::size_t model_count = setups.size();
  for (const EffectStep& step : EffectSteps()) {
    auto setup = MakeSetup(compiler, step.model, step.effects, step.label);
    if (!setup) {
      std::fprintf(stderr, "reference_bench: %s\n", setup.error().message.c_str());
      return 1;
    }
    setups.push_back(std::move(*setup));
  }
  // The stand-in GPU images of the models (not of the effect steps).
  std::vector<std::vector<float>> actual;
  for (std::size_t i = 0; i < model_count; ++i) {
    auto image = StandInImage(setups[i]);
    if (!image) {
      std::fprintf(stderr, "reference_bench: %s\n", image.error().message.c_str());
      return 1;
    }
    actual.push_back(std::move(*image));
  }
  // One image per benchmark, kept across its repetitions.
  std::vector<shadecheck::reference::ReferenceImage> images(2 * setups.size() + 2 * model_count);
  for (std::size_t i = 0; i < setups.size(); ++i) {
    benchmark::RegisterBenchmark(DoubleName(setups[i].name).c_str(), BM_Reference, &setups[i],
                                 false, &images[2 * i])
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(IntervalName(setups[i].name).c_str(), BM_Reference, &setups[i],
                                 true, &images[2 * i + 1])
        ->Unit(benchmark::kMillisecond);
    if (i < model_count) {
      benchmark::RegisterBenchmark(CheckedName(setups[i].name).c_str(), BM_Checked, &setups[i],
                                   &actual[i], &images[2 * setups.size() + i], false)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(PerPixelName(setups[i].name).c_str(), BM_Checked, &setups[i],
                                   &actual[i], &images[2 * setups.size() + model_count + i], true)
          ->Unit(benchmark::kMillisecond);
    }
  }

  MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  images.clear();
  PrintTable(std::span<const ModelSetup>(setups).first(model_count), reporter);
  PrintEffectTable(reporter);
  benchmark::Shutdown();
  return 0;
}
