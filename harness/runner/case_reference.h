// Turning a case into a draw: for the reference a model and a mesh per object of its scene and
// the draw state, for the GPU the uniforms, attributes and draw calls of the same objects. This is
// the one assembly of a case's draw: with the default options it is the draw `run` judges the case
// by, whoever asks for it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/compile/shader_interface.h"
#include "core/mesh.h"
#include "core/result.h"
#include "core/value.h"
#include "harness/render/renderer.h"
#include "harness/runner/uniforms.h"
#include "reference/effects.h"
#include "reference/model.h"
#include "reference/rasterizer.h"

namespace shadecheck {

/// How DrawCaseReference draws a case beyond what the case says (its depth test and provoking
/// vertex); the defaults are `run`'s.
struct CaseDrawOptions {
  bool bands = true;  // each pixel's band, which the verdict comes from; false: the value alone
  const std::vector<float>* actual = nullptr;  // the GPU's image (reference::DrawState::actual)
  reference::DrawQuery query;                  // what the draw asks beyond its image
};

/// The reference's side of one case.
struct CaseReference {
  bool depth_test = false;           // as the case's effects say
  bool provoking_first = false;      // the reference's provoking vertex, as the case says
  std::vector<std::string> effects;  // the case's effect names, for the report
  std::vector<Mesh> meshes;          // one per object
  std::vector<std::unique_ptr<reference::ShaderModel>> models;  // one per object; none if golden
  std::vector<ValueMap> reference_uniforms;  // one per object: the values the model read
  std::vector<ValueMap> program_uniforms;    // one per object: what the GPU is given
  // Uniforms kept at their initialisers that the program initialises otherwise than
  // the own shader (ResolvedUniforms::changed_initializers; the same for every object).
  std::vector<ChangedInitializer> changed_initializers;
};

/// How BuildCaseReference departs from `run`'s draw of a case; the defaults are `run`'s.
struct CaseReferenceOptions {
  // The binding's own shader, which gives uniforms bound to kInitializer their values and
  // tells what the program adds beyond it (ResolveUniforms); nullptr: the interface drawn is
  // its, which is right when the program drawn is the binding's own shader.
  const OwnShader* own_shader = nullptr;
  // The effects to simulate instead of CaseEffects', for weighing whole formulas on scenes no
  // case file declares: those of them the binding's model implements; the depth test still as
  // the scene says.
  std::optional<reference::EffectSet> effects;
};

/// The models and meshes of `spec`'s objects for the shader `binding` whose linked program has
/// `interface`, uniforms resolved as ResolveUniforms does; fails with the case's effect, uniform
/// or model error.
Result<CaseReference> BuildCaseReference(const ShaderBinding& binding,
                                         const ShaderInterface& interface, const CaseSpec& spec,
                                         const CaseReferenceOptions& options = {});

/// The mesh attribute `binding` gives each vertex input of `interface`, in the interface's order.
/// An input the program adds beyond `own_shader` (nullptr: `interface` is the own shader's) and
/// [attributes] leaves out is fed no array: it reads GL's current attribute value, (0, 0, 0, 1)
/// (the renderer's kCurrentAttribute). Fails naming the first of the own shader's inputs that
/// [attributes] leaves out.
Result<std::vector<AttributeBinding>> BindAttributes(const ShaderBinding& binding,
                                                     const ShaderInterface& interface,
                                                     const OwnShader* own_shader = nullptr);

/// The GPU's draw of each object of `case_reference`, in order, with its program uniforms and
/// `attributes`. The draws point into its meshes: it must outlive them and not move.
std::vector<DrawCall> DrawCallsOf(const CaseReference& case_reference,
                                  const std::vector<AttributeBinding>& attributes);

/// The state of a draw of `case_reference` with `options`.
reference::DrawState DrawStateOf(const CaseReference& case_reference,
                                 const CaseDrawOptions& options = {});

/// Every object of `case_reference` drawn in order with `options` into a cleared image of
/// `spec`'s scene; fails with `spec.path: ` and the rasteriser's message.
Result<reference::ReferenceImage> DrawCaseReference(const CaseReference& case_reference,
                                                    const CaseSpec& spec,
                                                    const CaseDrawOptions& options = {});

}  // namespace shadecheck
