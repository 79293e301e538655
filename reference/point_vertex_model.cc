#include "reference/point_vertex_model.h"

#include <optional>
#include <vector>

#include "reference/local_light_model.h"
#include "reference/uniform_reader.h"

namespace shadecheck::reference {
namespace {

/// Offsets in the varyings: Color at 0, then Normal, LightDirection, HalfVector, Attenuation.
constexpr int kNormalVarying = 4;
constexpr int kLightDirectionVarying = 7;
constexpr int kHalfVectorVarying = 10;
constexpr int kAttenuationVarying = 13;

/// The three components at `varyings[offset]`.
glm::dvec3 Vec3At(const double* varyings, int offset) {
  return {varyings[offset], varyings[offset + 1], varyings[offset + 2]};
}

class PointVertexModel final : public ShaderModel {
 public:
  PointVertexModel(const glm::dmat4& mvp, const glm::dmat3& normal_matrix,
                   const PointLight<double>& light, const PointLightMaterial<double>& material,
                   const std::optional<glm::dmat4>& model_view)
      : mvp_(mvp),
        normal_matrix_(normal_matrix),
        light_(light),
        material_(material),
        model_view_(model_view) {}

  std::string_view name() const override { return kPointVertexModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    for (int i = 0; i < kNormalVarying; ++i) varyings_out[i] = in.color[i];
    const glm::dvec3 normal = Normalize(normal_matrix_ * glm::dvec3(in.normal));
    // The shader subtracts vec3(VertexPosition), an object-space point, from the eye-space
    // LightPosition; with a model-view given, the eye-space position instead.
    const glm::dvec4 position = glm::dvec4(in.position);
    const glm::dvec3 surface =
        model_view_ ? glm::dvec3(*model_view_ * position) : glm::dvec3(position);
    const LightVectors<double> light = PointLightVectors(light_, surface);
    for (int i = 0; i < 3; ++i) {
      varyings_out[kNormalVarying + i] = normal[i];
      varyings_out[kLightDirectionVarying + i] = light.direction[i];
      varyings_out[kHalfVectorVarying + i] = light.half_vector[i];
    }
    varyings_out[kAttenuationVarying] = light.attenuation;
    return mvp_ * position;
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    const glm::dvec4 color(varyings[0], varyings[1], varyings[2], varyings[3]);
    const LightVectors<double> light{
        .direction = Vec3At(varyings, kLightDirectionVarying),
        .half_vector = Vec3At(varyings, kHalfVectorVarying),
        .attenuation = varyings[kAttenuationVarying],
    };
    return ShadePointLight(material_, light, color, Vec3At(varyings, kNormalVarying));
  }

 private:
  glm::dmat4 mvp_;
  glm::dmat3 normal_matrix_;
  PointLight<double> light_;
  PointLightMaterial<double> material_;
  std::optional<glm::dmat4> model_view_;  // set: the light vector from the eye-space position
  std::vector<Interpolation> varyings_ =
      std::vector<Interpolation>(kPointVertexVaryingCount, Interpolation::kSmooth);
};

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakePointVertexModel(const ValueMap& uniforms,
                                                          const ModelOptions& options) {
  UniformReader in(kPointVertexModelName, uniforms, options);
  const bool from_eye_position =
      in.Choice("light_vector_from", {"object_position", "eye_position"}) == 1;
  const glm::dmat4 mvp = in.Mat4("MVPMatrix");
  const glm::dmat3 normal_matrix = in.Mat3("NormalMatrix");
  const PointLight<double> light = ReadPointLight(in);
  const PointLightMaterial<double> material = ReadPointLightMaterial(in);
  std::optional<glm::dmat4> model_view;
  if (from_eye_position) model_view = in.Mat4("scene.model_view");
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<PointVertexModel>(mvp, normal_matrix, light, material, model_view);
}

}  // namespace shadecheck::reference
