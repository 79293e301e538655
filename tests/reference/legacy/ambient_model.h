// The reference model of shaders/ambient.{vert,frag}: FragColor = min(Color * Ambient, 1).
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the ambient model by.
inline constexpr std::string_view kAmbientModelName = "ambient";

/// Varyings of the ambient model: the vertex colour's r, g, b, a, all smooth.
inline constexpr int kAmbientVaryingCount = 4;

/// The ambient model from uniforms MVPMatrix (mat4) and Ambient (vec4); it takes no options.
Result<std::unique_ptr<ShaderModel>> MakeAmbientModel(const ValueMap& uniforms,
                                                      const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
