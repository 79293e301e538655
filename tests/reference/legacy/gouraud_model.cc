#include "tests/reference/legacy/gouraud_model.h"

#include <vector>

#include "reference/lighting.h"
#include "tests/reference/legacy/superbible_model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

using reference::AsInterval;  // lighting.h's, beside the legacy structs' own
namespace {

/// gouraud.vert's lighting: ambient + diffuse + specular from the unnormalised eye-space vectors.
template <typename T>
glm::vec<3, T> ShadeGouraud(const AlbedoMaterial<T>& material, const glm::vec<3, T>& ambient,
                            const glm::vec<3, T>& normal, const glm::vec<3, T>& to_light,
                            const glm::vec<3, T>& to_eye) {
  const PhongTerms<T> terms = PhongReflection(material, normal, to_light, to_eye);
  return ambient + terms.diffuse + terms.specular;
}

/// gouraud.vert's uniforms, as T.
template <typename T>
struct GouraudUniforms {
  SuperBibleUniforms<T> transforms;
  glm::vec<3, T> ambient;
};

/// gouraud.vert for `in`: writes the lit colour's r, g, b to `varyings_out`, returns the eye-space
/// quantities (gl_Position is the projection of their position).
template <typename T>
EyeSpaceVertex<T> GouraudVertex(const GouraudUniforms<T>& uniforms, const Vertex& in,
                                T* varyings_out) {
  const EyeSpaceVertex<T> eye = ToEyeSpace(uniforms.transforms, in);
  const glm::vec<3, T> color = ShadeGouraud(uniforms.transforms.material, uniforms.ambient,
                                            eye.normal, eye.to_light, eye.to_eye);
  for (int i = 0; i < kGouraudVaryingCount; ++i) varyings_out[i] = color[i];
  return eye;
}

/// gouraud.frag: the interpolated colour with alpha 1.
template <typename T>
glm::vec<4, T> GouraudFragment(const T* varyings) {
  return {varyings[0], varyings[1], varyings[2], T(1)};
}

class GouraudModel final : public ShaderModel {
 public:
  explicit GouraudModel(const GouraudUniforms<double>& uniforms)
      : uniforms_(uniforms),
        bands_{AsInterval(uniforms.transforms), AsInterval(uniforms.ambient)} {}

  std::string_view name() const override { return kGouraudModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    const EyeSpaceVertex<double> eye = GouraudVertex(uniforms_, in, varyings_out);
    return uniforms_.transforms.projection * eye.position;
  }

  glm::dvec4 Fragment(const double* varyings) const override { return GouraudFragment(varyings); }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    GouraudVertex(bands_, in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* /*log*/) const override {
    return GouraudFragment(varyings);
  }

 private:
  GouraudUniforms<double> uniforms_;
  GouraudUniforms<Interval> bands_;  // the same uniforms as interval points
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
  return std::make_unique<GouraudModel>(GouraudUniforms<double>{
      .transforms = {.model_view = model_view,
                     .projection = projection,
                     .normal_transform = normal_transform,
                     .light_position = light_position,
                     .material = material},
      .ambient = ambient,
  });
}

}  // namespace shadecheck::reference::legacy
