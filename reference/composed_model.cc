// The composed model: a composition's evaluator (reference/composed_evaluator.h) behind the
// ShaderModel interface, in double, in lanes of doubles and in intervals.
#include "reference/composed_model.h"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reference/composed_evaluator.h"
#include "reference/lanes.h"
#include "reference/uniform_reader.h"

namespace shadecheck::reference {
namespace {

using namespace composed;  // NOLINT(google-build-using-namespace): this file is its client

/// The most varyings FragmentLanesKernel takes (the parts write at most 31).
constexpr std::size_t kMaxLaneVaryings = 64;

/// The fragment stage of `values` on `count` pixels (pixel i's varyings at
/// `varyings + i * stride`, `varying_count` each) into `out`, kLanes at a time; a last, partial
/// pass repeats its last pixel in the lanes beyond it. Everything the evaluation calls is inlined
/// (flatten) into this one function, which GCC compiles twice, for the baseline and for AVX2
/// (target_clones), and calls the clone the machine runs at load time: the lanes' operations are
/// then single 256-bit instructions where AVX2 is there, and the binary still runs where not.
SHADECHECK_LANES_KERNEL void FragmentLanesKernel(const Evaluator<Lanes>& values,
                                                 std::size_t varying_count, const double* varyings,
                                                 std::size_t stride, std::size_t count,
                                                 glm::dvec4* out) {
  static_assert(kLanes == 4);
  Lanes in[kMaxLaneVaryings];
  for (std::size_t first = 0; first < count; first += kLanes) {
    const std::size_t last = std::min(count, first + kLanes) - 1;
    const double* pixel[kLanes];
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      pixel[lane] = varyings + std::min(first + lane, last) * stride;
    }
    // Built in registers: four scalar stores read back as one vector would stall each load.
    for (std::size_t k = 0; k < varying_count; ++k) {
      in[k] = Lanes(LaneDoubles{pixel[0][k], pixel[1][k], pixel[2][k], pixel[3][k]});
    }
    const glm::vec<4, Lanes> colour = values.Fragment(in, nullptr);
    for (std::size_t lane = 0; first + lane <= last; ++lane) {
      out[first + lane] = {colour.x[lane], colour.y[lane], colour.z[lane], colour.w[lane]};
    }
  }
}

class ComposedModel final : public ShaderModel {
 public:
  ComposedModel(Composition composition, const glm::dmat4& mvp, const glm::dmat4& projection,
                const ComposedUniforms<double>& uniforms, EffectSet effects)
      : composition_(std::move(composition)),
        mvp_(mvp),
        projection_(projection),
        uniforms_(uniforms),
        bands_(AsInterval(uniforms)),
        lanes_(AsLanes(uniforms)),
        layout_(composition_),
        effects_(effects),
        varyings_(static_cast<std::size_t>(layout_.count), composition_.interpolation),
        values_(composition_, uniforms_, layout_, effects_),
        band_values_(composition_, bands_, layout_, effects_),
        lane_values_(composition_, lanes_, layout_, effects_) {}

  std::string_view name() const override { return composition_.name; }

  const std::vector<Interpolation>& varyings() const override { return varyings_; }

  glm::dvec4 Vertex(const shadecheck::Vertex& in, double* varyings_out) const override {
    const glm::dvec4 eye = values_.Vertex(in, varyings_out);
    if (composition_.mvp.empty()) return projection_ * eye;
    return mvp_ * glm::dvec4(in.position);
  }

  glm::dvec4 Fragment(const double* varyings) const override {
    return values_.Fragment(varyings, nullptr);
  }

  std::uint8_t Regions(const double* varyings) const override {
    std::uint8_t regions = kShadedRegion;
    values_.Fragment(varyings, nullptr, &regions);
    return regions;
  }

  void FragmentLanes(const double* varyings, std::size_t stride, std::size_t count,
                     glm::dvec4* out) const override {
    if (varyings_.size() > kMaxLaneVaryings) {
      ShaderModel::FragmentLanes(varyings, stride, count, out);
      return;
    }
    FragmentLanesKernel(lane_values_, varyings_.size(), varyings, stride, count, out);
  }

  void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const override {
    band_values_.Vertex(in, varyings_out);
  }

  IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* log) const override {
    return band_values_.Fragment(varyings, log);
  }

 private:
  Composition composition_;
  glm::dmat4 mvp_;
  glm::dmat4 projection_;
  ComposedUniforms<double> uniforms_;
  ComposedUniforms<Interval> bands_;  // the same uniforms as interval points
  ComposedUniforms<Lanes> lanes_;     // and in every lane
  VaryingLayout layout_;
  EffectSet effects_;  // the terms simulated
  std::vector<Interpolation> varyings_;
  Evaluator<double> values_;  // on the members above
  Evaluator<Interval> band_values_;
  Evaluator<Lanes> lane_values_;
};

}  // namespace

