// The reference's view of a shader: its vertex and fragment stages as C++ in double, no GL.
#pragma once

#include <cstddef>
#include <cstdint>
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

/// Where a fragment lies among the terms of its formula, as bits: enough to describe a set of
/// pixels in the formula's terms ("only where N·L <= 0").
enum Region : std::uint8_t {
  kFacingAway = 1,     // the diffuse factor is 0 or less: N·L <= 0
  kInHighlight = 2,    // the specular factor (after its gate) is kHighlightFactor or more
  kOutsideCone = 4,    // the spot cone gives 0
  kSaturated = 8,      // min(…, 1.0) clamps some channel
  kShadedRegion = 16,  // the fragment stage ran here (every pixel Regions() describes)
};

/// Where "the highlight" begins: a specular factor of one 8-bit step, what a white light's
/// highlight must reach to be seen at all (Blinn-Phong's factor is above 0 almost everywhere).
inline constexpr double kHighlightFactor = 1.0 / 255.0;

/// Marks `region` in `regions`, the Region bits of the fragment being evaluated, when they are
/// gathered (non-null).
inline void MarkRegion(std::uint8_t* regions, Region region) {
  if (regions != nullptr) *regions = static_cast<std::uint8_t>(*regions | region);
}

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

  /// Fragment() of `count` pixels, pixel i's varyings at `varyings + i * stride`, into `out[i]`:
  /// the same doubles, bit for bit, whatever the model computes at once. This one calls
  /// Fragment() per pixel; the composed models evaluate reference/lanes.h's kLanes pixels per
  /// pass. Regions are not marked (Regions() is per pixel).
  virtual void FragmentLanes(const double* varyings, std::size_t stride, std::size_t count,
                             glm::dvec4* out) const {
    for (std::size_t i = 0; i < count; ++i) out[i] = Fragment(varyings + i * stride);
  }

  /// The vertex stage in intervals: the same formula, with each varying bounding every value a
  /// conforming GPU may compute (GLSL 4.60 section 4.7.1) from the same float inputs.
  virtual void VertexBand(const shadecheck::Vertex& in, Interval* varyings_out) const = 0;

  /// The fragment stage in intervals on interpolated varying bands: the band of each channel.
  /// Undecided comparisons go through Select, which marks the band undecided
  /// (Interval::undecided) and, given the evaluation's `log` (null: none), counts them there and
  /// takes the branches it forces.
  virtual IntervalVec4 FragmentBand(const Interval* varyings, SelectLog* log) const = 0;

  /// The Region bits of the fragment stage's double evaluation on `varyings` (a model whose
  /// terms mark none gives kShadedRegion alone).
  virtual std::uint8_t Regions(const double* varyings) const {
    static_cast<void>(varyings);
    return kShadedRegion;
  }

  /// FragmentBand without a SelectLog: every undecided comparison takes the hull of its branches.
  IntervalVec4 FragmentBand(const Interval* varyings) const {
    return FragmentBand(varyings, nullptr);
  }
};

/// Builds `composition`'s model (reference/composed_model.h; a lecture defect's corrections
/// already made, reference/correction.h) from the uniform values the GPU receives (already rounded
/// to float) and the scene's quantities (under "scene.NAME", e.g. "scene.model_view"),
/// simulating the terms of `effects` only (those the composition has; see ComposedEffects).
/// Fails for effects it lacks or must simulate (RequiredComposedEffects), and naming the uniform
/// when one the formula needs is missing or has the wrong type.
Result<std::unique_ptr<ShaderModel>> MakeModel(const Composition& composition,
                                               const ValueMap& uniforms,
                                               EffectSet effects = EffectSet::All());

/// The effects MakeModel hands `composition`'s evaluator for `effects`: EffectSet::All() when they
/// are every term the composition has (the vectors a term shares are then computed whatever
/// effect asks for them), else `effects`. Fails as MakeModel does for effects it lacks or must
/// simulate.
Result<EffectSet> EvaluatedEffects(const Composition& composition, EffectSet effects);

}  // namespace shadecheck::reference
