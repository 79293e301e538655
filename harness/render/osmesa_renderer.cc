// OSMesa back end: one core-profile 4.5 context; the GL work itself is GlContextRenderer's.
#include "harness/render/gl_backend.h"

#if SHADECHECK_HAVE_OSMESA
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <string>

namespace shadecheck {
namespace {

// libOSMesa is opened at run time with its own symbol scope, not linked: its libglapi and
// GLVND's libGLdispatch (under libEGL) export the same _glapi_* symbols, and in one global scope
// one library could bind to the other's.
constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

// The entry points of libOSMesa, opened once per process and never closed.
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

Result<const OsMesaApi*> LoadOsMesa() {
  static const Result<OsMesaApi> api = []() -> Result<OsMesaApi> {
    void* library = dlopen(kOsMesaLibrary, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      return Fail(std::string("render: cannot load ") + kOsMesaLibrary + " (" + dlerror() +
                  "); install the Debian package libosmesa6, or use --renderer egl");
    }
    OsMesaApi out;
    out.create_context_attribs = reinterpret_cast<decltype(out.create_context_attribs)>(
        dlsym(library, "OSMesaCreateContextAttribs"));
    out.make_current =
        reinterpret_cast<decltype(out.make_current)>(dlsym(library, "OSMesaMakeCurrent"));
    out.get_proc_address =
        reinterpret_cast<decltype(out.get_proc_address)>(dlsym(library, "OSMesaGetProcAddress"));
    out.destroy_context =
        reinterpret_cast<decltype(out.destroy_context)>(dlsym(library, "OSMesaDestroyContext"));
    if (out.create_context_attribs == nullptr || out.make_current == nullptr ||
        out.get_proc_address == nullptr || out.destroy_context == nullptr) {
      return Fail(std::string("render: ") + kOsMesaLibrary +
                  " lacks OSMesaCreateContextAttribs (Mesa older than 17?)");
    }
    return out;
  }();
  if (!api) return std::unexpected(api.error());
  return &*api;
}

class OsMesaRenderer final : public GlContextRenderer {
 public:
  ~OsMesaRenderer() override {
    if (context_ == nullptr) return;
    ReleaseGl();
    api_->destroy_context(context_);
  }

  Result<void> Init() {
    const auto api = LoadOsMesa();
    if (!api) return std::unexpected(api.error());
    api_ = *api;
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
    context_ = api_->create_context_attribs(attributes, nullptr);
    if (context_ == nullptr) {
      const char* driver = std::getenv("GALLIUM_DRIVER");
      return Fail("render: OSMesaCreateContextAttribs failed to create a core 4.5 context" +
                  (driver == nullptr ? std::string()
                                     : std::string(" (GALLIUM_DRIVER=") + driver +
                                           ": that driver may lack OpenGL 4.5; llvmpipe has it)"));
    }
    return InitGl(reinterpret_cast<GlProcLoader>(api_->get_proc_address));
  }

  std::string name() const override { return "osmesa"; }

 protected:
  Result<void> MakeCurrent() override {
    // The window-system buffer is never drawn to; rendering goes to a framebuffer object.
    if (!api_->make_current(context_, dummy_buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
      return Fail("render: OSMesaMakeCurrent failed");
    }
    return {};
  }

  void ReleaseCurrent() override { api_->make_current(nullptr, nullptr, 0, 0, 0); }

 private:
  const OsMesaApi* api_ = nullptr;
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
