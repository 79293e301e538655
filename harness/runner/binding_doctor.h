// When a suite's own shader fails one of its own cases, the binding file is the likely mistake,
// not the shader: the doctor looks for one key of the binding whose change makes the case pass
// (docs/own-assignment.md#when-your-own-shader-fails).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/cases/binding_edits.h"
#include "harness/cases/case_file.h"
#include "harness/cases/suite.h"
#include "harness/runner/runner.h"

namespace shadecheck {

/// Searches one-key changes of a binding (OneKeyEdits) for a failing case of its own shader.
class BindingDoctor {
 public:
  /// Draws with `compiler` and `renderer` as the run it explains does, with its front ends and
  /// strictness.
  BindingDoctor(const Compiler& compiler, Renderer& renderer, std::vector<Frontend> frontends,
                bool strict);

  /// What to add to the message of `spec`'s failing result: that the binding's own shader fails
  /// it, and each change of one key of the binding file under which it passes, or that none
  /// does. Empty when the shader is not the binding's own (--shaders, a submission) or the case
  /// is golden. The changes that made an earlier case of the shader pass are tried first; a
  /// shader whose first kMaxSearches failing cases no change made pass is not searched again.
  std::string Explain(const Suite& suite, const CaseSpec& spec);

  static constexpr int kMaxSearches = 2;

 private:
  /// The edits of `edits` under which `spec` passes.
  std::vector<const BindingEdit*> Passing(const Suite& suite, const CaseSpec& spec,
                                          const std::vector<const BindingEdit*>& edits);

  struct ShaderMemory {
    bool made = false;               // whether `edits` (or `error`) is made
    std::vector<BindingEdit> edits;  // every one-key change
    std::vector<std::size_t> fixes;  // the ones that made an earlier case pass
    int searches = 0;                // full searches made
    std::string error;               // why the edits could not be made
  };

  Runner runner_;
  std::map<std::string, ShaderMemory, std::less<>> memory_;
};

}  // namespace shadecheck
