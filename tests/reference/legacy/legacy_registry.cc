// The lecture's former per-shader C++ models by name: the oracle the compositions are proven
// bit-identical to (tests/reference/composition_identity_test.cc).
#include <algorithm>
#include <array>
#include <string>

#include "tests/reference/legacy/ambient_model.h"
#include "tests/reference/legacy/directional_model.h"
#include "tests/reference/legacy/flat_model.h"
#include "tests/reference/legacy/fog_model.h"
#include "tests/reference/legacy/gouraud_model.h"
#include "reference/model.h"
#include "tests/reference/legacy/legacy_registry.h"
#include "tests/reference/legacy/phong_model.h"
#include "tests/reference/legacy/point_model.h"
#include "tests/reference/legacy/point_vertex_model.h"
#include "tests/reference/legacy/smooth_model.h"
#include "tests/reference/legacy/spot_model.h"

namespace shadecheck::reference::legacy {
namespace {

/// One model MakeModel can build.
struct ModelEntry {
  std::string_view name;
  Result<std::unique_ptr<ShaderModel>> (*make)(const ValueMap& uniforms,
                                               const ModelOptions& options);
  EffectSet implemented;  // the effects its formula has
  EffectSet required;     // those no set-up can switch off: simulated whether declared or not
};

using enum Effect;

/// Every model, sorted by name.
constexpr std::array kModels = {
    ModelEntry{kAmbientModelName, &MakeAmbientModel, EffectSet{kAmbient, kSaturation, kSmooth},
               EffectSet{kAmbient, kSaturation, kSmooth}},
    ModelEntry{kDirectionalModelName, &MakeDirectionalModel,
               EffectSet{kAmbient, kDiffuse, kSpecular, kSaturation, kSmooth},
               EffectSet{kSaturation, kSmooth}},
    ModelEntry{kFlatModelName, &MakeFlatModel, EffectSet{kFlat}, EffectSet{kFlat}},
    ModelEntry{kFogModelName, &MakeFogModel, EffectSet{kFog, kSmooth}, EffectSet{kSmooth}},
    ModelEntry{kGouraudModelName, &MakeGouraudModel,
               EffectSet{kAmbient, kDiffuse, kSpecular, kSmooth},
               EffectSet{kAmbient, kDiffuse, kSpecular, kSmooth}},
    ModelEntry{kPhongModelName, &MakePhongModel, EffectSet{kAmbient, kDiffuse, kSpecular, kSmooth},
               EffectSet{kAmbient, kDiffuse, kSpecular, kSmooth}},
    ModelEntry{kPointModelName, &MakePointModel,
               EffectSet{kAmbient, kDiffuse, kSpecular, kAttenuation, kSaturation, kSmooth},
               EffectSet{kSaturation, kSmooth}},
    ModelEntry{kPointVertexModelName, &MakePointVertexModel,
               EffectSet{kAmbient, kDiffuse, kSpecular, kAttenuation, kSaturation, kSmooth},
               EffectSet{kSaturation, kSmooth}},
    ModelEntry{kSmoothModelName, &MakeSmoothModel, EffectSet{kSmooth}, EffectSet{kSmooth}},
    ModelEntry{
        kSpotModelName, &MakeSpotModel,
        EffectSet{kAmbient, kDiffuse, kSpecular, kAttenuation, kSpotCone, kSaturation, kSmooth},
        EffectSet{kSpotCone, kSaturation, kSmooth}},
};

/// The registry's entry of `name`, or the error naming the known ones.
Result<const ModelEntry*> FindModel(std::string_view name) {
  for (const ModelEntry& entry : kModels) {
    if (entry.name == name) return &entry;
  }
  std::string known;
  for (const std::string_view model : LegacyModelNames()) {
    if (!known.empty()) known += ", ";
    known += model;
  }
  return Fail("unknown reference model '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakeLegacyModel(std::string_view name,
                                                     const ValueMap& uniforms,
                                                     const ModelOptions& options,
                                                     EffectSet effects) {
  auto entry = FindModel(name);
  if (!entry) return std::unexpected(entry.error());
  if (options.contains(kEffectsOption)) {
    return Fail("reference model option '" + std::string(kEffectsOption) + "' is reserved");
  }
  const EffectSet implemented = (*entry)->implemented;
  if (effects == EffectSet::All()) effects = implemented;
  if (const EffectSet extra = effects - implemented; !extra.empty()) {
    return Fail("reference model '" + std::string(name) + "' does not implement " +
                extra.Describe());
  }
  if (const EffectSet missing = (*entry)->required - effects; !missing.empty()) {
    return Fail("reference model '" + std::string(name) + "' always simulates " +
                missing.Describe());
  }
  if (effects == implemented) return (*entry)->make(uniforms, options);
  ModelOptions with_effects = options;
  std::string names;
  for (const std::string_view effect : effects.Names()) {
    if (!names.empty()) names += ",";
    names += effect;
  }
  with_effects.emplace(std::string(kEffectsOption), names);
  return (*entry)->make(uniforms, with_effects);
}

Result<EffectSet> LegacyImplementedEffects(std::string_view name) {
  auto entry = FindModel(name);
  if (!entry) return std::unexpected(entry.error());
  return (*entry)->implemented;
}

Result<EffectSet> LegacyRequiredEffects(std::string_view name) {
  auto entry = FindModel(name);
  if (!entry) return std::unexpected(entry.error());
  return (*entry)->required;
}

std::vector<std::string_view> LegacyModelNames() {
  std::vector<std::string_view> names;
  for (const ModelEntry& entry : kModels) names.push_back(entry.name);
  std::ranges::sort(names);
  return names;
}

}  // namespace shadecheck::reference::legacy
