#include "tests/reference/legacy/local_light_model.h"

#include <optional>
#include <string>
#include <vector>

namespace shadecheck::reference::legacy {
namespace {

// The AsInterval overloads of lighting.h and the shared headers, beside this file's own.
using reference::AsInterval;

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

/// The cone as interval points.
SpotCone<Interval> AsInterval(const SpotCone<double>& cone) {
  return {
      .direction = AsInterval(cone.direction),
      .cos_cutoff = AsInterval(cone.cos_cutoff),
      .exponent = AsInterval(cone.exponent),
  };
}

/// The uniforms of point.{vert,frag} and spot.{vert,frag} the varyings and fragments depend on,
/// as T (MVPMatrix, for gl_Position only, is kept apart in double).
template <typename T>
struct LocalLightUniforms {
  glm::mat<4, 4, T> model_view;
  glm::mat<3, 3, T> normal_matrix;
  PointLightMaterial<T> material;
  PointLight<T> light;
  std::optional<SpotCone<T>> cone;
};

/// The uniforms as interval points.
LocalLightUniforms<Interval> AsInterval(const LocalLightUniforms<double>& uniforms) {
  std::optional<SpotCone<Interval>> cone;
  if (uniforms.cone) cone = AsInterval(*uniforms.cone);
  return {
      .model_view = AsInterval(uniforms.model_view),
      .normal_matrix = AsInterval(uniforms.normal_matrix),
      .material = AsInterval(uniforms.material),
      .light = AsInterval(uniforms.light),
      .cone = cone,
  };
}

/// point.frag's body, or spot.frag's with `cone`, at eye-space `position`. As the shaders write
/// it the interpolated normal is used as is; `renormalize_normal` renormalises it first.
template <typename T>
glm::vec<4, T> ShadeLocalLight(const PointLightMaterial<T>& material, const PointLight<T>& light,
                               const std::optional<SpotCone<T>>& cone, bool renormalize_normal,
                               EffectSet effects, const glm::vec<4, T>& color, const glm::vec<3, T>& interpolated,
                               const glm::vec<4, T>& position, SelectLog* log) {
  LightVectors<T> vectors = PointLightVectors(light, glm::vec<3, T>(position), effects);
  if (cone && effects.Has(Effect::kSpotCone) && effects.Has(Effect::kDiffuse)) {
    const T spot_cos = DotWithUnit(-cone->direction, vectors.to_light, vectors.direction);
    vectors.attenuation =
        SpotAttenuation(vectors.attenuation, spot_cos, cone->cos_cutoff, cone->exponent, log);
  }
  const glm::vec<3, T> normal = renormalize_normal ? Normalize(interpolated) : interpolated;
  // The cone's factor rides on the attenuation: multiplied in with the cone even where the
  // distance attenuation itself is absent (then the factor alone).
  return ShadePointLight(material, vectors, color, normal,
                         cone ? EffectSet(effects).Add(Effect::kAttenuation) : effects, log);
}

/// point.vert / spot.vert for `in`: writes the colour, the normalised eye-space normal and the
/// eye-space position.
template <typename T>
void LocalLightVertex(const LocalLightUniforms<T>& uniforms, const Vertex& in, T* varyings_out) {
  for (int i = 0; i < kNormalVarying; ++i) varyings_out[i] = T(in.color[i]);
  const glm::vec<3, T> transformed = MatVec(uniforms.normal_matrix, glm::vec<3, T>(in.normal));
  const glm::vec<3, T> normal = Normalize(transformed);
  for (int i = 0; i < 3; ++i) varyings_out[kNormalVarying + i] = normal[i];
  const glm::vec<4, T> position = MatVec(uniforms.model_view, glm::vec<4, T>(in.position));
  for (int i = 0; i < 4; ++i) varyings_out[kPositionVarying + i] = position[i];
}

/// point.frag / spot.frag on the interpolated colour, normal and position.
template <typename T>
glm::vec<4, T> LocalLightFragment(const LocalLightUniforms<T>& uniforms, bool renormalize_normal,
                                  EffectSet effects, const T* varyings,
                                  SelectLog* log = nullptr) {
  const glm::vec<4, T> color(varyings[0], varyings[1], varyings[2], varyings[3]);
  const glm::vec<3, T> normal(varyings[kNormalVarying], varyings[kNormalVarying + 1],
                              varyings[kNormalVarying + 2]);
  const glm::vec<4, T> position(varyings[kPositionVarying], varyings[kPositionVarying + 1],
                                varyings[kPositionVarying + 2], varyings[kPositionVarying + 3]);
  return ShadeLocalLight(uniforms.material, uniforms.light, uniforms.cone, renormalize_normal,
                         effects, color, normal, position, log);
}

class LocalLightModel final : public ShaderModel {
 public:
  LocalLightModel(std::string_view name, const glm::dmat4& mvp,
                  const LocalLightUniforms<double>& uniforms, bool renormalize_normal,
                  EffectSet effects)
      : name_(name),
        mvp_(mvp),
        uniforms_(uniforms),
        bands_(AsInterval(uniforms)),
        renormalize_normal_(renormalize_normal),
        effects_(effects) {}

  std::string_view name() const override { return name_; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    LocalLightVertex(uniforms_, in, varyings_out);
    return mvp_ * glm::dvec4(in.position);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return LocalLightFragment(uniforms_, renormalize_normal_, effects_, varyings);
  }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    LocalLightVertex(bands_, in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* log) const override {
    return LocalLightFragment(bands_, renormalize_normal_, effects_, varyings, log);
  }

 private:
  std::string name_;
  glm::dmat4 mvp_;
  LocalLightUniforms<double> uniforms_;
  LocalLightUniforms<Interval> bands_;  // the same uniforms as interval points
  bool renormalize_normal_;
  EffectSet effects_;  // the terms simulated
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
  const EffectSet effects = in.Effects();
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
  return std::make_unique<LocalLightModel>(name, mvp,
                                           LocalLightUniforms<double>{
                                               .model_view = model_view,
                                               .normal_matrix = normal_matrix,
                                               .material = material,
                                               .light = light,
                                               .cone = cone,
                                           },
                                           renormalize_normal, effects);
}

}  // namespace shadecheck::reference::legacy
