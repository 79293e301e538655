// Sequences the stages for every case: case -> compile -> render -> reference -> compare.
// The stages exchange plain data; only the runner knows their order.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/cases/suite.h"
#include "harness/compile/compiler.h"
#include "harness/render/renderer.h"
#include "harness/results/case_result.h"
#include "harness/runner/case_reference.h"
#include "harness/runner/uniforms.h"
#include "reference/rasterizer.h"

namespace shadecheck {

/// One pixel of one case, seen by the reference and the GPU (`shadecheck explain`).
struct PixelExplanation {
  CaseResult result;  // the case's verdict as `run` gives it
  int x = 0;          // the pixel, row 0 at the bottom
  int y = 0;
  reference::Coverage coverage = reference::Coverage::kEmpty;
  std::optional<reference::PixelBand> band;    // the reference's band at the pixel, if computed
  std::vector<reference::BranchBand> branches;  // at an ambiguous pixel, the band's parts
  glm::dvec4 expected{0.0};                    // the reference's value at the pixel
  std::array<float, 4> actual{};               // what the GPU wrote
  int object = -1;                             // the last object whose triangles cover the centre
  std::optional<reference::PixelTrace> trace;  // that object's fragment, traced
  ValueMap uniforms;                           // that object's uniforms, as the reference read them
};

/// How closely the harness looks; the defaults are `run`'s. Coarser settings are cheaper and
/// miss more (`shadecheck tradeoff` measures both).
struct HarnessPrecision {
  bool unorm8 = false;  // an RGBA8 framebuffer, the reference quantised (QuantizeToUnorm8)
  int probes = 0;       // compare only this many pixels (KeepProbes); 0: every pixel
  bool bands = true;    // interval bands; false: the double value within kAbsTolerance
};

/// What Run gives the GPU for one case: the frame and its draws, with the meshes they point into.
struct CaseDraws {
  CaseReference reference;  // owns the meshes; a move keeps the draws' pointers valid
  FrameSetup frame;
  std::vector<DrawCall> draws;  // one per object, in order
};

/// A result for `spec` carrying its identity (id, shader, path, description), `status` and
/// `message`, and nothing judged yet: every status that needs no comparison starts from it.
CaseResult CaseResultFor(const CaseSpec& spec, CaseStatus status, std::string message = {});

/// The front ends' names joined by '+' ("spirv+glsl"), as Environment::frontend holds them.
std::string FrontendsName(const std::vector<Frontend>& frontends);

/// Runs suites on one compiler and renderer; compiles each program once and reuses it.
class Runner {
 public:
  Runner(const Compiler& compiler, Renderer& renderer);
  /// Unloads the programs it loaded into the renderer.
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  /// Runs every case of `suite` in order, calling `on_case` after each in that order (progress
  /// output, a journal; it may move the images out of the result it is given). References are
  /// computed on set_threads() threads while the GL thread renders.
  RunResult Run(const Suite& suite, const std::function<void(CaseResult&)>& on_case);

  /// The image `spec` renders with `suite`'s program (compiled on first use), the first front
  /// end's, its reference not computed, for comparing two programs' images: width * height * 4
  /// floats, row 0 at the bottom. Fails as Run fails such a case before its reference (the
  /// program does not compile, a uniform is unbound).
  Result<std::vector<float>> Draw(const Suite& suite, const CaseSpec& spec);

  /// What Run gives the GPU for `spec` with `suite`'s program (compiled on first use), nothing
  /// drawn. Fails as Run fails such a case before its reference.
  Result<CaseDraws> Draws(const Suite& suite, const CaseSpec& spec);

  /// The reference's side of `spec` as Run builds it with `suite`'s program (compiled on first
  /// use), for draws of the reference that Run does not make (DrawCaseReference with a
  /// reference::DrawQuery). Fails as Run fails such a case before its reference.
  Result<CaseReference> Reference(const Suite& suite, const CaseSpec& spec);

  /// Unloads and forgets every program compiled so far, keeping the bindings' own shaders it
  /// read: a runner that draws many programs a few cases each holds one at a time.
  void DropPrograms();

  /// Runs one case and explains pixel (x, y) of it.
  Result<PixelExplanation> Explain(const Suite& suite, const CaseSpec& spec, int x, int y);

