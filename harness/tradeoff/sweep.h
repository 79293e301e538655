// Accuracy against time: the same curved cap under a near point light, drawn by each shading
// model at each tessellation and image size, timed on the GPU and compared with the ideal.
//
//   1. Compile every shading model (a shader of the suite) and load it into the renderer once.
//   2. The errors: per model, per image size, ray-cast the ideal image of its lighting formula
//      (ideal_reference.h); per (size, tessellation), build the mesh and uniforms, render once
//      and compare the image with the ideal.
//   3. The render times: `rounds` passes over the whole grid; in each, per point, a few untimed
//      renders, then `repetitions` timed, each by the process's CPU time (every llvmpipe thread;
//      the time spent waiting for a core while other jobs run is not counted). Each time is the
//      median of its rounds x repetitions samples. The rounds spread a point's samples over the
//      whole run, so a burst of load from other jobs lands in one round's samples, not in all of
//      them.
//   4. The ideals' times (CPU time too): as many rounds, each ray-casting every model's ideal at
//      every size.
//      They come last, so that no ray-cast (a large CPU job of its own) runs between two points'
//      renders.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/compile/compiler.h"
#include "core/mesh.h"
#include "core/result.h"
#include "core/value.h"
#include "harness/render/renderer.h"
#include "harness/runner/case_reference.h"
#include "harness/runner/runner.h"
#include "harness/tradeoff/ideal_reference.h"

namespace shadecheck::tradeoff {

/// The shading models compared, coarsest first.
inline const std::vector<std::string> kShadingModels = {"flat", "gouraud", "point_vertex", "point",
                                                        "phong"};

/// Sine of the cap's tilt at the quad's corners: 37 degrees, curved enough for a coarse mesh to
/// show its facets, flat enough that the near light reaches every corner.
inline constexpr double kCapAmplitude = 0.6;

/// The tradeoff scene: a curved 2 x 2 cap tessellated `tessellation` x `tessellation`, seen
/// head-on by an orthographic camera in a `size` x `size` image, under a point light about one
/// unit above its upper right quarter. The quad's edges fall between pixel centres at every
/// power-of-two size, so the mesh and the ideal cover the same pixels.
Scene TradeoffScene(int size, int tessellation);

/// The tradeoff's draw as a case of no file: TradeoffScene(size, tessellation) under the id
/// "tradeoff/NAME", read by `binding`'s shader, with no overrides and no [reference] options.
CaseSpec TradeoffCase(const ShaderBinding& binding, int size, int tessellation);

/// One shading model's draw (the GPU's and the reference's) and the ideal it approximates.
struct ModelDraw {
  CaseSpec spec;            // TradeoffCase
  CaseReference reference;  // its one object: mesh, model, uniforms (BuildCaseReference)
  std::vector<AttributeBinding> attributes;
  Lighting lighting;  // the formula the ideal evaluates
};

/// Builds `binding`'s draw of TradeoffCase(binding, size, tessellation), simulating every effect
/// of the shader's formula. Flat's lecture shader only passes a colour on: its vertex colours are
/// the point-light formula at each vertex (in double). Fails if the shader is none of
/// kShadingModels or a uniform cannot be resolved.
Result<ModelDraw> PrepareDraw(const ShaderBinding& binding, const ShaderInterface& interface,
                              int size, int tessellation);

/// The reference's own image of `draw` (reference/, the tessellated mesh, in double) against the
/// ideal: how much of the error is the shading model's, not the GPU's.
Result<ErrorStats> ReferenceError(const ModelDraw& draw, const IdealImage& ideal);

/// One (image size, tessellation) of the sweep.
struct SweepPoint {
  int size = 0;          // pixels, square
  int tessellation = 0;  // cells per side
};

/// Untimed renders before a point's timed ones in each round: the first renders after the
/// previous point (often a 256x256 mesh) run with cold caches.
inline constexpr int kWarmUpRenders = 3;

/// What to sweep.
struct SweepOptions {
  std::vector<std::string> shaders = kShadingModels;
  std::vector<SweepPoint> points;
  int rounds = 5;       // passes over the whole grid
  int repetitions = 2;  // timed renders per point per round; the median of all rounds' is kept
};

/// The sweep's grid: every tessellation 1, 2, 4, ... 256 at every size 128², 256², 512², 1024²
/// (a minute or two on llvmpipe); `quick`: tessellations 1, 4, 16 at 128² only.
std::vector<SweepPoint> DefaultSweepPoints(bool quick);

/// One measurement.
struct SweepRow {
  std::string shader;
  int size = 0;
  int tessellation = 0;
  std::int64_t triangles = 0;
  double render_seconds = 0.0;  // CPU time, median over the rounds' repetitions
  ErrorStats error;             // the GPU's image against the ideal
};

/// What the ideal costs: ray-casting one lighting formula's ideal image at one size.
struct IdealRow {
  std::string formula;  // FormulaName
  int size = 0;
  double seconds = 0.0;  // CPU time, median over the rounds and the shaders of that formula
};

/// The sweep's measurements: rows in shader, then point order; ideals by formula (in order of
/// first use), then size.
struct SweepResult {
  std::vector<SweepRow> rows;
  std::vector<IdealRow> ideals;
};

/// Runs the sweep, calling `on_row` as each row is final (in the last round); fails on the first
/// shader that does not compile, load or render.
Result<SweepResult> RunSweep(const Suite& suite, const SweepOptions& options,
                             const Compiler& compiler, Renderer& renderer,
                             const std::function<void(const SweepRow&)>& on_row = {});

}  // namespace shadecheck::tradeoff
