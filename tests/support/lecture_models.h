// The lecture's ten models as the reference tests build them: MakeModel of the lecture
// composition of that name (reference/composition.h), and the varyings each lays out.
#pragma once

#include <memory>
#include <optional>
#include <string_view>

#include "core/result.h"
#include "core/value.h"
#include "reference/correction.h"
#include "reference/model.h"

namespace shadecheck::reference {

/// MakeModel of the lecture composition `name` with `corrections` made (Corrected).
inline Result<std::unique_ptr<ShaderModel>> MakeCorrectedModel(std::string_view name,
                                                               const ValueMap& uniforms,
                                                               const CorrectionSet& corrections) {
  std::optional<Composition> composition = LectureComposition(name);
  if (!composition) return MakeModel(name, uniforms);  // the error naming the known ones
  Result<Composition> corrected = Corrected(*std::move(composition), corrections);
  if (!corrected) return std::unexpected(corrected.error());
  return MakeModel(*corrected, uniforms);
}

/// Varyings of the ambient model.
inline constexpr int kAmbientVaryingCount = 4;

/// MakeModel("ambient", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeAmbientModel(const ValueMap& uniforms,
                                                             const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("ambient", uniforms, corrections);
}

/// Varyings of the directional model.
inline constexpr int kDirectionalVaryingCount = 7;

/// MakeModel("directional", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeDirectionalModel(const ValueMap& uniforms,
                                                                 const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("directional", uniforms, corrections);
}

/// Varyings of the flat model.
inline constexpr int kFlatVaryingCount = 4;

/// MakeModel("flat", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeFlatModel(const ValueMap& uniforms,
                                                          const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("flat", uniforms, corrections);
}

/// Varyings of the fog model.
inline constexpr int kFogVaryingCount = 8;

/// MakeModel("fog", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeFogModel(const ValueMap& uniforms,
                                                         const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("fog", uniforms, corrections);
}

/// Varyings of the gouraud model.
inline constexpr int kGouraudVaryingCount = 3;

/// MakeModel("gouraud", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeGouraudModel(const ValueMap& uniforms,
                                                             const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("gouraud", uniforms, corrections);
}

/// Varyings of the phong model.
inline constexpr int kPhongVaryingCount = 9;

/// MakeModel("phong", ...).
inline Result<std::unique_ptr<ShaderModel>> MakePhongModel(const ValueMap& uniforms,
                                                           const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("phong", uniforms, corrections);
}

/// Varyings of the point model.
inline constexpr int kPointVaryingCount = 11;

/// MakeModel("point", ...).
inline Result<std::unique_ptr<ShaderModel>> MakePointModel(const ValueMap& uniforms,
                                                           const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("point", uniforms, corrections);
}

/// Varyings of the point_vertex model.
inline constexpr int kPointVertexVaryingCount = 14;

/// MakeModel("point_vertex", ...).
inline Result<std::unique_ptr<ShaderModel>> MakePointVertexModel(const ValueMap& uniforms,
                                                                 const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("point_vertex", uniforms, corrections);
}

/// Varyings of the smooth model.
inline constexpr int kSmoothVaryingCount = 4;

/// MakeModel("smooth", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeSmoothModel(const ValueMap& uniforms,
                                                            const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("smooth", uniforms, corrections);
}

/// Varyings of the spot model.
inline constexpr int kSpotVaryingCount = 11;

/// MakeModel("spot", ...).
inline Result<std::unique_ptr<ShaderModel>> MakeSpotModel(const ValueMap& uniforms,
                                                          const CorrectionSet& corrections = {}) {
  return MakeCorrectedModel("spot", uniforms, corrections);
}

}  // namespace shadecheck::reference
