#include "harness/render/renderer.h"

namespace shadecheck {

Result<std::unique_ptr<Renderer>> CreateRenderer(std::string_view name) {
  if (name == "osmesa") return CreateOsMesaRenderer();
  if (name == "egl") return CreateEglRenderer();
  return Fail("render: unknown renderer '" + std::string(name) + "' (osmesa or egl)");
}

}  // namespace shadecheck
