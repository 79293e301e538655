// Variations of a case, one scene quantity or uniform at a time, for telling a mutant that is
// equivalent on a suite's cases from one that is equivalent on every case (mutation_run.h).
//
// A variation is a case one could write: the scene changed in case-file terms (the camera
// turned, the light moved, ...) or one [uniforms] value changed. Which variations a case gets
// follows from its shader's binding: a scene variation is kept only if it changes the value of
// some uniform the binding maps to a scene quantity, or a vertex input's mesh attribute; a
// uniform the binding gives a value of its own, or the case overrides, gets a variation of that
// value. No shader's names are written here, and nothing is random.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/value.h"
#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"

namespace shadecheck {

/// One variation of a case.
struct CaseVariation {
  std::string what;  // in case-file terms: "the camera turned ([camera] target)"
  CaseSpec spec;     // the case varied; its id is the case's
  // The binding's uniforms whose values the variation changes, in name order, with their new
  // values for the case's first object (as the GPU gets them, rounded to float).
  ValueMap uniforms;
  std::vector<std::string> inputs;  // vertex inputs whose values it changes, in name order
};

/// Every variation of `spec` that changes something its shader `binding` reads, in a fixed
/// order: the camera, the projection, the object, the light, the scene's ambient and material,
/// the quad's attributes, then the binding's and the case's own uniform values by name.
std::vector<CaseVariation> CaseVariations(const ShaderBinding& binding, const CaseSpec& spec);

/// The value `uniform` takes in `spec` for its first object, rounded to float: the case's
/// override, else the binding's value or quantity; none when the binding keeps it at the
/// shader's initialiser or does not bind it (then the value is the shader's, not the case's).
std::optional<Value> CaseUniformValue(const ShaderBinding& binding, const CaseSpec& spec,
                                      std::string_view uniform);

/// `value` as a hint names it: "the identity" for an identity matrix, else GlslSpelling.
std::string HintSpelling(const Value& value);

}  // namespace shadecheck
