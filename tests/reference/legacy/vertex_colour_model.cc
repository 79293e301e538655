#include "tests/reference/legacy/vertex_colour_model.h"

#include <string>
#include <vector>

#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {
namespace {

/// flat.vert / smooth.vert for `in`: writes the colour.
template <typename T>
void VertexColourVertex(const Vertex& in, T* varyings_out) {
  for (int i = 0; i < kVertexColourVaryingCount; ++i) varyings_out[i] = T(in.color[i]);
}

/// flat.frag / smooth.frag: the interpolated colour.
template <typename T>
glm::vec<4, T> VertexColourFragment(const T* varyings) {
  return {varyings[0], varyings[1], varyings[2], varyings[3]};
}

class VertexColourModel final : public ShaderModel {
 public:
  VertexColourModel(std::string_view name, Interpolation interpolation, const glm::dmat4& mvp)
      : name_(name), mvp_(mvp), varyings_(kVertexColourVaryingCount, interpolation) {}

  std::string_view name() const override { return name_; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    VertexColourVertex(in, varyings_out);
    return mvp_ * glm::dvec4(in.position);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return VertexColourFragment(varyings);
  }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    VertexColourVertex(in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* /*log*/) const override {
    return VertexColourFragment(varyings);
  }

 private:
  std::string name_;
  glm::dmat4 mvp_;
  std::vector<Interpolation> varyings_;
};

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakeVertexColourModel(std::string_view name,
                                                           Interpolation interpolation,
                                                           const ValueMap& uniforms,
                                                           const ModelOptions& options) {
  UniformReader in(name, uniforms, options);
  const glm::dmat4 mvp = in.Mat4("MVPMatrix");
  if (in.error()) return std::unexpected(*in.error());
  return std::make_unique<VertexColourModel>(name, interpolation, mvp);
}

}  // namespace shadecheck::reference::legacy
