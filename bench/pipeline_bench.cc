// Per-pixel cost of each stage on the tradeoff scene (harness/tradeoff/sweep.h): the GPU render,
// the reference (double value, and with its interval band), the ideal and the comparison.
//
// Run from the project root after a build:
//   build/bench/pipeline_bench
// The defaults are --benchmark_min_time=0.05 --benchmark_repetitions=5 and LP_NUM_THREADS=1
// (an LP_NUM_THREADS already set wins); --benchmark_* flags override them. One scene: the point
// shader's draw of a curved cap tessellated 16 x 16, in a 256 x 256 image:
//   BM_Render             Renderer::Render through OSMesa (upload, draw, read back)
//   BM_Reference/double   reference::Draw, CaseDrawOptions::bands = false
//   BM_Reference/interval reference::Draw with the bands
//   BM_Ideal              tradeoff::RenderIdeal (a ray cast per pixel)
//   BM_Compare            Compare of the GPU's image against the banded reference
// each with wall-clock time per image pixel as the counter `time/px` (real time: llvmpipe
// rasterises on its own thread); ratios between them are what to read.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/compare/comparator.h"
#include "harness/compile/compiler.h"
#include "harness/render/renderer.h"
#include "harness/runner/case_reference.h"
#include "harness/tradeoff/ideal_reference.h"
#include "harness/tradeoff/sweep.h"
#include "reference/rasterizer.h"

namespace shadecheck::bench {
namespace {

constexpr int kImageSize = 256;
constexpr int kTessellation = 16;
constexpr double kImagePixels = static_cast<double>(kImageSize) * kImageSize;

/// Everything the benchmarks share, built once in main().
struct Setup {
  std::unique_ptr<Renderer> renderer;
  CompiledProgram program;
  ProgramHandle handle = 0;
  ShaderBinding binding;
  tradeoff::ModelDraw draw;          // the GPU's draw and the reference's model
  reference::ReferenceImage banded;  // the reference with bands, for BM_Compare
  std::vector<float> actual;         // the GPU's image, for BM_Compare
};

Setup* the_setup = nullptr;

void PerPixel(benchmark::State& state) {
  const double pixels = static_cast<double>(state.iterations()) * kImagePixels;
  state.counters["time/px"] =
      benchmark::Counter(pixels, static_cast<benchmark::Counter::Flags>(
                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert));
}

FrameSetup Frame() {
  FrameSetup frame;
  frame.width = kImageSize;
  frame.height = kImageSize;
  return frame;
}

void BM_Render(benchmark::State& state) {
  Setup& s = *the_setup;
  const std::vector<DrawCall> calls = DrawCallsOf(s.draw.reference, s.draw.attributes);
  for (auto _ : state) {
    auto pixels = s.renderer->Render(s.handle, Frame(), calls);
    if (!pixels) state.SkipWithError(pixels.error().message.c_str());
    benchmark::DoNotOptimize(pixels);
  }
  PerPixel(state);
}

void BM_Reference(benchmark::State& state, bool bands) {
  Setup& s = *the_setup;
  CaseDrawOptions options;
  options.bands = bands;
  for (auto _ : state) {
    auto drawn = DrawCaseReference(s.draw.reference, s.draw.spec, options);
    benchmark::DoNotOptimize(drawn);
    benchmark::ClobberMemory();
  }
  PerPixel(state);
}

void BM_Ideal(benchmark::State& state) {
  Setup& s = *the_setup;
  for (auto _ : state) {
    auto ideal = tradeoff::RenderIdeal(s.draw.spec.scene, s.draw.lighting);
    benchmark::DoNotOptimize(ideal);
  }
  PerPixel(state);
}

void BM_Compare(benchmark::State& state) {
  Setup& s = *the_setup;
  for (auto _ : state) {
    auto result = Compare(s.banded, s.actual);
    benchmark::DoNotOptimize(result);
  }
  PerPixel(state);
}

std::optional<std::string> Prepare(Setup& s) {
  const std::filesystem::path shaders = std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders";
  auto binding = LoadBinding(shaders / "point.toml");
  if (!binding) return binding.error().message;
  s.binding = *binding;
  const auto vertex = ReadStage((shaders / s.binding.vertex_file).string());
  const auto fragment = ReadStage((shaders / s.binding.fragment_file).string());
  if (!vertex) return vertex.error().message;
  if (!fragment) return fragment.error().message;
  static const Compiler compiler;
  auto program = compiler.Compile(*vertex, *fragment);
  if (!program) return program.error().message;
  s.program = std::move(*program);
  auto renderer = CreateOsMesaRenderer();
  if (!renderer) return renderer.error().message;
  s.renderer = std::move(*renderer);
  auto handle = s.renderer->LoadProgram(s.program);
  if (!handle) return handle.error().message;
  s.handle = *handle;
  auto draw = tradeoff::PrepareDraw(s.binding, s.program.interface, kImageSize, kTessellation);
  if (!draw) return draw.error().message;
  s.draw = std::move(*draw);
  auto banded = DrawCaseReference(s.draw.reference, s.draw.spec);
  if (!banded) return banded.error().message;
  s.banded = std::move(*banded);
  const std::vector<DrawCall> calls = DrawCallsOf(s.draw.reference, s.draw.attributes);
  auto actual = s.renderer->Render(s.handle, Frame(), calls);
  if (!actual) return actual.error().message;
  s.actual = std::move(*actual);
  return std::nullopt;
}

}  // namespace
}  // namespace shadecheck::bench

int main(int argc, char** argv) {
  using namespace shadecheck::bench;
  setenv("LP_NUM_THREADS", "1", 0);  // before the context exists; a value already set wins
  std::string min_time = "--benchmark_min_time=0.05";
  std::string repetitions = "--benchmark_repetitions=5";
  std::vector<char*> args = {argv[0], min_time.data(), repetitions.data()};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  Setup setup;
  if (const auto error = Prepare(setup)) {
    std::fprintf(stderr, "pipeline_bench: %s\n", error->c_str());
    return 1;
  }
  the_setup = &setup;
  std::printf("LP_NUM_THREADS=%s; point shader, %d x %d image, %d x %d cells\n",
              std::getenv("LP_NUM_THREADS"), kImageSize, kImageSize, kTessellation, kTessellation);
  benchmark::RegisterBenchmark("BM_Render", BM_Render)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_Reference/double", BM_Reference, false)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_Reference/interval", BM_Reference, true)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_Ideal", BM_Ideal)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_Compare", BM_Compare)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  the_setup = nullptr;
  return 0;
}
