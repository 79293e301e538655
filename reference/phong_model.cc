#include "reference/phong_model.h"

#include <vector>

#include "reference/lighting.h"
#include "reference/superbible_model.h"
#include "reference/uniform_reader.h"

namespace shadecheck::reference {
namespace {

/// Offsets in the varyings: N at 0, then L, then V.
constexpr int kToLightVarying = 3;
constexpr int kToEyeVarying = 6;

/// phong.frag's body: diffuse + specular from the interpolated vectors, alpha 1.
template <typename T>
glm::vec<4, T> ShadePhong(const AlbedoMaterial<T>& material, const glm::vec<3, T>& normal,
                          const glm::vec<3, T>& to_light, const glm::vec<3, T>& to_eye) {
  const PhongTerms<T> terms = PhongReflection(material, normal, to_light, to_eye);
  return glm::vec<4, T>(terms.diffuse + terms.specular, T(1));
}

/// The three components at `varyings[offset]`.
glm::dvec3 Vec3At(const double* varyings, int offset) {
  return {varyings[offset], varyings[offset + 1], varyings[offset + 2]};
}

class PhongModel final : public ShaderModel {
 public:
  PhongModel(const glm::dmat4& model_view, const glm::dmat4& projection,
             const glm::dmat3& normal_transform, const glm::dvec3& light_position,
             const AlbedoMaterial<double>& material)
      : model_view_(model_view),
        projection_(projection),
        normal_transform_(normal_transform),
        light_position_(light_position),
        material_(material) {}

  std::string_view name() const override { return kPhongModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    const EyeSpaceVertex eye = ToEyeSpace(model_view_, normal_transform_, light_position_, in);
    for (int i = 0; i < 3; ++i) {
      varyings_out[i] = eye.normal[i];
      varyings_out[kToLightVarying + i] = eye.to_light[i];
      varyings_out[kToEyeVarying + i] = eye.to_eye[i];
    }
    return projection_ * eye.position;
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return ShadePhong(material_, Vec3At(varyings, 0), Vec3At(varyings, kToLightVarying),
                      Vec3At(varyings, kToEyeVarying));
  }

 private:
  glm::dmat4 model_view_;
  glm::dmat4 projection_;
  glm::dmat3 normal_transform_;
  glm::dvec3 light_position_;
  AlbedoMaterial<double> material_;
  std::vector<Interpolation> varyings_ =
      std::vector<Interpolation>(kPhongVaryingCount, Interpolation::kSmooth);
};

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakePhongModel(const ValueMap& uniforms,
                                                    const ModelOptions& options) {
  UniformReader in(kPhongModelName, uniforms, options);
  const glm::dmat4 model_view = in.Mat4("mv_matrix");
  const glm::dmat4 projection = in.Mat4("proj_matrix");
  const glm::dvec3 light_position = in.Vec3("light_pos");
  const AlbedoMaterial<double> material = ReadAlbedoMaterial(in);
  const glm::dmat3 normal_transform = ReadNormalTransform(in, model_view);
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<PhongModel>(model_view, projection, normal_transform, light_position,
                                      material);
}

}  // namespace shadecheck::reference
