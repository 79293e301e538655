#include "tests/reference/legacy/point_model.h"

namespace shadecheck::reference::legacy {

Result<std::unique_ptr<ShaderModel>> MakePointModel(const ValueMap& uniforms,
                                                    const ModelOptions& options) {
  return MakeLocalLightModel(kPointModelName, /*spot=*/false, uniforms, options);
}

}  // namespace shadecheck::reference::legacy
