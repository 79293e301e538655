// The reference model of shaders/flat.{vert,frag}: FragColor = Color, unlit, the colour varying
// declared flat (each triangle takes its provoking vertex's colour).
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"
#include "tests/reference/legacy/vertex_colour_model.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the flat model by.
inline constexpr std::string_view kFlatModelName = "flat";

/// Varyings of the flat model: the vertex colour's r, g, b, a, all flat.
inline constexpr int kFlatVaryingCount = kVertexColourVaryingCount;

/// The flat model from uniform MVPMatrix (mat4); it takes no options.
Result<std::unique_ptr<ShaderModel>> MakeFlatModel(const ValueMap& uniforms,
                                                   const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
