// The GL work every back end shares once its context is current: programs (SPIR-V or GLSL),
// uniforms, vertex buffers, the RGBA32F framebuffer, the draw and the read-back. A back end
// differs from another only in how it makes and binds its context.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "harness/render/renderer.h"

namespace shadecheck {

/// A GL entry point as a window-system library returns it (cast before calling).
using GlProc = void (*)();
/// Looks a GL entry point up by name ("glClear"); nullptr if the context has none.
using GlProcLoader = GlProc (*)(const char* name);

class GlBackend;

/// A Renderer whose context a subclass creates; everything after make-current is GlBackend's.
/// Every public call makes the subclass's context current first, so two renderers may be used in
/// turn on one thread.
class GlContextRenderer : public Renderer {
 public:
  ~GlContextRenderer() override;

  std::string gl_renderer() const override { return renderer_; }
  std::string gl_version() const override { return version_; }
  Result<ProgramHandle> LoadProgram(const CompiledProgram& program, Frontend frontend) override;
  void UnloadProgram(ProgramHandle program) override;
  Result<std::vector<float>> Render(ProgramHandle program, const FrameSetup& frame,
                                    const std::vector<DrawCall>& draws) override;
  RenderTimes last_render_times() const override;

 protected:
  GlContextRenderer();
  /// Binds the subclass's context to the calling thread, even if its library believes it is
  /// bound already (another renderer may have bound its own since).
  virtual Result<void> MakeCurrent() = 0;
  /// Unbinds the subclass's context from the calling thread (before another renderer binds its
  /// own, so that neither library flushes the other's context).
  virtual void ReleaseCurrent() = 0;
  /// Makes the context current, fetches the entry points through `loader` and creates the
  /// shared GL objects. Subclasses call it last when they are created.
  Result<void> InitGl(GlProcLoader loader);
  /// Deletes the GL objects while the context is still current; subclasses call it first in their
  /// destructor, before destroying the context.
  void ReleaseGl();

 private:
  /// MakeCurrent unless this thread's last MakeCurrent was this renderer's.
  Result<void> Activate();

  std::unique_ptr<GlBackend> gl_;
  std::string renderer_;
  std::string version_;
};

}  // namespace shadecheck
