#include "tests/reference/legacy/spot_model.h"

namespace shadecheck::reference::legacy {

Result<std::unique_ptr<ShaderModel>> MakeSpotModel(const ValueMap& uniforms,
                                                   const ModelOptions& options) {
  return MakeLocalLightModel(kSpotModelName, /*spot=*/true, uniforms, options);
}

}  // namespace shadecheck::reference::legacy
