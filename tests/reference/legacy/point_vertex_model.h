// The reference model of shaders/point_vertex.{vert,frag}: the point light's direction, half
// vector and attenuation computed per vertex and interpolated (not renormalised), then the point
// model's body per fragment on the interpolated values.
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The name MakeModel knows the point_vertex model by.
inline constexpr std::string_view kPointVertexModelName = "point_vertex";

/// Varyings of the point_vertex model: Color r, g, b, a, Normal x, y, z, LightDirection x, y, z,
/// HalfVector x, y, z, then Attenuation, all smooth.
inline constexpr int kPointVertexVaryingCount = 14;

/// The point_vertex model from uniforms MVPMatrix (mat4), NormalMatrix (mat3), LightPosition,
/// EyeDirection (vec3), ConstantAttenuation, LinearAttenuation, QuadraticAttenuation (float),
/// Ambient, LightColor (vec3), Shininess and Strength (float). Option (default first):
/// light_vector_from "object_position" | "eye_position": the light vector from the vertex's
/// object-space position as the shader writes it, or from its eye-space position
/// scene.model_view (mat4) · VertexPosition.
Result<std::unique_ptr<ShaderModel>> MakePointVertexModel(const ValueMap& uniforms,
                                                          const ModelOptions& options = {});

}  // namespace shadecheck::reference::legacy
