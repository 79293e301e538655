// The reference model of shaders/smooth.{vert,frag}: FragColor = Color, unlit, the colour
// varying smooth (interpolated across the triangle).
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"
#include "tests/reference/legacy/vertex_colour_model.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the smooth model by.
inline constexpr std::string_view kSmoothModelName = "smooth";

/// Varyings of the smooth model: the vertex colour's r, g, b, a, all smooth.
inline constexpr int kSmoothVaryingCount = kVertexColourVaryingCount;

/// The smooth model from uniform MVPMatrix (mat4); it takes no options.
Result<std::unique_ptr<ShaderModel>> MakeSmoothModel(const ValueMap& uniforms,
                                                     const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
