// The reference model of a composition (reference/composition.h).
#pragma once

#include <memory>
#include <string_view>

#include "core/result.h"
#include "core/value.h"
#include "reference/composition.h"
#include "reference/model.h"
#include "reference/uniform_reader.h"

namespace shadecheck::reference {

/// The options of the lecture defects' corrections, which ApplyModelOptions takes and a binding's
/// [corrections] may name.
inline constexpr std::string_view kCorrectionOptions[] = {
    "renormalize_normal", "gate_specular", "fog_space", "normal_transform", "light_vector_from"};

/// Applies the model options (ModelOptions) `in` holds to `composition`'s parts: the lecture
/// defects' corrections (renormalize_normal, gate_specular, fog_space, normal_transform,
/// light_vector_from) and the feedback's altered terms (lighting_variant.h), each offered where
/// the composition has the part it changes. `in` records a bad value; an option no part takes
/// is left for in.error() to name.
void ApplyModelOptions(Composition& composition, UniformReader& in);

/// The model of `composition` from the uniforms it names, with `options` applied and the effects
/// of kEffectsOption simulated (all when absent). Fails naming the uniform a part needs, the
/// option no part takes, or the part the composition cannot express.
Result<std::unique_ptr<ShaderModel>> MakeComposedModel(const Composition& composition,
                                                       const ValueMap& uniforms,
                                                       const ModelOptions& options = {});

}  // namespace shadecheck::reference
