#include "tests/reference/legacy/point_vertex_model.h"

#include <optional>
#include <vector>

#include "tests/reference/legacy/local_light_model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {
namespace {

// The AsInterval overloads of lighting.h and the shared headers, beside this file's own.
using reference::AsInterval;

/// Offsets in the varyings: Color at 0, then Normal, LightDirection, HalfVector, Attenuation.
constexpr int kNormalVarying = 4;
constexpr int kLightDirectionVarying = 7;
constexpr int kHalfVectorVarying = 10;
constexpr int kAttenuationVarying = 13;

/// The three components at `varyings[offset]`.
template <typename T>
glm::vec<3, T> Vec3At(const T* varyings, int offset) {
  return {varyings[offset], varyings[offset + 1], varyings[offset + 2]};
}

/// The uniforms the varyings and fragments depend on, as T (MVPMatrix, for gl_Position only, is
/// kept apart in double).
template <typename T>
struct PointVertexUniforms {
  glm::mat<3, 3, T> normal_matrix;
  PointLight<T> light;
  PointLightMaterial<T> material;
  std::optional<glm::mat<4, 4, T>> model_view;  // set: the light vector from the eye position
  EffectSet effects;                            // the terms simulated
};

/// The uniforms as interval points.
PointVertexUniforms<Interval> AsInterval(const PointVertexUniforms<double>& uniforms) {
  std::optional<glm::mat<4, 4, Interval>> model_view;
  if (uniforms.model_view) model_view = AsInterval(*uniforms.model_view);
  return {
      .normal_matrix = AsInterval(uniforms.normal_matrix),
      .light = AsInterval(uniforms.light),
      .material = AsInterval(uniforms.material),
      .model_view = model_view,
      .effects = uniforms.effects,
  };
}

/// point_vertex.vert for `in`: writes the colour, the normalised normal, and the light vectors.
template <typename T>
void PointVertexVertex(const PointVertexUniforms<T>& uniforms, const Vertex& in, T* varyings_out) {
  for (int i = 0; i < kNormalVarying; ++i) varyings_out[i] = T(in.color[i]);
  const glm::vec<3, T> normal =
      Normalize(MatVec(uniforms.normal_matrix, glm::vec<3, T>(in.normal)));
  // The shader subtracts vec3(VertexPosition), an object-space point, from the eye-space
  // LightPosition; with a model-view given, the eye-space position instead.
  const glm::vec<4, T> position(in.position);
  const glm::vec<3, T> surface = uniforms.model_view
                                     ? glm::vec<3, T>(MatVec(*uniforms.model_view, position))
                                     : glm::vec<3, T>(position);
  const LightVectors<T> light = PointLightVectors(uniforms.light, surface, uniforms.effects);
  for (int i = 0; i < 3; ++i) {
    varyings_out[kNormalVarying + i] = normal[i];
    varyings_out[kLightDirectionVarying + i] = light.direction[i];
    varyings_out[kHalfVectorVarying + i] = light.half_vector[i];
  }
  varyings_out[kAttenuationVarying] = light.attenuation;
}

/// point_vertex.frag on the interpolated varyings. The attenuation arrives as a varying: it is
/// multiplied in even where the vertex stage had none to compute (the interpolated 1 is the GPU's
/// too, within the interpolation error).
template <typename T>
glm::vec<4, T> PointVertexFragment(const PointLightMaterial<T>& material, EffectSet effects,
                                   const T* varyings, SelectLog* log = nullptr) {
  const glm::vec<4, T> color(varyings[0], varyings[1], varyings[2], varyings[3]);
  const LightVectors<T> light{
      .direction = Vec3At(varyings, kLightDirectionVarying),
      .half_vector = Vec3At(varyings, kHalfVectorVarying),
      .attenuation = varyings[kAttenuationVarying],
  };
  return ShadePointLight(material, light, color, Vec3At(varyings, kNormalVarying),
                         EffectSet(effects).Add(Effect::kAttenuation), log);
}

class PointVertexModel final : public ShaderModel {
 public:
  PointVertexModel(const glm::dmat4& mvp, const PointVertexUniforms<double>& uniforms)
      : mvp_(mvp), uniforms_(uniforms), bands_(AsInterval(uniforms)) {}

  std::string_view name() const override { return kPointVertexModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    PointVertexVertex(uniforms_, in, varyings_out);
    return mvp_ * glm::dvec4(in.position);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return PointVertexFragment(uniforms_.material, uniforms_.effects, varyings);
  }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    PointVertexVertex(bands_, in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* log) const override {
    return PointVertexFragment(bands_.material, bands_.effects, varyings, log);
  }

 private:
  glm::dmat4 mvp_;
  PointVertexUniforms<double> uniforms_;
  PointVertexUniforms<Interval> bands_;  // the same uniforms as interval points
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
  const EffectSet effects = in.Effects();
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<PointVertexModel>(mvp, PointVertexUniforms<double>{
                                                     .normal_matrix = normal_matrix,
                                                     .light = light,
                                                     .material = material,
                                                     .model_view = model_view,
                                                     .effects = effects,
                                                 });
}

}  // namespace shadecheck::reference::legacy
