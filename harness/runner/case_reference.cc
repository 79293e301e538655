#include "harness/runner/case_reference.h"

#include <optional>
#include <string_view>
#include <utility>

#include "harness/runner/effects.h"
#include "harness/scene/mesh_builder.h"
#include "harness/scene/quantities.h"
#include "reference/correction.h"

namespace shadecheck {
namespace {

// A model's complaint about a uniform of the wrong type, located at the binding's [uniforms] line
// that gives it its quantity and type.
std::string LocateModelError(const ShaderBinding& binding, const std::string& message) {
  for (const auto& [name, where] : binding.uniform_pos) {
    if (message.find("needs uniform '" + name + "'") == std::string::npos) continue;
    const std::string& quantity = binding.uniforms.at(name);
    const QuantityInfo* info = FindQuantity(quantity);
    return At(where, message + ", which [uniforms] binds to '" + quantity + "'" +
                         (info == nullptr ? "" : " (" + std::string(TypeName(info->type)) + ")"));
  }
  return binding.path + ": " + message;
}

}  // namespace

Result<CaseReference> BuildCaseReference(const ShaderBinding& binding,
                                         const ShaderInterface& interface, const CaseSpec& spec,
                                         const CaseReferenceOptions& build) {
  CaseReference out;
  out.provoking_first = spec.reference_provoking_vertex.value_or(
                                  spec.scene.provoking_vertex) == ProvokingVertex::kFirst;
  Result<reference::EffectSet> effects = Fail("no effects");
  if (spec.golden) {  // no formula: the recorded image is the reference, the scene draws alone
    effects = reference::EffectSet{};
    if (spec.scene.depth_test) effects->Add(reference::Effect::kDepthTest);
  } else if (build.effects) {
    if (!binding.model) return Fail(binding.path + ": the shader has no model");
    effects = reference::ComposedEffects(*binding.model);
    *effects = (*effects & *build.effects) - reference::EffectSet{reference::Effect::kDepthTest};
    if (spec.scene.depth_test) effects->Add(reference::Effect::kDepthTest);
  } else {
    effects = CaseEffects(spec, binding);
  }
  if (!effects) return std::unexpected(effects.error());
  for (const std::string_view effect : effects->Names()) out.effects.emplace_back(effect);
  const reference::EffectSet model_effects =
      *effects - reference::EffectSet{reference::Effect::kDepthTest};
  out.depth_test = effects->Has(reference::Effect::kDepthTest);

  // The model's formula with the case's corrections made (checked against it on load).
  std::optional<reference::Composition> formula;
  if (!spec.golden) {
    if (!binding.model) return Fail(binding.path + ": the shader has no model");
    Result<reference::Composition> corrected =
        reference::Corrected(*binding.model, spec.corrections);
    if (!corrected) return Fail(At(spec.where, corrected.error().message));
    formula = *std::move(corrected);
  }

  const Scene& scene = spec.scene;
  out.meshes.reserve(scene.objects.size());
  for (const Object& object : scene.objects) {
    const ValueMap quantities = ComputeQuantities(scene, object);
    auto uniforms = ResolveUniforms(binding, interface, spec, quantities, build.own_shader);
    if (!uniforms) return std::unexpected(uniforms.error());
    if (out.meshes.empty()) out.changed_initializers = std::move(uniforms->changed_initializers);
    // The reference may also read the scene itself (the defect options need it).
    for (const auto& [name, value] : quantities) {
      uniforms->reference["scene." + name] = value.RoundedToFloat();
    }
    if (!spec.golden) {
      auto model = reference::MakeModel(*formula, uniforms->reference, model_effects);
      if (!model) return Fail(LocateModelError(binding, model.error().message));
      out.models.push_back(std::move(*model));
    }
    out.meshes.push_back(BuildMesh(object.quad));
    out.reference_uniforms.push_back(std::move(uniforms->reference));
    out.program_uniforms.push_back(std::move(uniforms->program));
  }
  return out;
}

Result<std::vector<AttributeBinding>> BindAttributes(const ShaderBinding& binding,
                                                     const ShaderInterface& interface,
                                                     const OwnShader* own_shader) {
  std::vector<AttributeBinding> attributes;
  for (const InputInfo& input : interface.inputs) {
    const auto attribute = binding.attributes.find(input.name);
    if (attribute == binding.attributes.end()) {
      if (own_shader != nullptr && !own_shader->inputs.contains(input.name)) continue;
      return Fail(binding.path + ": vertex input '" + input.name +
                  "' has no entry in [attributes]");
    }
    attributes.push_back({input.location, attribute->second});
  }
  return attributes;
}

std::vector<DrawCall> DrawCallsOf(const CaseReference& case_reference,
                                  const std::vector<AttributeBinding>& attributes) {
  std::vector<DrawCall> draws;
  for (std::size_t i = 0; i < case_reference.meshes.size(); ++i) {
    draws.push_back(
        DrawCall{&case_reference.meshes[i], case_reference.program_uniforms[i], attributes});
  }
  return draws;
}

reference::DrawState DrawStateOf(const CaseReference& case_reference,
                                 const CaseDrawOptions& options) {
  return {.depth_test = case_reference.depth_test,
          .provoking_first = case_reference.provoking_first,
          .bands = options.bands,
          .actual = options.actual,
          .band_sample = 0};
}

Result<reference::ReferenceImage> DrawCaseReference(const CaseReference& case_reference,
                                                    const CaseSpec& spec,
                                                    const CaseDrawOptions& options) {
  const reference::DrawState state = DrawStateOf(case_reference, options);
  const Scene& scene = spec.scene;
  reference::ReferenceImage image = reference::ClearedImage(
      scene.width, scene.height, scene.clear_color,
      state.depth_test ? std::optional<double>(scene.clear_depth) : std::nullopt);
  for (std::size_t i = 0; i < case_reference.models.size(); ++i) {
    if (auto drawn =
            reference::Draw(*case_reference.models[i], case_reference.meshes[i], image, state,
                            options.query);
        !drawn) {
      return Fail(spec.path + ": " + drawn.error().message);
    }
  }
  return image;
}

}  // namespace shadecheck
