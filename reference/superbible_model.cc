#include "reference/superbible_model.h"

namespace shadecheck::reference {

EyeSpaceVertex ToEyeSpace(const glm::dmat4& model_view, const glm::dmat3& normal_transform,
                          const glm::dvec3& light_position, const Vertex& vertex) {
  const glm::dvec4 position = model_view * glm::dvec4(vertex.position);
  return {
      .position = position,
      .normal = normal_transform * glm::dvec3(vertex.normal),
      .to_light = light_position - glm::dvec3(position),
      .to_eye = -glm::dvec3(position),
  };
}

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

}  // namespace shadecheck::reference
