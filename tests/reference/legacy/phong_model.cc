#include "tests/reference/legacy/phong_model.h"

#include <vector>

#include "reference/lighting.h"
#include "tests/reference/legacy/superbible_model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

using reference::AsInterval;  // lighting.h's, beside the legacy structs' own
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
template <typename T>
glm::vec<3, T> Vec3At(const T* varyings, int offset) {
  return {varyings[offset], varyings[offset + 1], varyings[offset + 2]};
}

/// phong.vert for `in`: writes N, L and V to `varyings_out`, returns the eye-space quantities
/// (gl_Position is the projection of their position).
template <typename T>
EyeSpaceVertex<T> PhongVertex(const SuperBibleUniforms<T>& uniforms, const Vertex& in,
                              T* varyings_out) {
  const EyeSpaceVertex<T> eye = ToEyeSpace(uniforms, in);
  for (int i = 0; i < 3; ++i) {
    varyings_out[i] = eye.normal[i];
    varyings_out[kToLightVarying + i] = eye.to_light[i];
    varyings_out[kToEyeVarying + i] = eye.to_eye[i];
  }
  return eye;
}

/// phong.frag on the interpolated N, L and V.
template <typename T>
glm::vec<4, T> PhongFragment(const AlbedoMaterial<T>& material, const T* varyings) {
  return ShadePhong(material, Vec3At(varyings, 0), Vec3At(varyings, kToLightVarying),
                    Vec3At(varyings, kToEyeVarying));
}

class PhongModel final : public ShaderModel {
 public:
  explicit PhongModel(const SuperBibleUniforms<double>& uniforms)
      : uniforms_(uniforms), bands_(AsInterval(uniforms)) {}

  std::string_view name() const override { return kPhongModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    const EyeSpaceVertex<double> eye = PhongVertex(uniforms_, in, varyings_out);
    return uniforms_.projection * eye.position;
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return PhongFragment(uniforms_.material, varyings);
  }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    PhongVertex(bands_, in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* /*log*/) const override {
    return PhongFragment(bands_.material, varyings);
  }

 private:
  SuperBibleUniforms<double> uniforms_;
  SuperBibleUniforms<Interval> bands_;  // the same uniforms as interval points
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
  return std::make_unique<PhongModel>(SuperBibleUniforms<double>{
      .model_view = model_view,
      .projection = projection,
      .normal_transform = normal_transform,
      .light_position = light_position,
      .material = material,
  });
}

}  // namespace shadecheck::reference::legacy
