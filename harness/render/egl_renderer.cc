// EGL back end: Mesa's software device (llvmpipe) without a surface, a core-profile 4.5 context;
// the GL work itself is GlContextRenderer's. For distributions whose Mesa has no OSMesa (25.1+).
#include "harness/render/gl_backend.h"

#if SHADECHECK_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>

#include <cstdio>
#include <cstring>

namespace shadecheck {
namespace {

// libEGL (GLVND) is opened at run time with its own symbol scope, not linked: its libGLdispatch
// and OSMesa's libglapi export the same _glapi_* symbols, and in one global scope one library
// could bind to the other's.
constexpr const char* kEglLibrary = "libEGL.so.1";

// The EGL entry points used, named without the "egl" prefix.
#define SHADECHECK_EGL_FUNCTIONS(X) \
  X(BindAPI)                        \
  X(ChooseConfig)                   \
  X(CreateContext)                  \
  X(DestroyContext)                 \
  X(GetCurrentContext)              \
  X(GetError)                       \
  X(GetProcAddress)                 \
  X(Initialize)                     \
  X(MakeCurrent)                    \
  X(QueryString)                    \
  X(Terminate)

struct EglApi {
#define SHADECHECK_EGL_MEMBER(name) decltype(&egl##name) name = nullptr;
  SHADECHECK_EGL_FUNCTIONS(SHADECHECK_EGL_MEMBER)
#undef SHADECHECK_EGL_MEMBER
};

// libEGL, opened once per process and never closed.
const Result<EglApi>& LoadEgl() {
  static const Result<EglApi> api = []() -> Result<EglApi> {
    void* library = dlopen(kEglLibrary, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      return Fail(std::string("render: cannot load ") + kEglLibrary + " (" + dlerror() +
                  "); install the Debian package libegl1, or use --renderer osmesa");
    }
    EglApi out;
#define SHADECHECK_EGL_LOAD(name)                                               \
  out.name = reinterpret_cast<decltype(out.name)>(dlsym(library, "egl" #name)); \
  if (out.name == nullptr) return Fail("render: " + std::string(kEglLibrary) + " lacks egl" #name);
    SHADECHECK_EGL_FUNCTIONS(SHADECHECK_EGL_LOAD)
#undef SHADECHECK_EGL_LOAD
    return out;
  }();
  return api;
}

// The loaded entry points; only called after LoadEgl() succeeded.
const EglApi& Egl() { return *LoadEgl(); }

// What to install when EGL finds no Mesa driver: the GLVND vendor library and the DRI drivers.
constexpr const char* kMesaEglPackages = "libegl-mesa0 and libgl1-mesa-dri";

bool HasExtension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  const std::string_view all(list);
  for (size_t at = all.find(name); at != std::string_view::npos; at = all.find(name, at + 1)) {
    const size_t end = at + name.size();
    if ((at == 0 || all[at - 1] == ' ') && (end == all.size() || all[end] == ' ')) return true;
  }
  return false;
}

std::string EglErrorText() {
  char text[32];
  std::snprintf(text, sizeof text, "EGL error 0x%04x", static_cast<unsigned>(Egl().GetError()));
  return text;
}

template <typename Proc>
Proc EglProc(const char* name) {
  return reinterpret_cast<Proc>(Egl().GetProcAddress(name));
}

class EglRenderer final : public GlContextRenderer {
 public:
  ~EglRenderer() override {
    if (context_ == EGL_NO_CONTEXT) return;
    ReleaseGl();
    Egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    Egl().DestroyContext(display_, context_);
    // The display is not terminated: EGL hands every renderer the same display for the device,
    // and terminating it would end the other renderers' contexts too.
  }

  Result<void> Init() {
    if (const auto& api = LoadEgl(); !api) return std::unexpected(api.error());
    const auto display = SoftwareDisplay();
    if (!display) return std::unexpected(display.error());
    display_ = *display;
    if (Egl().Initialize(display_, nullptr, nullptr) != EGL_TRUE) {
      return Fail("render: eglInitialize failed (" + EglErrorText() +
                  "); are the Debian packages " + kMesaEglPackages + " installed?");
    }
    const char* extensions = Egl().QueryString(display_, EGL_EXTENSIONS);
    if (!HasExtension(extensions, "EGL_KHR_surfaceless_context")) {
      return Fail("render: the EGL display lacks EGL_KHR_surfaceless_context");
    }
    if (Egl().BindAPI(EGL_OPENGL_API) != EGL_TRUE) {
      return Fail("render: Egl().BindAPI(EGL_OPENGL_API) failed (" + EglErrorText() + ")");
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!HasExtension(extensions, "EGL_KHR_no_config_context")) {
      const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (Egl().ChooseConfig(display_, wanted, &config, 1, &count) != EGL_TRUE || count < 1) {
        return Fail("render: no EGL config renders desktop OpenGL (" + EglErrorText() + ")");
      }
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 4,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    context_ = Egl().CreateContext(display_, config, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) {
      return Fail("render: eglCreateContext failed to create a core 4.5 context (" +
                  EglErrorText() + ")");
    }
    if (auto ok = InitGl(reinterpret_cast<GlProcLoader>(Egl().GetProcAddress)); !ok) return ok;
    if (gl_renderer().find("llvmpipe") == std::string::npos) {
      return Fail("render: EGL's software device runs on '" + gl_renderer() + "', not llvmpipe");
    }
    return {};
  }

  std::string name() const override { return "egl"; }

 protected:
  Result<void> MakeCurrent() override {
    // GLVND skips binding what it thinks is bound already, but OSMesa may have taken Mesa's
    // dispatch since: release first.
    if (Egl().GetCurrentContext() == context_) {
      Egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (Egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
      return Fail("render: eglMakeCurrent without a surface failed (" + EglErrorText() + ")");
    }
    return {};
  }

  void ReleaseCurrent() override {
    Egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }

 private:
  // Mesa's software EGL device (EGL_MESA_device_software), which is llvmpipe whatever GPUs the
  // machine has; else the surfaceless platform, which is llvmpipe where there is no GPU.
  static Result<EGLDisplay> SoftwareDisplay() {
    const char* client = Egl().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client == nullptr) {
      return Fail("render: EGL has no client extensions (" + EglErrorText() +
                  "); is the Debian package libegl1 installed?");
    }
    const auto get_display = EglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (get_display == nullptr) return Fail("render: EGL lacks eglGetPlatformDisplayEXT");
    if (HasExtension(client, "EGL_EXT_device_enumeration") &&
        HasExtension(client, "EGL_EXT_platform_device")) {
      const auto query_devices = EglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
      const auto query_string = EglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
      // Devices asked for at most: a software device, and GPUs beside it.
      constexpr EGLint kMaxDevices = 16;
      EGLDeviceEXT devices[kMaxDevices];
      EGLint count = 0;
      if (query_devices != nullptr && query_string != nullptr &&
          query_devices(kMaxDevices, devices, &count) == EGL_TRUE) {
        for (EGLint i = 0; i < count; ++i) {
          if (HasExtension(query_string(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) {
            const EGLDisplay display = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            if (display != EGL_NO_DISPLAY) return display;
          }
        }
      }
    }
    if (HasExtension(client, "EGL_MESA_platform_surfaceless")) {
      const EGLDisplay display =
          get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (display != EGL_NO_DISPLAY) return display;
    }
    return Fail(std::string("render: EGL offers neither Mesa's software device nor the "
                            "surfaceless platform; are the Debian packages ") +
                kMesaEglPackages + " installed?");
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

Result<std::unique_ptr<Renderer>> CreateEglRenderer() {
  auto renderer = std::make_unique<EglRenderer>();
  if (auto ok = renderer->Init(); !ok) return std::unexpected(ok.error());
  return std::unique_ptr<Renderer>(std::move(renderer));
}

}  // namespace shadecheck

#else  // built without EGL

namespace shadecheck {

Result<std::unique_ptr<Renderer>> CreateEglRenderer() {
  return Fail(
      "render: this shadecheck was built without EGL; install the Debian package libegl-dev "
      "and rebuild, or use --renderer osmesa");
}

}  // namespace shadecheck

#endif
