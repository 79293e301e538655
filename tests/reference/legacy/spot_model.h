// The reference model of shaders/spot.{vert,frag}: the point model's body with a spot cone
// (no light where the cosine from the cone's axis is below the cutoff, else the attenuation
// times that cosine to the spot exponent).
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "tests/reference/legacy/local_light_model.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the spot model by.
inline constexpr std::string_view kSpotModelName = "spot";

/// Varyings of the spot model: Color r, g, b, a, the eye-space Normal x, y, z, then the
/// eye-space Position x, y, z, w, all smooth.
inline constexpr int kSpotVaryingCount = kLocalLightVaryingCount;

/// The spot model from the point model's uniforms (point_model.h) plus ConeDirection (vec3),
/// SpotCosCutoff and SpotExponent (float).
/// Option (default first): renormalize_normal "false" | "true" renormalises the interpolated
/// normal per fragment.
Result<std::unique_ptr<ShaderModel>> MakeSpotModel(const ValueMap& uniforms,
                                                   const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
