// The lecture's ten models as the reference tests build them: MakeModel of the lecture's
// formula of that name (shaders/NAME.toml's [model] table, harness/cases/lecture_formulas.h),
// and the varyings each lays out.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <optional>
#include <string_view>

#include "core/result.h"
#include "core/value.h"
#include "harness/cases/lecture_formulas.h"
#include "reference/correction.h"
#include "reference/model.h"

namespace shadecheck::reference {

/// The lecture's formula `name`; a test of a name it lacks fails here.
inline Composition Lecture(std::string_view name) {
  std::optional<Composition> composition = shadecheck::LectureComposition(name);
  if (!composition) {
    ADD_FAILURE() << "no lecture formula '" << name << "'";
    return Composition{};
  }
  return *std::move(composition);
}

/// The lecture's formulas' names, sorted.
inline std::vector<std::string_view> LectureModelNames() {
  return shadecheck::LectureCompositionNames();
}

/// MakeModel of the lecture's formula `name`, or the error naming the known ones.
inline Result<std::unique_ptr<ShaderModel>> LectureModel(std::string_view name,
                                                         const ValueMap& uniforms,
                                                         EffectSet effects = EffectSet::All()) {
  std::optional<Composition> composition = shadecheck::LectureComposition(name);
  if (!composition) {
    std::string known;
    for (const std::string_view model : LectureModelNames()) {
      known += (known.empty() ? "" : ", ") + std::string(model);
    }
    return Fail("unknown reference model '" + std::string(name) + "' (known: " + known + ")");
  }
  return MakeModel(*composition, uniforms, effects);
}

/// LectureModel of `name` with `corrections` made (Corrected).
inline Result<std::unique_ptr<ShaderModel>> MakeCorrectedModel(std::string_view name,
                                                               const ValueMap& uniforms,
                                                               const CorrectionSet& corrections) {
  std::optional<Composition> composition = shadecheck::LectureComposition(name);
  if (!composition) return LectureModel(name, uniforms);  // the error naming the known ones
  Result<Composition> corrected = Corrected(*std::move(composition), corrections);
  if (!corrected) return std::unexpected(corrected.error());
  return MakeModel(*corrected, uniforms);
}

/// Varyings of the ambient model.
inline constexpr int kAmbientVaryingCount = 4;

/// LectureModel("ambient", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakeAmbientModel(const ValueMap& uniforms,
                                                             const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("ambient", uniforms, corrections);
}

/// Varyings of the directional model.
inline constexpr int kDirectionalVaryingCount = 7;

/// LectureModel("directional", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakeDirectionalModel(const ValueMap& uniforms,
                                                                 const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("directional", uniforms, corrections);
}

/// Varyings of the flat model.
inline constexpr int kFlatVaryingCount = 4;

/// LectureModel("flat", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakeFlatModel(const ValueMap& uniforms,
                                                          const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("flat", uniforms, corrections);
}

/// Varyings of the fog model.
inline constexpr int kFogVaryingCount = 8;

/// LectureModel("fog", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakeFogModel(const ValueMap& uniforms,
                                                         const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("fog", uniforms, corrections);
}

/// Varyings of the gouraud model.
inline constexpr int kGouraudVaryingCount = 3;

/// LectureModel("gouraud", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakeGouraudModel(const ValueMap& uniforms,
                                                             const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("gouraud", uniforms, corrections);
}

/// Varyings of the phong model.
inline constexpr int kPhongVaryingCount = 9;

/// LectureModel("phong", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakePhongModel(const ValueMap& uniforms,
                                                           const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("phong", uniforms, corrections);
}

/// Varyings of the point model.
inline constexpr int kPointVaryingCount = 11;

/// LectureModel("point", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakePointModel(const ValueMap& uniforms,
                                                           const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("point", uniforms, corrections);
}

/// Varyings of the point_vertex model.
inline constexpr int kPointVertexVaryingCount = 14;

/// LectureModel("point_vertex", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakePointVertexModel(const ValueMap& uniforms,
                                                                 const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("point_vertex", uniforms, corrections);
}

/// Varyings of the smooth model.
inline constexpr int kSmoothVaryingCount = 4;

/// LectureModel("smooth", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakeSmoothModel(const ValueMap& uniforms,
                                                            const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("smooth", uniforms, corrections);
}

/// Varyings of the spot model.
inline constexpr int kSpotVaryingCount = 11;

/// LectureModel("spot", ...) with corrections.
inline Result<std::unique_ptr<ShaderModel>> MakeSpotModel(const ValueMap& uniforms,
                                                          const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("spot", uniforms, corrections);
}

}  // namespace shadecheck::reference