  /// Keep the expected and actual images of every case, not only of failing ones (for
  /// comparing two shaders' outputs, as the mutation check does).
  void set_keep_images(bool keep) { keep_images_ = keep; }

  /// The front ends programs are loaded through (default: SPIR-V alone). The first gives the
  /// verdict; a second renders every case again, and a pixel one passes and the other fails
  /// makes the case kDisagree (`run --frontend both`). Set before the first run.
  void set_frontends(std::vector<Frontend> frontends) { frontends_ = std::move(frontends); }

  /// Make a case fail when the program initialises a uniform bound to its initialiser otherwise
  /// than the binding's own shader (`initializers = "graded"` in a rubric). Either way the case
  /// tests the binding's shader's value, and CaseResult::notes says what differs.
  void set_initializers_graded(bool graded) { initializers_graded_ = graded; }

  /// Store each golden case's rendered image as its golden image before judging it against it
  /// (`run --record`, docs/cases.md#golden-images).
  void set_record_golden(bool record) { record_golden_ = record; }

  /// Make pixels whose value GLSL leaves undefined fail (`run --strict`, a lint for graders).
  void set_strict(bool strict) { compare_config_.strict = strict; }

  /// Look coarser than `run` does (the tradeoff's measurements).
  void set_precision(const HarnessPrecision& precision) { precision_ = precision; }

  /// Threads that compute references, the calling thread included (>= 1; 1 by default). GL stays
  /// on the calling thread; verdicts do not depend on the count.
  void set_threads(int threads) { threads_ = std::max(threads, 1); }

  /// Compute every pixel's band (`run --all-bands`). By default a pixel whose rendered colour a
  /// cheap check proves inside its band is not given its band (reference::DrawState::actual):
  /// the verdicts and pixel counts are the same, the band statistics come from a sample.
  void set_exhaustive_bands(bool exhaustive) { exhaustive_bands_ = exhaustive; }

  /// Asked before each case is rendered; once it returns true, Run returns the cases finished so
  /// far (an interrupted `run`).
  void set_cancel(std::function<bool()> cancelled) { cancelled_ = std::move(cancelled); }

 private:
  struct Program {
    Result<CompiledProgram> compiled = Fail("not compiled");
    std::vector<Result<ProgramHandle>> handles;  // one per front end, in frontends_ order
  };

  struct PreparedCase;

  // The program of `binding`'s stage files, compiled on first use (then `*compiled` is set).
  const Program& ProgramFor(const Suite& suite, const ShaderBinding& binding, bool* compiled);
  // `binding`'s own shader: `program` if that is of its own files, else compiled on first use.
  const Result<OwnShader>& OwnShaderFor(const Suite& suite, const ShaderBinding& binding,
                                        const Program& program);
  // The stages of one case, in order: Prepare on the GL thread (compiles on first use), the
  // reference (ComputeReference) on any thread, Render on the GL thread, Finish on any thread.
  // Run renders first, so the reference's thread also compares the images.
  std::unique_ptr<PreparedCase> Prepare(const Suite& suite, const CaseSpec& spec);
  void ComputeReference(PreparedCase& prepared) const;  // then CompareImages, if rendered
  void CompareImages(PreparedCase& prepared) const;
  // A golden case's reference: its recorded image (recorded first with set_record_golden).
  Result<reference::ReferenceImage> GoldenExpected(PreparedCase& prepared) const;
  bool ChecksCheaply() const;
  void Render(PreparedCase& prepared);
  CaseResult Finish(PreparedCase& prepared);

  const Compiler& compiler_;
  Renderer& renderer_;
  bool keep_images_ = false;
  std::vector<Frontend> frontends_{Frontend::kSpirv};
  CompareConfig compare_config_;
  HarnessPrecision precision_;
  int threads_ = 1;
  bool exhaustive_bands_ = false;
  bool record_golden_ = false;
  std::function<bool()> cancelled_;
  bool initializers_graded_ = false;
  std::map<std::string, std::unique_ptr<Program>, std::less<>> programs_;  // by stage files
  std::map<std::string, Result<OwnShader>, std::less<>> own_shaders_;      // by binding file
};

}  // namespace shadecheck
