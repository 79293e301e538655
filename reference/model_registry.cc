// MakeModel: every model is a composition (reference/composition.h), drawn by its composed model.
#include <string>

#include "reference/composed_model.h"
#include "reference/model.h"

namespace shadecheck::reference {

Result<EffectSet> EvaluatedEffects(const Composition& composition, EffectSet effects) {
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
  return effects == implemented ? EffectSet::All() : effects;
}

Result<std::unique_ptr<ShaderModel>> MakeModel(const Composition& composition,
                                               const ValueMap& uniforms, EffectSet effects) {
  const Result<EffectSet> evaluated = EvaluatedEffects(composition, effects);
  if (!evaluated) return std::unexpected(evaluated.error());
  return MakeComposedModel(composition, uniforms, *evaluated);
}

}  // namespace shadecheck::reference
