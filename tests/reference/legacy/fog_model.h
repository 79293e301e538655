// The reference model of shaders/fog.{vert,frag}: with enable_fog == 1 the vertex colour
// extinguished and in-scattered by height-dependent fog (fog.frag's fog(), all four channels,
// unsaturated), else the colour unchanged.
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the fog model by.
inline constexpr std::string_view kFogModelName = "fog";

/// Varyings of the fog model: Color r, g, b, a, then where the fog is measured: the clip-space
/// ptloc x, y, z, w as the shader writes it, or with fog_space "eye" the eye-space position
/// x, y, z and the world-space height; all smooth.
inline constexpr int kFogVaryingCount = 8;

/// The fog model from uniforms VP (mat4), enable_fog (int) and fog_color (vec4). Option (default
/// first): fog_space "clip" | "eye": the distance |ptloc.z| and height ptloc.y as the shader
/// takes them, or the eye distance |scene.model_view · vPos| and the world height
/// (scene.model · vPos).y (both mat4).
Result<std::unique_ptr<ShaderModel>> MakeFogModel(const ValueMap& uniforms,
                                                  const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
