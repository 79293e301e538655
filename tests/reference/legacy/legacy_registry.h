// The lecture's former per-shader C++ models (retired from reference/ to this test oracle).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "core/value.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

/// The former MakeModel: the per-shader C++ model `name`.
Result<std::unique_ptr<ShaderModel>> MakeLegacyModel(std::string_view name,
                                                     const ValueMap& uniforms,
                                                     const ModelOptions& options = {},
                                                     EffectSet effects = EffectSet::All());

/// The former ImplementedEffects.
Result<EffectSet> LegacyImplementedEffects(std::string_view name);

/// The former RequiredEffects.
Result<EffectSet> LegacyRequiredEffects(std::string_view name);

/// The former ModelNames.
std::vector<std::string_view> LegacyModelNames();

}  // namespace shadecheck::reference::legacy
