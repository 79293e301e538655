// The render stage's interface: what varies between GL back ends (OSMesa now, EGL later).
//
// Life cycle of a Renderer:
//   1. Create it (one GL context, made current on the calling thread, reused for every case).
//   2. LoadProgram() once per shader program: SPIR-V in, a handle out.
//   3. Render() per case: set uniforms and vertex buffers, draw, read back RGBA32F.
//   4. UnloadProgram() when a program is no longer needed (the mutation check loads hundreds).
//   5. Destroy it; programs still loaded die with it.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "harness/compile/compiler.h"
#include "harness/core/mesh.h"
#include "harness/core/result.h"
#include "harness/core/value.h"

namespace shadecheck {

/// Feeds the vertex input at `location` from one mesh attribute.
struct AttributeBinding {
  int location = -1;
  Attribute attribute = Attribute::kPosition;
};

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
  bool depth_test = false;  // allocates a depth attachment and enables GL_DEPTH_TEST (LESS)
  double clear_depth = 1.0;  // glClearDepth, with depth_test
  bool provoking_first = false;  // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION); default last
};

/// How long the last Render() spent drawing and reading back.
struct RenderTimes {
  std::chrono::nanoseconds draw{0};      // clear, uniforms, buffers, draws, up to glFinish
  std::chrono::nanoseconds readback{0};  // glReadPixels after glFinish
};

/// Identifies a program loaded into a renderer.
using ProgramHandle = int;

/// A GL back end.
class Renderer {
 public:
  virtual ~Renderer() = default;

  /// Back-end name as on the command line ("osmesa").
  virtual std::string name() const = 0;
  /// GL_RENDERER of the context ("llvmpipe (LLVM 15.0.6, 256 bits)").
  virtual std::string gl_renderer() const = 0;
  /// GL_VERSION of the context ("4.5 (Core Profile) Mesa 22.3.6").
  virtual std::string gl_version() const = 0;

  /// Loads both stages through GL_ARB_gl_spirv and links them; `program` must outlive the handle
  /// (until UnloadProgram).
  virtual Result<ProgramHandle> LoadProgram(const CompiledProgram& program) = 0;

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

}  // namespace shadecheck
