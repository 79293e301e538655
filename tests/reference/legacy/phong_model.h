// The reference model of shaders/phong.{vert,frag}: the eye-space normal, light and view vectors
// interpolated, then Phong's reflection model per fragment, diffuse + specular (no ambient),
// written with alpha 1, unsaturated.
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the phong model by.
inline constexpr std::string_view kPhongModelName = "phong";

/// Varyings of the phong model: N x, y, z, L x, y, z, V x, y, z (eye space, unnormalised), smooth.
inline constexpr int kPhongVaryingCount = 9;

/// The phong model from uniforms mv_matrix, proj_matrix (mat4), light_pos, diffuse_albedo,
/// specular_albedo (vec3) and specular_power (float); view_matrix is declared but unused.
/// Option (default first): normal_transform "model_view" | "inverse_transpose": normals by the
/// shader's mat3(mv_matrix), or by scene.normal_matrix (mat3).
Result<std::unique_ptr<ShaderModel>> MakePhongModel(const ValueMap& uniforms,
                                                    const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
