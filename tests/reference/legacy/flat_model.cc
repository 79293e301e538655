#include "tests/reference/legacy/flat_model.h"

#include "tests/reference/legacy/vertex_colour_model.h"

namespace shadecheck::reference::legacy {

Result<std::unique_ptr<ShaderModel>> MakeFlatModel(const ValueMap& uniforms,
                                                   const ModelOptions& options) {
  return MakeVertexColourModel(kFlatModelName, Interpolation::kFlat, uniforms, options);
}

}  // namespace shadecheck::reference::legacy
