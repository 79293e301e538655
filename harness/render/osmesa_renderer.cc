// OSMesa back end: one core-profile 4.5 context; the GL work itself is GlContextRenderer's.
#include "harness/render/gl_backend.h"

#if SHADECHECK_HAVE_OSMESA
#include <GL/osmesa.h>

namespace shadecheck {
namespace {

class OsMesaRenderer final : public GlContextRenderer {
 public:
  ~OsMesaRenderer() override {
    if (context_ == nullptr) return;
    ReleaseGl();
    OSMesaDestroyContext(context_);
  }

  Result<void> Init() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      return Fail("render: OSMesaCreateContextAttribs failed to create a core 4.5 context");
    }
    return InitGl(reinterpret_cast<GlProcLoader>(&OSMesaGetProcAddress));
  }

  std::string name() const override { return "osmesa"; }

 protected:
  Result<void> MakeCurrent() override {
    // The window-system buffer is never drawn to; rendering goes to a framebuffer object.
    if (!OSMesaMakeCurrent(context_, dummy_buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
      return Fail("render: OSMesaMakeCurrent failed");
    }
    return {};
  }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char dummy_buffer_[4] = {};
};

}  // namespace

Result<std::unique_ptr<Renderer>> CreateOsMesaRenderer() {
  auto renderer = std::make_unique<OsMesaRenderer>();
  if (auto ok = renderer->Init(); !ok) return std::unexpected(ok.error());
  return std::unique_ptr<Renderer>(std::move(renderer));
}

}  // namespace shadecheck

#else  // built without OSMesa

namespace shadecheck {

Result<std::unique_ptr<Renderer>> CreateOsMesaRenderer() {
  return Fail(
      "render: this shadecheck was built without OSMesa; install the Debian package "
      "libosmesa6-dev and rebuild, or use --renderer egl");
}

}  // namespace shadecheck

#endif
