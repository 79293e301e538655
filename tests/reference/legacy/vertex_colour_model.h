// The model shared by shaders/flat.{vert,frag} and shaders/smooth.{vert,frag}: the vertex colour
// passed through to the fragment, interpolated as the shader declares it.
#pragma once

#include <memory>
#include <string_view>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// Varyings of a vertex-colour model: the vertex colour's r, g, b, a.
inline constexpr int kVertexColourVaryingCount = 4;

/// The model `name` whose colour varyings are interpolated by `interpolation`, from uniform
/// MVPMatrix (mat4); it takes no options.
Result<std::unique_ptr<ShaderModel>> MakeVertexColourModel(std::string_view name,
                                                           Interpolation interpolation,
                                                           const ValueMap& uniforms,
                                                           const ModelOptions& options);

}  // namespace shadecheck::reference::legacy
