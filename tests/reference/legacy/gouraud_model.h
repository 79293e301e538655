// The reference model of shaders/gouraud.{vert,frag}: Phong's reflection model evaluated per
// vertex in eye space, ambient + diffuse + specular, the colour interpolated and written with
// alpha 1, unsaturated.
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the gouraud model by.
inline constexpr std::string_view kGouraudModelName = "gouraud";

/// Varyings of the gouraud model: the lit colour's r, g, b, smooth.
inline constexpr int kGouraudVaryingCount = 3;

/// The gouraud model from uniforms mv_matrix, proj_matrix (mat4), light_pos, diffuse_albedo,
/// specular_albedo (vec3), specular_power (float) and ambient (vec3); view_matrix is declared
/// but unused. Option (default first): normal_transform "model_view" | "inverse_transpose":
/// normals by the shader's mat3(mv_matrix), or by scene.normal_matrix (mat3).
Result<std::unique_ptr<ShaderModel>> MakeGouraudModel(const ValueMap& uniforms,
                                                      const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
