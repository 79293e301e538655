// The formulas `grade` accepts for a case (docs/grading.md#accepted-formulas): the lecture's as
// written and, where the lecture has defects (docs/lecture-defects.md), its corrected variants, so
// that a student who fixes a defect does not lose the case.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/results/case_result.h"  // kAsWrittenFormula, kFixedFormula

namespace shadecheck {

/// The formula names a rubric may accept, in the order they are tried.
std::span<const std::string_view> FormulaNames();

/// What a shader accepts when the rubric does not say: every formula, in FormulaNames' order.
std::vector<std::string> DefaultFormulas();

/// One formula a case is judged by.
struct CaseFormula {
  std::string name;                      // kAsWrittenFormula or kFixedFormula
  // The binding's corrections it makes, in order: "option", or "option=value" for an option's
  // alternative fix after its first ("renormalize_normal=fragment_only").
  std::vector<std::string> corrections;
  CaseSpec spec;  // the case with this formula's corrections, expected to pass
};

/// The formulas `spec` is judged by under `accepted` (names of FormulaNames()), in the order they
/// are tried, without repeats. The lecture's is the case as written, without options that are
/// corrections; for an expected failure (a lecture-defect case, whose [reference] options switch
/// the reference to the intended lighting) it is the case without its [reference] options, no
/// longer expected to fail. The fixed ones add each non-empty combination of the binding's
/// corrections, fewest first, an option of several values taking each in turn; an expected failure's own options are among them. A shader without
/// corrections accepting only "fixed" is judged by the lecture's (it has no defect to fix).
std::vector<CaseFormula> FormulasFor(const CaseSpec& spec, const ShaderBinding& binding,
                                     std::span<const std::string> accepted);

}  // namespace shadecheck
