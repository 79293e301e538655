// The reference model of shaders/point.{vert,frag}: a point light per fragment, from the
// interpolated eye-space position: ambient plus Lambert diffuse plus Blinn-Phong specular (none
// where the diffuse is 0), both attenuated by distance, saturated at 1, alpha passed through.
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "tests/reference/legacy/local_light_model.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the point model by.
inline constexpr std::string_view kPointModelName = "point";

/// Varyings of the point model: Color r, g, b, a, the eye-space Normal x, y, z, then the
/// eye-space Position x, y, z, w, all smooth.
inline constexpr int kPointVaryingCount = kLocalLightVaryingCount;

/// The point model from uniforms MVPMatrix, MVMatrix (mat4),
/// NormalMatrix (mat3), Ambient, LightColor, LightPosition (vec3), Shininess, Strength (float),
/// EyeDirection (vec3), ConstantAttenuation, LinearAttenuation and QuadraticAttenuation (float).
/// Option (default first): renormalize_normal "false" | "true" renormalises the interpolated
/// normal per fragment.
Result<std::unique_ptr<ShaderModel>> MakePointModel(const ValueMap& uniforms,
                                                    const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
