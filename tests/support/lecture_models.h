// The lecture's ten models as the reference tests build them: MakeModel of the lecture's
// formula of that name (shaders/NAME.toml's [model] table, harness/cases/lecture_formulas.h),
// and the varyings each lays out.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "core/result.h"
#include "core/value.h"
#include "harness/cases/lecture_formulas.h"
#include "reference/correction.h"
#include "reference/effects.h"
#include "reference/model.h"

namespace shadecheck::reference {

/// The lecture models' names, sorted.
inline std::vector<std::string_view> LectureModelNames() { return LectureCompositionNames(); }

/// The lecture composition `name`; fails naming the known ones when `name` is none of them.
inline Result<Composition> LectureFormula(std::string_view name) {
  if (std::optional<Composition> composition = LectureComposition(name)) {
    return *std::move(composition);
  }
  std::string known;
  for (const std::string_view model : LectureModelNames()) {
    if (!known.empty()) known += ", ";
    known += model;
  }
  return Fail("unknown reference model '" + std::string(name) + "' (known: " + known + ")");
}

/// The lecture's formula `name`; a test of a name it lacks fails here.
inline Composition Lecture(std::string_view name) {
  Result<Composition> composition = LectureFormula(name);
  if (!composition) {
    ADD_FAILURE() << composition.error().message;
    return Composition{};
  }
  return *std::move(composition);
}

/// MakeModel of the lecture composition `name` with `corrections` made (Corrected), simulating
/// the terms of `effects`.
inline Result<std::unique_ptr<ShaderModel>> MakeCorrectedModel(
    std::string_view name, const ValueMap& uniforms, const CorrectionSet& corrections,
    EffectSet effects = EffectSet::All()) {
  Result<Composition> composition = LectureFormula(name);
  if (!composition) return std::unexpected(composition.error());
  Result<Composition> corrected = Corrected(*std::move(composition), corrections);
  if (!corrected) return std::unexpected(corrected.error());
  return MakeModel(*corrected, uniforms, effects);
}

/// The lecture model `name` (LectureModelNames) on `uniforms`, simulating the terms of `effects`.
inline Result<std::unique_ptr<ShaderModel>> LectureModel(std::string_view name,
                                                         const ValueMap& uniforms,
                                                         EffectSet effects = EffectSet::All()) {
  return MakeCorrectedModel(name, uniforms, {}, effects);
}

/// Varyings of the ambient model.
inline constexpr int kAmbientVaryingCount = 4;

/// MakeCorrectedModel("ambient", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeAmbientModel(const ValueMap& uniforms,
                                                             const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("ambient", uniforms, corrections);
}

/// Varyings of the directional model.
inline constexpr int kDirectionalVaryingCount = 7;

/// MakeCorrectedModel("directional", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeDirectionalModel(const ValueMap& uniforms,
                                                                 const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("directional", uniforms, corrections);
}

/// Varyings of the flat model.
inline constexpr int kFlatVaryingCount = 4;

/// MakeCorrectedModel("flat", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeFlatModel(const ValueMap& uniforms,
                                                          const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("flat", uniforms, corrections);
}

/// Varyings of the fog model.
inline constexpr int kFogVaryingCount = 8;

/// MakeCorrectedModel("fog", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeFogModel(const ValueMap& uniforms,
                                                         const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("fog", uniforms, corrections);
}

/// Varyings of the gouraud model.
inline constexpr int kGouraudVaryingCount = 3;

/// MakeCorrectedModel("gouraud", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeGouraudModel(const ValueMap& uniforms,
                                                             const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("gouraud", uniforms, corrections);
}

/// Varyings of the phong model.
inline constexpr int kPhongVaryingCount = 9;

/// MakeCorrectedModel("phong", ...).
inline Result<std::unique_ptr<ShaderModel>> MakePhongModel(const ValueMap& uniforms,
                                                           const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("phong", uniforms, corrections);
}

/// Varyings of the point model.
inline constexpr int kPointVaryingCount = 11;

/// MakeCorrectedModel("point", ...).
inline Result<std::unique_ptr<ShaderModel>> MakePointModel(const ValueMap& uniforms,
                                                           const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("point", uniforms, corrections);
}

/// Varyings of the point_vertex model.
inline constexpr int kPointVertexVaryingCount = 14;

/// MakeCorrectedModel("point_vertex", ...).
inline Result<std::unique_ptr<ShaderModel>> MakePointVertexModel(const ValueMap& uniforms,
                                                                 const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("point_vertex", uniforms, corrections);
}

/// Varyings of the smooth model.
inline constexpr int kSmoothVaryingCount = 4;

/// MakeCorrectedModel("smooth", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeSmoothModel(const ValueMap& uniforms,
                                                            const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("smooth", uniforms, corrections);
}

/// Varyings of the spot model.
inline constexpr int kSpotVaryingCount = 11;

/// MakeCorrectedModel("spot", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeSpotModel(const ValueMap& uniforms,
                                                          const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("spot", uniforms, corrections);
}

}  // namespace shadecheck::reference
