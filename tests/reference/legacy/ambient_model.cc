#include "tests/reference/legacy/ambient_model.h"

#include <vector>

#include "reference/lighting.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {
namespace {

/// ambient.frag's body: the surface colour (all four channels) times the ambient light, saturated.
template <typename T>
glm::vec<4, T> ShadeAmbient(const glm::vec<4, T>& color, const glm::vec<4, T>& ambient) {
  return Saturate(Modulate(color, ambient));
}

/// ambient.vert for `in`: writes the colour.
template <typename T>
void AmbientVertex(const Vertex& in, T* varyings_out) {
  for (int i = 0; i < kAmbientVaryingCount; ++i) varyings_out[i] = T(in.color[i]);
}

/// ambient.frag on the interpolated colour.
template <typename T>
glm::vec<4, T> AmbientFragment(const glm::vec<4, T>& ambient, const T* varyings) {
  const glm::vec<4, T> color(varyings[0], varyings[1], varyings[2], varyings[3]);
  return ShadeAmbient(color, ambient);
}

class AmbientModel final : public ShaderModel {
 public:
  AmbientModel(const glm::dmat4& mvp, const glm::dvec4& ambient)
      : mvp_(mvp), ambient_(ambient), ambient_band_(AsInterval(ambient)) {}

  std::string_view name() const override { return kAmbientModelName; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    AmbientVertex(in, varyings_out);
    return mvp_ * glm::dvec4(in.position);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return AmbientFragment(ambient_, varyings);
  }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    AmbientVertex(in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* /*log*/) const override {
    return AmbientFragment(ambient_band_, varyings);
  }

 private:
  glm::dmat4 mvp_;
  glm::dvec4 ambient_;
  glm::vec<4, Interval> ambient_band_;  // Ambient as an interval point
  std::vector<Interpolation> varyings_ =
      std::vector<Interpolation>(kAmbientVaryingCount, Interpolation::kSmooth);
};

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakeAmbientModel(const ValueMap& uniforms,
                                                      const ModelOptions& options) {
  UniformReader in(kAmbientModelName, uniforms, options);
  const glm::dmat4 mvp = in.Mat4("MVPMatrix");
  const glm::dvec4 ambient = in.Vec4("Ambient");
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<AmbientModel>(mvp, ambient);
}

}  // namespace shadecheck::reference::legacy
