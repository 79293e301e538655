// The examples the tests of the two SuperBible models (gouraud, phong) share: their uniforms, a
// vertex in front of the eye, and the shading of it with the bands checked.
#pragma once

#include <memory>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "core/mesh.h"
#include "core/result.h"
#include "core/value.h"
#include "reference/correction.h"
#include "reference/model.h"
#include "tests/support/band_check.h"

namespace shadecheck::reference::testing {

/// A model factory of the MakeGouraudModel / MakePhongModel shape.
using SuperBibleFactory = Result<std::unique_ptr<ShaderModel>> (*)(const ValueMap&,
                                                                   const CorrectionSet&);

/// The examples' tolerance on double results: a few ULP of values near 1; the arithmetic is in
/// double.
inline constexpr double kSuperBibleTolerance = 1e-15;

/// Identity transforms, the light at the eye (the origin), diffuse albedo (0.5, 0.25, 1),
/// specular off; with `ambient` (gouraud.vert declares it), ambient off too. view_matrix is left
/// out: the shaders declare it but do not use it.
inline ValueMap SuperBibleUniforms(bool ambient) {
  ValueMap uniforms = {
      {"mv_matrix", Value::Mat4(glm::dmat4(1.0))},
      {"proj_matrix", Value::Mat4(glm::dmat4(1.0))},
      {"light_pos", Value::Vec3({0.0, 0.0, 0.0})},
      {"diffuse_albedo", Value::Vec3({0.5, 0.25, 1.0})},
      {"specular_albedo", Value::Vec3({0.0, 0.0, 0.0})},
      {"specular_power", Value::Float(1.0)},
  };
  if (ambient) uniforms["ambient"] = Value::Vec3({0.0, 0.0, 0.0});
  return uniforms;
}

/// A vertex 2 in front of the eye, at (0,0,-2), with normal `normal` (toward the eye by default).
inline Vertex InFront(glm::vec3 normal = glm::vec3(0.0f, 0.0f, 1.0f)) {
  return Vertex{glm::vec4(0.0f, 0.0f, -2.0f, 1.0f), normal, glm::vec4(1.0f)};
}

/// Widest band, in float ULPs of the value, of a varying or channel of the examples: measured
/// 283, at the specular 0.64 = (R·V)^2: reflect(-L, N) = -L + 2·(N·L)·N cancels (R.z = 1.6 - 0.8),
/// so the 40-ULP band of N·L (both vectors normalised) becomes 136 ULPs of R.z, 160 of R·V, and
/// squaring doubles it; interval arithmetic also takes L and N, each used twice, as independent.
/// Diffuse only, 42.
inline constexpr double kSuperBibleBandUlps = 320;
/// The band checks of the examples.
inline constexpr BandCheck kSuperBibleBands{kSuperBibleBandUlps};

/// The fragment colour of `vertex` shaded with its own varyings (no interpolation) by the model
/// `make` builds; the bands are checked to hold it (ShadeBoth).
inline glm::dvec4 ShadeExample(SuperBibleFactory make, const ValueMap& uniforms,
                               const Vertex& vertex, const CorrectionSet& corrections = {}) {
  const auto model = make(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return kSuperBibleBands.ShadeBoth(**model, vertex);
}

/// The colour band of `vertex` shaded with its own varying bands by the model `make` builds.
inline IntervalVec4 ShadeExampleBand(SuperBibleFactory make, const ValueMap& uniforms,
                                     const Vertex& vertex, const CorrectionSet& corrections = {}) {
  const auto model = make(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return ShadeBand(**model, vertex);
}

}  // namespace shadecheck::reference::testing