namespace composed {
namespace {

/// A float operand: its constant, or its uniform's value.
double Read(UniformReader& in, const FloatOperand& f) {
  return f.constant ? *f.constant : in.Float(f.uniform);
}

/// Reads the uniforms the composition names.
ComposedUniforms<double> ReadUniforms(const Composition& c, UniformReader& in) {
  ComposedUniforms<double> u;
  const bool lit = c.lit();
  if (ReadsModelView(c)) u.model_view = in.Mat4(c.space == Space::kWorld ? c.model : c.model_view);
  if (lit) {
    switch (c.normal.transform) {
      case NormalMatrix::kUniform:
        u.normal_matrix = in.Mat3(c.normal.matrix);
        break;
      case NormalMatrix::kModelView:
        u.normal_matrix = glm::dmat3(u.model_view);
        break;
      case NormalMatrix::kInverseTranspose:
        u.normal_matrix =
            in.Mat3(c.space == Space::kWorld ? "scene.normal_matrix_world" : "scene.normal_matrix");
        break;
    }
  }
  if (c.light.kind == LightVector::kDirectional) u.light_direction = in.Vec3(c.light.direction);
  if (c.light.kind == LightVector::kPoint) u.light_position = in.Vec3(c.light.position);
  if (!c.light.color.empty()) u.light_color = in.Vec3(c.light.color);
  if (c.light.eye == EyeVector::kUniform) u.eye_direction = in.Vec3(c.light.eye_direction);
  if (!c.light.camera.empty()) u.camera = in.Vec3(c.light.camera);
  if (!c.color.empty()) u.surface_color = in.Vec3(c.color);
  if (!c.specular.half_vector.empty()) u.half_vector = in.Vec3(c.specular.half_vector);
  if (c.ambient.strength.given()) u.ambient_strength = Read(in, c.ambient.strength);
  if (c.ambient.source == AmbientSource::kLight || c.ambient.source == AmbientSource::kMaterial) {
    u.ambient = c.alpha == Alpha::kTimesAmbient ? in.Vec4(c.ambient.uniform)
                                                : glm::dvec4(in.Vec3(c.ambient.uniform), 0.0);
  }
  if (!c.diffuse.albedo.empty()) u.diffuse_albedo = in.Vec3(c.diffuse.albedo);
  if (c.specular.form != SpecularForm::kNone) {
    u.shininess = Read(in, c.specular.shininess);
    if (c.specular.strength.given()) u.strength = Read(in, c.specular.strength);
    if (!c.specular.albedo.empty()) u.specular_albedo = in.Vec3(c.specular.albedo);
  }
  if (c.attenuated()) {
    u.constant_attenuation = in.Float(c.attenuation.constant);
    u.linear_attenuation = in.Float(c.attenuation.linear);
    u.quadratic_attenuation = in.Float(c.attenuation.quadratic);
  }
  if (c.cone.edge != ConeEdge::kNone) {
    u.cone_direction = in.Vec3(c.cone.direction);
    if (c.cone.edge == ConeEdge::kCutoff) {
      u.cos_cutoff = in.Float(c.cone.cos_cutoff);
      u.spot_exponent = in.Float(c.cone.exponent);
    } else {
      u.cos_outer = in.Float(c.cone.cos_outer);
      u.cos_inner = in.Float(c.cone.cos_inner);
    }
  }
  if (c.fog) {
    if (!c.fog->enable.empty()) u.fog_enable = in.Int(c.fog->enable);
    u.fog_color = in.Vec4(c.fog->color);
    if (c.fog->space == FogSpace::kEye && c.fog->kind == FogKind::kLecture) {
      u.fog_model = in.Mat4(c.fog->model);
    }
    if (c.fog->kind == FogKind::kLinear) {
      u.fog_start = in.Float(c.fog->start);
      u.fog_end = in.Float(c.fog->end);
    }
    if (c.fog->kind == FogKind::kExp || c.fog->kind == FogKind::kExp2) {
      u.fog_density = in.Float(c.fog->density);
    }
  }
  return u;
}

}  // namespace

Result<ComposedInputs> ReadComposedInputs(const Composition& composition,
                                          const ValueMap& uniforms) {
  UniformReader in(composition.name, uniforms);
  ComposedInputs inputs{.composition = composition, .uniforms = {}};
  const Composition& c = inputs.composition;
  if (!c.mvp.empty()) {
    inputs.mvp = in.Mat4(c.mvp);
  } else if (c.space == Space::kWorld) {
    inputs.projection =
        in.Mat4(c.projection) * in.Mat4(c.view);  // the world position to clip space
  } else {
    inputs.projection = in.Mat4(c.projection);
  }
  inputs.uniforms = ReadUniforms(c, in);
  inputs.uniforms.clip =
      c.mvp.empty() ? inputs.projection * inputs.uniforms.model_view : inputs.mvp;
  if (in.error()) return std::unexpected(*in.error());
  if (const std::optional<PartError> bad = CheckComposition(c)) {
    return Fail("reference model '" + c.name + "': " + bad->part + ": " + bad->message);
  }
  return inputs;
}

}  // namespace composed

Result<std::unique_ptr<ShaderModel>> MakeComposedModel(const Composition& composition,
                                                       const ValueMap& uniforms,
                                                       EffectSet effects) {
  Result<composed::ComposedInputs> inputs = composed::ReadComposedInputs(composition, uniforms);
  if (!inputs) return std::unexpected(inputs.error());
  return std::make_unique<ComposedModel>(std::move(inputs->composition), inputs->mvp,
                                         inputs->projection, inputs->uniforms, effects);
}

}  // namespace shadecheck::reference
