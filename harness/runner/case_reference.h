// Turning a case into what the reference draws: a model and a mesh per object of its scene, and
// the draw state. The runner, explain and the definedness check all start from it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/compile/shader_interface.h"
#include "harness/core/mesh.h"
#include "harness/core/result.h"
#include "harness/core/value.h"
#include "harness/runner/runner.h"
#include "reference/model.h"
#include "reference/rasterizer.h"

namespace shadecheck {

/// The reference's side of one case.
struct CaseReference {
  reference::DrawState state;        // bands on; depth test and provoking vertex as the case says
  std::vector<std::string> effects;  // the case's effect names, for the report
  std::vector<Mesh> meshes;          // one per object
  std::vector<std::unique_ptr<reference::ShaderModel>> models;  // one per object
  std::vector<ValueMap> reference_uniforms;  // one per object: what the model read (explain)
  std::vector<ValueMap> program_uniforms;    // one per object: what the GPU is given
  // Uniforms kept at their initialisers that the program initialises otherwise than
  // `expected_initializers` (ResolvedUniforms::changed_initializers; the same for every object).
  std::vector<ChangedInitializer> changed_initializers;
};

/// The models and meshes of `spec`'s objects for the shader `binding` whose linked program has
/// `interface`, uniforms resolved as ResolveUniforms does with `expected_initializers`; fails
/// with the case's effect, uniform or model error.
Result<CaseReference> BuildCaseReference(const ShaderBinding& binding,
                                         const ShaderInterface& interface, const CaseSpec& spec,
                                         const ValueMap* expected_initializers = nullptr);

/// Every object of `reference` drawn in order with `state` into a cleared image of `spec`'s
/// scene; fails with `spec.path: ` and the rasteriser's message.
Result<reference::ReferenceImage> DrawCaseReference(const CaseReference& case_reference,
                                                    const CaseSpec& spec,
                                                    const reference::DrawState& state);

}  // namespace shadecheck
