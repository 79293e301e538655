// The uniform values of one draw of a case: what its binding, its [uniforms] and its shaders'
// initialisers give each uniform, for the GPU and the reference alike.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "core/value.h"
#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/compile/compiler.h"
#include "harness/compile/shader_interface.h"

namespace shadecheck {

/// A uniform the binding keeps at its shader's initialiser (kInitializer) whose initialiser in
/// the program under test differs from the one in the binding's own shader (the lecture's): the
/// lecture's value is the one tested, for the GPU and the reference alike.
struct ChangedInitializer {
  std::string uniform;
  Value submitted;  // the program's initialiser, rounded to float
  Value expected;   // the binding's own shader's, rounded to float
};

/// The uniform values of one draw: what the GPU is given and what the reference reads.
struct ResolvedUniforms {
  ValueMap program;    // uniforms the linked program has, rounded to float
  ValueMap reference;  // every bound, overridden or initialised uniform, rounded to float
  std::vector<ChangedInitializer> changed_initializers;  // in uniform-name order
};

/// The initialisers of `interface`'s uniforms (`uniform vec3 x = vec3(1.0);`), by name.
ValueMap InitializersOf(const ShaderInterface& interface);

/// The binding's own shader (the files beside its binding file: the lecture's), as a program
/// under test is judged against it: the initialisers the cases test, and what it has, so that a
/// uniform or input a program adds beyond it is told from one its binding forgot.
struct OwnShader {
  ValueMap initializers;                        // by uniform name, rounded to float
  std::set<std::string, std::less<>> uniforms;  // reflected names
  std::set<std::string, std::less<>> declared;  // declared, used or not (from the SPIR-V)
  std::set<std::string, std::less<>> inputs;    // reflected vertex input names
  StageSource vertex;                           // its sources name where it declares them
  StageSource fragment;

  /// Its parts of `compiled`, a program of its own files.
  static OwnShader Of(const CompiledProgram& compiled);
  /// Whether it has uniform `name`: reflected, or declared in its sources (one it leaves unused,
  /// which the compiler drops: in its SPIR-V, or the GLSL's text); an array's reflected
  /// `name[0]` is declared as `name`.
  bool HasUniform(std::string_view name) const;
};

/// Fails at the first uniform `binding`'s [uniforms] binds that its own shader (`own`) does not
/// have (OwnShader::HasUniform) and no corrected variant of it declares (a stage file of the same
/// name in the folder `fixed/` beside the binding file: the lecture's, docs/lecture-defects.md):
/// `path:line:col: [uniforms] binds 'x', which ... do not declare`. Such a binding describes
/// another shader than its own, and the uniform would be set on no program.
Result<void> CheckBoundUniformsDeclared(const ShaderBinding& binding, const OwnShader& own);

/// Resolves every uniform of `interface` for one object of `spec`'s scene: the case's override,
/// else the binding's quantity; a uniform bound to kInitializer takes `own_shader`'s initialiser
/// (so that a submission's initialiser changes nothing tested; nullptr: `interface` is the own
/// shader's); any other uniform, its initialiser in `interface`. A default-block uniform that
/// none of these sets and `own_shader` lacks is left out of both maps: the GPU keeps GL's value
/// for it (its initialiser, else 0) and the reference never reads it. Fails naming the uniform
/// when none applies to one of the own shader's, or the types differ.
Result<ResolvedUniforms> ResolveUniforms(const ShaderBinding& binding,
                                         const ShaderInterface& interface, const CaseSpec& spec,
                                         const ValueMap& quantities,
                                         const OwnShader* own_shader = nullptr);

}  // namespace shadecheck
