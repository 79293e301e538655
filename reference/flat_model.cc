#include "reference/flat_model.h"

#include "reference/vertex_colour_model.h"

namespace shadecheck::reference {

Result<std::unique_ptr<ShaderModel>> MakeFlatModel(const ValueMap& uniforms,
                                                   const ModelOptions& options) {
  return MakeVertexColourModel(kFlatModelName, Interpolation::kFlat, uniforms, options);
}

}  // namespace shadecheck::reference
