// Which effects a case simulates: derived from what its scene declares, checked against what its
// shader's model implements. The reference evaluates those terms only, and the render set-up
// follows the same set (a depth buffer only with the depth test; no light gives LightColor 0).
#pragma once

#include <optional>
#include <string_view>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "core/result.h"
#include "reference/effects.h"

namespace shadecheck {

/// The lighting effect a scene quantity feeds ("light.spot_cos_cutoff" -> spot_cone), if any;
/// a case's [uniforms] override of a uniform bound to it declares that effect.
std::optional<reference::Effect> QuantityEffect(std::string_view quantity);

/// The effects `spec`'s scene declares: ambient (a non-zero ambient light), per light diffuse
/// and, with a non-zero material strength, specular; attenuation for a point or spot light whose
/// coefficients are not (1, 0, 0); the spot cone for a spot light; fog with [fog]; the depth test;
/// and the effects of the uniforms it overrides (QuantityEffect of their binding).
reference::EffectSet DeclaredEffects(const CaseSpec& spec, const ShaderBinding& binding);

/// The effects to simulate for `spec`: those declared that the binding's model implements, plus
/// those it always simulates. Fails, naming the case file, when the scene explicitly declares a
/// lighting effect the shader does not implement (a spot cone for the directional shader); the
/// defaults (the ambient light; the default light of a file without [[light]]) are not such a
/// declaration.
Result<reference::EffectSet> CaseEffects(const CaseSpec& spec, const ShaderBinding& binding);

}  // namespace shadecheck
