#include "tests/reference/legacy/directional_model.h"

#include <vector>

#include "reference/lighting.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {
namespace {

// The AsInterval overloads of lighting.h and the shared headers, beside this file's own.
using reference::AsInterval;

/// Offset of the normal in the varyings, after the four colour channels.
constexpr int kNormalVarying = 4;

/// The fragment stage's uniforms.
template <typename T>
struct DirectionalLight {
  glm::vec<3, T> ambient;
  glm::vec<3, T> light_color;
  glm::vec<3, T> light_direction;  // toward the light, eye space
  glm::vec<3, T> half_vector;
  T shininess;
  T strength;
};

/// The light as interval points.
DirectionalLight<Interval> AsInterval(const DirectionalLight<double>& light) {
  return {
      .ambient = AsInterval(light.ambient),
      .light_color = AsInterval(light.light_color),
      .light_direction = AsInterval(light.light_direction),
      .half_vector = AsInterval(light.half_vector),
      .shininess = AsInterval(light.shininess),
      .strength = AsInterval(light.strength),
  };
}

/// Where the model leaves the shader's literal semantics for the intended lighting.
struct DirectionalSwitches {
  bool renormalize_normal = false;       // renormalise the interpolated normal
  bool gate_specular = false;            // no specular where the diffuse is 0
  EffectSet effects = EffectSet::All();  // the terms simulated
};

/// directional.frag's body, in its order of operations. As the shader writes it (all switches
/// off) the normal is used as interpolated (not renormalised), the specular term is not gated
/// by the diffuse one; alpha passes through. `log` counts and forces the gate (GateSpecular).
template <typename T>
glm::vec<4, T> ShadeDirectional(const DirectionalLight<T>& light,
                                const DirectionalSwitches& switches, const glm::vec<4, T>& color,
                                const glm::vec<3, T>& interpolated, SelectLog* log) {
  const glm::vec<3, T> normal =
      switches.renormalize_normal ? Normalize(interpolated) : interpolated;
  const EffectSet& effects = switches.effects;
  const glm::vec<3, T> to_light = light.light_direction;
  glm::vec<3, T> scattered(T(0));
  bool started = false;
  if (effects.Has(Effect::kAmbient)) {
    AddTerm(scattered, started, AmbientTerm(light.ambient));
  }
  T diffuse = T(0);
  if (effects.Has(Effect::kDiffuse)) {
    diffuse = LambertDiffuse(normal, to_light);
    AddTerm(scattered, started, light.light_color * diffuse);
  }
  glm::vec<3, T> rgb = Modulate(glm::vec<3, T>(color), scattered);
  if (effects.Has(Effect::kSpecular)) {
    T specular = BlinnPhongSpecular(normal, light.half_vector, light.shininess);
    if (switches.gate_specular) specular = GateSpecular(diffuse, specular, log);
    rgb = rgb + light.light_color * specular * light.strength;
  }
  if (effects.Has(Effect::kSaturation)) rgb = Saturate(rgb);
  return glm::vec<4, T>(rgb, color.w);
}

/// directional.vert for `in`: writes the colour and the normalised eye-space normal.
template <typename T>
void DirectionalVertex(const glm::mat<3, 3, T>& normal_matrix, const Vertex& in, T* varyings_out) {
  for (int i = 0; i < kNormalVarying; ++i) varyings_out[i] = T(in.color[i]);
  const glm::vec<3, T> transformed = MatVec(normal_matrix, glm::vec<3, T>(in.normal));
  const glm::vec<3, T> normal = Normalize(transformed);
  for (int i = 0; i < 3; ++i) varyings_out[kNormalVarying + i] = normal[i];
}

/// directional.frag on the interpolated colour and normal.
template <typename T>
glm::vec<4, T> DirectionalFragment(const DirectionalLight<T>& light,
                                   const DirectionalSwitches& switches, const T* varyings,
                                   SelectLog* log = nullptr) {
  const glm::vec<4, T> color(varyings[0], varyings[1], varyings[2], varyings[3]);
  const glm::vec<3, T> normal(varyings[kNormalVarying], varyings[kNormalVarying + 1],
                              varyings[kNormalVarying + 2]);
  return ShadeDirectional(light, switches, color, normal, log);
}

class DirectionalModel final : public ShaderModel {
 public:
  DirectionalModel(const glm::dmat4& mvp, const glm::dmat3& normal_matrix,
                   const DirectionalLight<double>& light, const DirectionalSwitches& switches)
      : mvp_(mvp),
        normal_matrix_(normal_matrix),
        light_(light),
        normal_matrix_band_(AsInterval(normal_matrix)),
        light_band_(AsInterval(light)),
        switches_(switches) {}

  std::string_view name() const override { return kDirectionalModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    DirectionalVertex(normal_matrix_, in, varyings_out);
    return mvp_ * glm::dvec4(in.position);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return DirectionalFragment(light_, switches_, varyings);
  }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    DirectionalVertex(normal_matrix_band_, in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* log) const override {
    return DirectionalFragment(light_band_, switches_, varyings, log);
  }

 private:
  glm::dmat4 mvp_;
  glm::dmat3 normal_matrix_;
  DirectionalLight<double> light_;
  glm::mat<3, 3, Interval> normal_matrix_band_;  // the uniforms as interval points
  DirectionalLight<Interval> light_band_;
  DirectionalSwitches switches_;
  std::vector<Interpolation> varyings_ =
      std::vector<Interpolation>(kDirectionalVaryingCount, Interpolation::kSmooth);
};

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakeDirectionalModel(const ValueMap& uniforms,
                                                          const ModelOptions& options) {
  UniformReader in(kDirectionalModelName, uniforms, options);
  const DirectionalSwitches switches{
      .renormalize_normal = in.Flag("renormalize_normal"),
      .gate_specular = in.Flag("gate_specular"),
      .effects = in.Effects(),
  };
  const glm::dmat4 mvp = in.Mat4("MVPMatrix");
  const glm::dmat3 normal_matrix = in.Mat3("NormalMatrix");
  const DirectionalLight<double> light{
      .ambient = in.Vec3("Ambient"),
      .light_color = in.Vec3("LightColor"),
      .light_direction = in.Vec3("LightDirection"),
      .half_vector = in.Vec3("HalfVector"),
      .shininess = in.Float("Shininess"),
      .strength = in.Float("Strength"),
  };
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<DirectionalModel>(mvp, normal_matrix, light, switches);
}

}  // namespace shadecheck::reference::legacy
