#include "reference/smooth_model.h"

#include "reference/vertex_colour_model.h"

namespace shadecheck::reference {

Result<std::unique_ptr<ShaderModel>> MakeSmoothModel(const ValueMap& uniforms,
                                                     const ModelOptions& options) {
  return MakeVertexColourModel(kSmoothModelName, Interpolation::kSmooth, uniforms, options);
}

}  // namespace shadecheck::reference
