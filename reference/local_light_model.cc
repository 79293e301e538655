#include "reference/local_light_model.h"

#include <optional>
#include <string>
#include <vector>

namespace shadecheck::reference {
namespace {

/// Offsets in the varyings: Color at 0, Normal after it, Position after that.
constexpr int kNormalVarying = 4;
constexpr int kPositionVarying = 7;

/// spot.frag's cone.
template <typename T>
struct SpotCone {
  glm::vec<3, T> direction;  // ConeDirection, the axis from the light outward
  T cos_cutoff;              // SpotCosCutoff
  T exponent;                // SpotExponent
};

/// point.frag's body, or spot.frag's with `cone`, at eye-space `position`. As the shaders write
/// it the interpolated normal is used as is; `renormalize_normal` renormalises it first.
template <typename T>
glm::vec<4, T> ShadeLocalLight(const PointLightMaterial<T>& material, const PointLight<T>& light,
                               const std::optional<SpotCone<T>>& cone, bool renormalize_normal,
                               const glm::vec<4, T>& color, const glm::vec<3, T>& interpolated,
                               const glm::vec<4, T>& position) {
  LightVectors<T> vectors = PointLightVectors(light, glm::vec<3, T>(position));
  if (cone) {
    const T spot_cos = Dot(vectors.direction, -cone->direction);
    vectors.attenuation =
        SpotAttenuation(vectors.attenuation, spot_cos, cone->cos_cutoff, cone->exponent);
  }
  const glm::vec<3, T> normal = renormalize_normal ? Normalize(interpolated) : interpolated;
  return ShadePointLight(material, vectors, color, normal);
}

class LocalLightModel final : public ShaderModel {
 public:
  LocalLightModel(std::string_view name, const glm::dmat4& mvp, const glm::dmat4& model_view,
                  const glm::dmat3& normal_matrix, const PointLightMaterial<double>& material,
                  const PointLight<double>& light, const std::optional<SpotCone<double>>& cone,
                  bool renormalize_normal)
      : name_(name),
        mvp_(mvp),
        model_view_(model_view),
        normal_matrix_(normal_matrix),
        material_(material),
        light_(light),
        cone_(cone),
        renormalize_normal_(renormalize_normal) {}

  std::string_view name() const override { return name_; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    for (int i = 0; i < kNormalVarying; ++i) varyings_out[i] = in.color[i];
    const glm::dvec3 normal = Normalize(normal_matrix_ * glm::dvec3(in.normal));
    for (int i = 0; i < 3; ++i) varyings_out[kNormalVarying + i] = normal[i];
    const glm::dvec4 position = model_view_ * glm::dvec4(in.position);
    for (int i = 0; i < 4; ++i) varyings_out[kPositionVarying + i] = position[i];
    return mvp_ * glm::dvec4(in.position);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    const glm::dvec4 color(varyings[0], varyings[1], varyings[2], varyings[3]);
    const glm::dvec3 normal(varyings[kNormalVarying], varyings[kNormalVarying + 1],
                            varyings[kNormalVarying + 2]);
    const glm::dvec4 position(varyings[kPositionVarying], varyings[kPositionVarying + 1],
                              varyings[kPositionVarying + 2], varyings[kPositionVarying + 3]);
    return ShadeLocalLight(material_, light_, cone_, renormalize_normal_, color, normal, position);
  }

 private:
  std::string name_;
  glm::dmat4 mvp_;
  glm::dmat4 model_view_;
  glm::dmat3 normal_matrix_;
  PointLightMaterial<double> material_;
  PointLight<double> light_;
  std::optional<SpotCone<double>> cone_;
  bool renormalize_normal_;
  std::vector<Interpolation> varyings_ =
      std::vector<Interpolation>(kLocalLightVaryingCount, Interpolation::kSmooth);
};

}  // namespace

PointLightMaterial<double> ReadPointLightMaterial(UniformReader& in) {
  return {
      .ambient = in.Vec3("Ambient"),
      .light_color = in.Vec3("LightColor"),
      .shininess = in.Float("Shininess"),
      .strength = in.Float("Strength"),
  };
}

PointLight<double> ReadPointLight(UniformReader& in) {
  return {
      .position = in.Vec3("LightPosition"),
      .eye_direction = in.Vec3("EyeDirection"),
      .constant_attenuation = in.Float("ConstantAttenuation"),
      .linear_attenuation = in.Float("LinearAttenuation"),
      .quadratic_attenuation = in.Float("QuadraticAttenuation"),
  };
}

Result<std::unique_ptr<ShaderModel>> MakeLocalLightModel(std::string_view name, bool spot,
                                                         const ValueMap& uniforms,
                                                         const ModelOptions& options) {
  UniformReader in(name, uniforms, options);
  const bool renormalize_normal = in.Flag("renormalize_normal");
  const glm::dmat4 mvp = in.Mat4("MVPMatrix");
  const glm::dmat4 model_view = in.Mat4("MVMatrix");
  const glm::dmat3 normal_matrix = in.Mat3("NormalMatrix");
  const PointLightMaterial<double> material = ReadPointLightMaterial(in);
  const PointLight<double> light = ReadPointLight(in);
  std::optional<SpotCone<double>> cone;
  if (spot) {
    cone = SpotCone<double>{
        .direction = in.Vec3("ConeDirection"),
        .cos_cutoff = in.Float("SpotCosCutoff"),
        .exponent = in.Float("SpotExponent"),
    };
  }
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<LocalLightModel>(name, mvp, model_view, normal_matrix, material, light,
                                           cone, renormalize_normal);
}

}  // namespace shadecheck::reference
