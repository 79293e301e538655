#include "reference/vertex_colour_model.h"

#include <string>
#include <vector>

#include "reference/uniform_reader.h"

namespace shadecheck::reference {
namespace {

class VertexColourModel final : public ShaderModel {
 public:
  VertexColourModel(std::string_view name, Interpolation interpolation, const glm::dmat4& mvp)
      : name_(name), mvp_(mvp), varyings_(kVertexColourVaryingCount, interpolation) {}

  std::string_view name() const override { return name_; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    for (int i = 0; i < kVertexColourVaryingCount; ++i) varyings_out[i] = in.color[i];
    return mvp_ * glm::dvec4(in.position);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return {varyings[0], varyings[1], varyings[2], varyings[3]};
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

}  // namespace shadecheck::reference
