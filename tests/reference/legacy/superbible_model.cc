#include "tests/reference/legacy/superbible_model.h"

namespace shadecheck::reference::legacy {

AlbedoMaterial<double> ReadAlbedoMaterial(UniformReader& in) {
  return {
      .diffuse_albedo = in.Vec3("diffuse_albedo"),
      .specular_albedo = in.Vec3("specular_albedo"),
      .specular_power = in.Float("specular_power"),
  };
}

glm::dmat3 ReadNormalTransform(UniformReader& in, const glm::dmat4& model_view) {
  if (in.Choice("normal_transform", {"model_view", "inverse_transpose"}) == 1) {
    return in.Mat3("scene.normal_matrix");
  }
  return glm::dmat3(model_view);
}

}  // namespace shadecheck::reference::legacy
