// MakeModel and the lecture models by name: every model is a composition (reference/composition.h).
#include <string>

#include "reference/composed_model.h"
#include "reference/model.h"

namespace shadecheck::reference {
namespace {

/// The lecture composition `name`, or the error naming the known ones.
Result<Composition> FindLectureModel(std::string_view name) {
  if (std::optional<Composition> found = LectureComposition(name)) return *std::move(found);
  std::string known;
  for (const std::string_view model : ModelNames()) {
    if (!known.empty()) known += ", ";
    known += model;
  }
  return Fail("unknown reference model '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakeModel(const Composition& composition,
                                               const ValueMap& uniforms,
                                               const ModelOptions& options, EffectSet effects) {
  if (options.contains(kEffectsOption)) {
    return Fail("reference model option '" + std::string(kEffectsOption) + "' is reserved");
  }
  const EffectSet implemented = ComposedEffects(composition);
  if (effects == EffectSet::All()) effects = implemented;
  if (const EffectSet extra = effects - implemented; !extra.empty()) {
    return Fail("reference model '" + composition.name + "' does not implement " +
                extra.Describe());
  }
  if (const EffectSet missing = RequiredComposedEffects(composition) - effects; !missing.empty()) {
    return Fail("reference model '" + composition.name + "' always simulates " +
                missing.Describe());
  }
  if (effects == implemented) return MakeComposedModel(composition, uniforms, options);
  ModelOptions with_effects = options;
  std::string names;
  for (const std::string_view effect : effects.Names()) {
    if (!names.empty()) names += ",";
    names += effect;
  }
  with_effects.emplace(std::string(kEffectsOption), names);
  return MakeComposedModel(composition, uniforms, with_effects);
}

Result<std::unique_ptr<ShaderModel>> MakeModel(std::string_view name, const ValueMap& uniforms,
                                               const ModelOptions& options, EffectSet effects) {
  auto composition = FindLectureModel(name);
  if (!composition) return std::unexpected(composition.error());
  return MakeModel(*composition, uniforms, options, effects);
}

std::vector<std::string_view> ModelNames() { return LectureCompositionNames(); }

}  // namespace shadecheck::reference
