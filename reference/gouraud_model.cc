#include "reference/gouraud_model.h"

#include <vector>

#include "reference/lighting.h"
#include "reference/superbible_model.h"
#include "reference/uniform_reader.h"

namespace shadecheck::reference {
namespace {

/// gouraud.vert's lighting: ambient + diffuse + specular from the unnormalised eye-space vectors.
template <typename T>
glm::vec<3, T> ShadeGouraud(const AlbedoMaterial<T>& material, const glm::vec<3, T>& ambient,
                            const glm::vec<3, T>& normal, const glm::vec<3, T>& to_light,
                            const glm::vec<3, T>& to_eye) {
  const PhongTerms<T> terms = PhongReflection(material, normal, to_light, to_eye);
  return ambient + terms.diffuse + terms.specular;
}

class GouraudModel final : public ShaderModel {
 public:
  GouraudModel(const glm::dmat4& model_view, const glm::dmat4& projection,
               const glm::dmat3& normal_transform, const glm::dvec3& light_position,
               const AlbedoMaterial<double>& material, const glm::dvec3& ambient)
      : model_view_(model_view),
        projection_(projection),
        normal_transform_(normal_transform),
        light_position_(light_position),
        material_(material),
        ambient_(ambient) {}

  std::string_view name() const override { return kGouraudModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    const EyeSpaceVertex eye = ToEyeSpace(model_view_, normal_transform_, light_position_, in);
    const glm::dvec3 color =
        ShadeGouraud(material_, ambient_, eye.normal, eye.to_light, eye.to_eye);
    for (int i = 0; i < kGouraudVaryingCount; ++i) varyings_out[i] = color[i];
    return projection_ * eye.position;
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return {varyings[0], varyings[1], varyings[2], 1.0};
  }

 private:
  glm::dmat4 model_view_;
  glm::dmat4 projection_;
  glm::dmat3 normal_transform_;
  glm::dvec3 light_position_;
  AlbedoMaterial<double> material_;
  glm::dvec3 ambient_;
  std::vector<Interpolation> varyings_ =
      std::vector<Interpolation>(kGouraudVaryingCount, Interpolation::kSmooth);
};

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakeGouraudModel(const ValueMap& uniforms,
                                                      const ModelOptions& options) {
  UniformReader in(kGouraudModelName, uniforms, options);
  const glm::dmat4 model_view = in.Mat4("mv_matrix");
  const glm::dmat4 projection = in.Mat4("proj_matrix");
  const glm::dvec3 light_position = in.Vec3("light_pos");
  const AlbedoMaterial<double> material = ReadAlbedoMaterial(in);
  const glm::dvec3 ambient = in.Vec3("ambient");
  const glm::dmat3 normal_transform = ReadNormalTransform(in, model_view);
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<GouraudModel>(model_view, projection, normal_transform, light_position,
                                        material, ambient);
}

}  // namespace shadecheck::reference
