#include "tests/reference/legacy/smooth_model.h"

#include "tests/reference/legacy/vertex_colour_model.h"

namespace shadecheck::reference::legacy {

Result<std::unique_ptr<ShaderModel>> MakeSmoothModel(const ValueMap& uniforms,
                                                     const ModelOptions& options) {
  return MakeVertexColourModel(kSmoothModelName, Interpolation::kSmooth, uniforms, options);
}

}  // namespace shadecheck::reference::legacy
