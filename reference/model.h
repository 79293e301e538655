// The reference's view of a shader: its vertex and fragment stages as C++ in double, no GL.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh.h"
#include "core/result.h"
#include "core/value.h"
#include "reference/composition.h"
#include "reference/effects.h"
#include "reference/interval.h"

namespace shadecheck::reference {

/// An RGBA band.
using IntervalVec4 = glm::vec<4, Interval>;

/// One shader's lighting formula, written independently of its GLSL text.
/// The rasteriser calls Vertex() once per mesh vertex and Fragment() once per covered pixel.
class ShaderModel {
 public:
  virtual ~ShaderModel() = default;

  /// The shader name this models ("directional").
  virtual std::string_view name() const = 0;

  /// Interpolation of each scalar varying component, in the order Vertex() writes them.
  virtual const std::vector<Interpolation>& varyings() const = 0;

  /// The vertex stage: writes varyings().size() values to `varyings_out`, returns gl_Position.
  virtual glm::dvec4 Vertex(const Vertex& in, double* varyings_out) const = 0;

  /// The fragment stage on interpolated varyings; returns the RGBA written to the colour buffer.
  virtual glm::dvec4 Fragment(const double* varyings) const = 0;

  /// The vertex stage in intervals: the same formula, with each varying bounding every value a
  /// conforming GPU may compute (GLSL 4.60 section 4.7.1) from the same float inputs.
  virtual void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const = 0;

  /// The fragment stage in intervals on interpolated varying bands: the band of each channel.
  /// Undecided comparisons go through Select, which marks the band undecided
  /// (Interval::undecided) and, given the evaluation's `log` (null: none), counts them there and
  /// takes the branches it forces.
  virtual IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* log) const = 0;

  /// FragmentBand without a SelectLog: every undecided comparison takes the hull of its branches.
  IntervalVec4 FragmentBand(const Interval* varyings) const {
    return FragmentBand(varyings, nullptr);
  }
};

/// Named switches that make a model follow the intended lighting instead of the shader's literal
/// semantics (for the lecture-defect cases), e.g. {"renormalize_normal", "true"}.
using ModelOptions = std::map<std::string, std::string, std::less<>>;

/// The option through which MakeModel hands a model its effects (a comma-separated list of
/// effect names); reserved: case files cannot set it.
inline constexpr std::string_view kEffectsOption = "effects";

/// Builds `composition`'s model (reference/composed_model.h) from the uniform values the GPU
/// receives and the scene's quantities, simulating the terms of `effects` only (those the
/// composition has; see ComposedEffects): fails for effects it lacks or must simulate
/// (RequiredComposedEffects), as MakeModel(name, ...) does.
Result<std::unique_ptr<ShaderModel>> MakeModel(const Composition& composition,
                                               const ValueMap& uniforms,
                                               const ModelOptions& options = {},
                                               EffectSet effects = EffectSet::All());

/// Builds the lecture model `name` (LectureComposition) from the uniform values the GPU receives
/// (already rounded to float) and the scene's quantities (under "scene.NAME", e.g.
/// "scene.model_view"), simulating the terms of `effects` only (those the composition has; see
/// ComposedEffects). Fails naming the uniform when one the formula needs is missing or has the
/// wrong type, and naming the option when `options` holds one the model does not know or a bad
/// value.
Result<std::unique_ptr<ShaderModel>> MakeModel(std::string_view name, const ValueMap& uniforms,
                                               const ModelOptions& options = {},
                                               EffectSet effects = EffectSet::All());

/// The lecture models' names MakeModel accepts, sorted.
std::vector<std::string_view> ModelNames();

}  // namespace shadecheck::reference
