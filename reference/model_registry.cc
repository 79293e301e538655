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
                                               const ValueMap& uniforms, EffectSet effects) {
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
  // Every term it has: the vectors a term shares are computed whatever effect asks for them.
  return MakeComposedModel(composition, uniforms,
                           effects == implemented ? EffectSet::All() : effects);
}

Result<std::unique_ptr<ShaderModel>> MakeModel(std::string_view name, const ValueMap& uniforms,
                                               EffectSet effects) {
  auto composition = FindLectureModel(name);
  if (!composition) return std::unexpected(composition.error());
  return MakeModel(*composition, uniforms, effects);
}

std::vector<std::string_view> ModelNames() { return LectureCompositionNames(); }

}  // namespace shadecheck::reference
