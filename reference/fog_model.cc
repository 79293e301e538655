#include "reference/fog_model.h"

#include <optional>
#include <vector>

#include "reference/lighting.h"
#include "reference/uniform_reader.h"

namespace shadecheck::reference {
namespace {

/// Offset of the fog position in the varyings, after the four colour channels.
constexpr int kFogPositionVarying = 4;

/// The model and model-view transforms of fog_space "eye".
struct EyeSpace {
  glm::dmat4 model;
  glm::dmat4 model_view;
};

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

class FogModel final : public ShaderModel {
 public:
  FogModel(const glm::dmat4& view_projection, int enable_fog, const glm::dvec4& fog_color,
           const std::optional<EyeSpace>& eye_space)
      : view_projection_(view_projection),
        enable_fog_(enable_fog),
        fog_color_(fog_color),
        eye_space_(eye_space) {}

  std::string_view name() const override { return kFogModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    for (int i = 0; i < kFogPositionVarying; ++i) varyings_out[i] = in.color[i];
    const glm::dvec4 position(in.position);
    const glm::dvec4 ptloc = view_projection_ * position;
    const glm::dvec4 fog_position = eye_space_
                                        ? glm::dvec4(glm::dvec3(eye_space_->model_view * position),
                                                     (eye_space_->model * position).y)
                                        : ptloc;
    for (int i = 0; i < 4; ++i) varyings_out[kFogPositionVarying + i] = fog_position[i];
    return ptloc;
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    const glm::dvec4 color(varyings[0], varyings[1], varyings[2], varyings[3]);
    const glm::dvec4 fog_position(varyings[kFogPositionVarying], varyings[kFogPositionVarying + 1],
                                  varyings[kFogPositionVarying + 2],
                                  varyings[kFogPositionVarying + 3]);
    return ShadeFog(enable_fog_, fog_color_, eye_space_.has_value(), color, fog_position);
  }

 private:
  glm::dmat4 view_projection_;
  int enable_fog_;
  glm::dvec4 fog_color_;
  std::optional<EyeSpace> eye_space_;  // set: fog measured in eye and world space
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
  std::optional<EyeSpace> eye_space;
  if (eye) {
    eye_space =
        EyeSpace{.model = in.Mat4("scene.model"), .model_view = in.Mat4("scene.model_view")};
  }
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<FogModel>(view_projection, enable_fog, fog_color, eye_space);
}

}  // namespace shadecheck::reference
