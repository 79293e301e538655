// The reference model of shaders/directional.{vert,frag}: ambient plus Lambert diffuse plus
// Blinn-Phong specular from one directional light, saturated at 1, alpha passed through.
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the directional model by.
inline constexpr std::string_view kDirectionalModelName = "directional";

/// Varyings of the directional model: Color r, g, b, a then the eye-space Normal x, y, z, smooth.
inline constexpr int kDirectionalVaryingCount = 7;

/// The directional model from uniforms MVPMatrix (mat4), NormalMatrix (mat3), LightDirection,
/// HalfVector, Ambient, LightColor (vec3), Shininess and Strength (float). Options (default
/// first): renormalize_normal "false" | "true" renormalises the interpolated normal per fragment;
/// gate_specular "false" | "true" drops the specular where the diffuse is 0.
Result<std::unique_ptr<ShaderModel>> MakeDirectionalModel(const ValueMap& uniforms,
                                                          const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
