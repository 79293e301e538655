#include "tests/reference/legacy/fog_model.h"

#include <optional>
#include <vector>

#include "reference/lighting.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {
namespace {

// The AsInterval overloads of lighting.h and the shared headers, beside this file's own.
using reference::AsInterval;

/// Offset of the fog position in the varyings, after the four colour channels.
constexpr int kFogPositionVarying = 4;

/// The model and model-view transforms of fog_space "eye".
template <typename T>
struct EyeSpace {
  glm::mat<4, 4, T> model;
  glm::mat<4, 4, T> model_view;
};

/// The uniforms and scene quantities of fog.{vert,frag}, as T.
template <typename T>
struct FogUniforms {
  glm::mat<4, 4, T> view_projection;
  int enable_fog;  // an int uniform, compared exactly
  glm::vec<4, T> fog_color;
  std::optional<EyeSpace<T>> eye_space;  // set: fog measured in eye and world space
  bool fog = true;                       // the fog effect is simulated
};

/// The uniforms as interval points.
FogUniforms<Interval> AsInterval(const FogUniforms<double>& uniforms) {
  std::optional<EyeSpace<Interval>> eye_space;
  if (uniforms.eye_space) {
    eye_space = EyeSpace<Interval>{.model = AsInterval(uniforms.eye_space->model),
                                   .model_view = AsInterval(uniforms.eye_space->model_view)};
  }
  return {
      .view_projection = AsInterval(uniforms.view_projection),
      .enable_fog = uniforms.enable_fog,
      .fog_color = AsInterval(uniforms.fog_color),
      .eye_space = eye_space,
      .fog = uniforms.fog,
  };
}

/// fog.frag's main(): fog(Color) where enable_fog == 1, else Color. fog() takes `distance` and
/// `height` from the fog position, clip-space ptloc (|ptloc.z|, GLSL's length of a float, and
/// ptloc.y) or, with `eye_space`, eye-space xyz and world height w (the length of xyz, and w).
template <typename T>
glm::vec<4, T> ShadeFog(int enable_fog, const glm::vec<4, T>& fog_color, bool eye_space,
                        const glm::vec<4, T>& color, const glm::vec<4, T>& fog_position) {
  using std::abs;
  if (enable_fog != 1) return color;
  const T distance = eye_space ? Length(glm::vec<3, T>(fog_position)) : abs(fog_position.z);
  const T height = eye_space ? fog_position.w : fog_position.y;
  return Fog(color, fog_color, distance, height);
}

/// fog.vert for `in`: writes the colour and the fog position, returns ptloc (gl_Position).
template <typename T>
glm::vec<4, T> FogVertex(const FogUniforms<T>& uniforms, const Vertex& in, T* varyings_out) {
  for (int i = 0; i < kFogPositionVarying; ++i) varyings_out[i] = T(in.color[i]);
  const glm::vec<4, T> position(in.position);
  const glm::vec<4, T> ptloc = MatVec(uniforms.view_projection, position);
  const std::optional<EyeSpace<T>>& eye_space = uniforms.eye_space;
  const glm::vec<4, T> fog_position =
      eye_space ? glm::vec<4, T>(glm::vec<3, T>(MatVec(eye_space->model_view, position)),
                                 MatVec(eye_space->model, position).y)
                : ptloc;
  for (int i = 0; i < 4; ++i) varyings_out[kFogPositionVarying + i] = fog_position[i];
  return ptloc;
}

/// fog.frag on the interpolated colour and fog position.
template <typename T>
glm::vec<4, T> FogFragment(const FogUniforms<T>& uniforms, const T* varyings) {
  const glm::vec<4, T> color(varyings[0], varyings[1], varyings[2], varyings[3]);
  const glm::vec<4, T> fog_position(
      varyings[kFogPositionVarying], varyings[kFogPositionVarying + 1],
      varyings[kFogPositionVarying + 2], varyings[kFogPositionVarying + 3]);
  // Without the fog effect the set-up gives enable_fog 0: the shader passes the colour through.
  return ShadeFog(uniforms.fog ? uniforms.enable_fog : 0, uniforms.fog_color,
                  uniforms.eye_space.has_value(), color, fog_position);
}

class FogModel final : public ShaderModel {
 public:
  explicit FogModel(const FogUniforms<double>& uniforms)
      : uniforms_(uniforms), bands_(AsInterval(uniforms)) {}

  std::string_view name() const override { return kFogModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    return FogVertex(uniforms_, in, varyings_out);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return FogFragment(uniforms_, varyings);
  }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    FogVertex(bands_, in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* /*log*/) const override {
    return FogFragment(bands_, varyings);
  }

 private:
  FogUniforms<double> uniforms_;
  FogUniforms<Interval> bands_;  // the same uniforms as interval points
  std::vector<Interpolation> varyings_ =
      std::vector<Interpolation>(kFogVaryingCount, Interpolation::kSmooth);
};

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakeFogModel(const ValueMap& uniforms,
                                                  const ModelOptions& options) {
  UniformReader in(kFogModelName, uniforms, options);
  const bool eye = in.Choice("fog_space", {"clip", "eye"}) == 1;
  const glm::dmat4 view_projection = in.Mat4("VP");
  const int enable_fog = in.Int("enable_fog");
  const glm::dvec4 fog_color = in.Vec4("fog_color");
  std::optional<EyeSpace<double>> eye_space;
  if (eye) {
    eye_space = EyeSpace<double>{.model = in.Mat4("scene.model"),
                                 .model_view = in.Mat4("scene.model_view")};
  }
  const bool fog = in.Effects().Has(Effect::kFog);
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<FogModel>(FogUniforms<double>{
      .view_projection = view_projection,
      .enable_fog = enable_fog,
      .fog_color = fog_color,
      .eye_space = eye_space,
      .fog = fog,
  });
}

}  // namespace shadecheck::reference::legacy
