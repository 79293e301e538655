// The reference model of a composition (reference/composition.h).
#pragma once

#include <memory>

#include "core/result.h"
#include "core/value.h"
#include "reference/composition.h"
#include "reference/model.h"

namespace shadecheck::reference {

/// The model of `composition` from the uniforms it names, simulating the terms of `effects` (those
/// it has; MakeModel checks them). Fails naming the uniform a part needs, or the part the
/// composition cannot express.
Result<std::unique_ptr<ShaderModel>> MakeComposedModel(const Composition& composition,
                                                       const ValueMap& uniforms, EffectSet effects);

}  // namespace shadecheck::reference
