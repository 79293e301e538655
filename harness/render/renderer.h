// The render stage's interface: what varies between GL back ends (OSMesa, EGL).
//
// Life cycle of a Renderer:
//   1. Create it (one GL context, reused for every case; each call makes it current on the
//      calling thread, so two renderers can take turns on one thread).
//   2. LoadProgram() once per shader program and front end: SPIR-V or GLSL in, a handle out.
//   3. Render() per case: set uniforms and vertex buffers, draw, read back RGBA32F.
//   4. UnloadProgram() when a program is no longer needed (the mutation check loads hundreds).
//   5. Destroy it; programs still loaded die with it.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "harness/compile/compiler.h"
#include "core/mesh.h"
#include "core/result.h"
#include "core/value.h"

namespace shadecheck {

/// Feeds the vertex input at `location` from one mesh attribute.
struct AttributeBinding {
  int location = -1;
  Attribute attribute = Attribute::kPosition;
};

/// What a vertex input that no AttributeBinding feeds reads in every draw: GL's initial current
/// value of a generic attribute (OpenGL 4.5 core, section 10.2), as in an application that
/// never sets it.
inline constexpr std::array<float, 4> kCurrentAttribute = {0.0F, 0.0F, 0.0F, 1.0F};

/// One glDrawElements of a mesh with its own uniform values.
struct DrawCall {
  const Mesh* mesh = nullptr;
  ValueMap uniforms;  // by reflected uniform name; default-block and block members alike
  std::vector<AttributeBinding> attributes;
};

/// Framebuffer state for one case.
struct FrameSetup {
  int width = 0;   // pixels
  int height = 0;  // pixels
  glm::dvec4 clear_color{0.0};
  bool depth_test = false;       // allocates a depth attachment and enables GL_DEPTH_TEST (LESS)
  double clear_depth = 1.0;      // glClearDepth, with depth_test
  bool provoking_first = false;  // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION); default last
  bool unorm8 = false;  // an RGBA8 colour buffer instead of RGBA32F (read back as floats k/255)
};

/// Which compiler turns a program's GLSL into what the driver runs.
enum class Frontend {
  kSpirv,  // glslang's SPIR-V through GL_ARB_gl_spirv (the default)
  kGlsl,   // the GLSL text through Mesa's own compiler, uniforms looked up by name
};

/// "spirv", "glsl": the spelling on the command line and in reports.
constexpr std::string_view FrontendName(Frontend frontend) {
  return frontend == Frontend::kSpirv ? "spirv" : "glsl";
}

/// How long the last Render() spent drawing and reading back.
struct RenderTimes {
  std::chrono::nanoseconds draw{0};      // clear, uniforms, buffers, draws, up to glFinish
  std::chrono::nanoseconds readback{0};  // glReadPixels after glFinish
};

/// What decides the image Render() draws of a program besides the program: `frame` and each of
/// `draws`' uniforms, attributes and mesh, as bytes. One program given the same bytes renders
/// the same image on the same driver (a key for images kept, in a process or across them).
std::string DrawInputBytes(const FrameSetup& frame, const std::vector<DrawCall>& draws);

/// Identifies a program loaded into a renderer.
using ProgramHandle = int;

/// A GL back end.
class Renderer {
 public:
  virtual ~Renderer() = default;

  /// Back-end name as on the command line ("osmesa", "egl").
  virtual std::string name() const = 0;
  /// GL_RENDERER of the context ("llvmpipe (LLVM 15.0.6, 256 bits)").
  virtual std::string gl_renderer() const = 0;
  /// GL_VERSION of the context ("4.5 (Core Profile) Mesa 22.3.6").
  virtual std::string gl_version() const = 0;

  /// Loads both stages through `frontend` and links them: kSpirv from the SPIR-V, kGlsl from the
  /// sources (compile errors read `path:line:col: error: Mesa's message`); a program without
  /// SPIR-V (CompiledProgram::spirv_refusal) through kGlsl whatever `frontend` says. Either way
  /// uniforms and inputs are those reflected in `program`, which must outlive the handle.
  virtual Result<ProgramHandle> LoadProgram(const CompiledProgram& program, Frontend frontend) = 0;
  /// LoadProgram through SPIR-V.
  Result<ProgramHandle> LoadProgram(const CompiledProgram& program) {
    return LoadProgram(program, Frontend::kSpirv);
  }

  /// Frees a loaded program; the handle is invalid afterwards. Unknown handles are ignored.
  virtual void UnloadProgram(ProgramHandle program) = 0;

  /// Draws `draws` in order into a fresh RGBA32F framebuffer and reads it back:
  /// width * height * 4 floats, row 0 at the bottom.
  virtual Result<std::vector<float>> Render(ProgramHandle program, const FrameSetup& frame,
                                            const std::vector<DrawCall>& draws) = 0;

  /// The split of the last Render()'s time; zero for a back end that does not measure it.
  virtual RenderTimes last_render_times() const { return {}; }
};

/// The OSMesa back end (Mesa's llvmpipe, offscreen, core profile 4.5).
Result<std::unique_ptr<Renderer>> CreateOsMesaRenderer();

/// The EGL back end (Mesa's llvmpipe as EGL's software device, no surface, core profile 4.5).
Result<std::unique_ptr<Renderer>> CreateEglRenderer();

/// The back ends `CreateRenderer` knows, the default first.
inline constexpr std::string_view kRendererNames[] = {"osmesa", "egl"};

/// The back end called `name` ("osmesa" or "egl"); fails naming what is missing when it is
/// unavailable on this machine or in this build.
Result<std::unique_ptr<Renderer>> CreateRenderer(std::string_view name);

/// Creates the back end `name` once in a child process and drops it: a driver that crashes while
/// its context is made (OSMesa with GALLIUM_DRIVER naming no installed driver dies of SIGSEGV in
/// OSMesaCreateContextAttribs) then fails here, naming the signal and GALLIUM_DRIVER, instead of
/// killing the caller. Fails as CreateRenderer would otherwise. Call while single-threaded.
Result<void> ProbeRenderer(std::string_view name);

}  // namespace shadecheck
