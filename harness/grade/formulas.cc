#include "harness/grade/formulas.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>

namespace shadecheck {
namespace {

constexpr std::array<std::string_view, 2> kFormulaNames = {kAsWrittenFormula, kFixedFormula};

bool Accepts(std::span<const std::string> accepted, std::string_view name) {
  return std::find(accepted.begin(), accepted.end(), name) != accepted.end();
}

}  // namespace

std::span<const std::string_view> FormulaNames() { return kFormulaNames; }

std::vector<std::string> DefaultFormulas() { return {kFormulaNames.begin(), kFormulaNames.end()}; }

std::vector<CaseFormula> FormulasFor(const CaseSpec& spec, const ShaderBinding& binding,
                                     std::span<const std::string> accepted) {
  CaseSpec lecture = spec;
  lecture.expect_xfail = false;
  lecture.expect_reason.clear();
  if (spec.expect_xfail) {
    lecture.corrections = {};
    lecture.reference_provoking_vertex.reset();
  }
  for (const auto& [option, fixes] : binding.corrections) lecture.corrections.Clear(option);

  std::vector<CaseFormula> formulas;
  const auto add = [&formulas](std::string_view name, std::vector<std::string> corrections,
                               CaseSpec formula_spec) {
    for (const CaseFormula& f : formulas) {
      if (f.spec.corrections == formula_spec.corrections &&
          f.spec.reference_provoking_vertex == formula_spec.reference_provoking_vertex) {
        return;
      }
    }
    formulas.push_back({std::string(name), std::move(corrections), std::move(formula_spec)});
  };
  if (Accepts(accepted, kAsWrittenFormula)) add(kAsWrittenFormula, {}, lecture);
  if (!Accepts(accepted, kFixedFormula)) return formulas;

  // Every non-empty combination of the corrections, fewest first, then in binding order; an
  // option with alternative values takes each in turn (the first fix before the others).
  const std::vector<std::pair<std::string, std::vector<reference::Correction>>> corrections(
      binding.corrections.begin(), binding.corrections.end());
  const std::size_t n = corrections.size();
  std::vector<std::size_t> subsets;
  for (std::size_t mask = 1; mask < (std::size_t{1} << n); ++mask) subsets.push_back(mask);
  std::stable_sort(subsets.begin(), subsets.end(), [](std::size_t a, std::size_t b) {
    return std::popcount(a) < std::popcount(b);
  });
  for (const std::size_t mask : subsets) {
    std::vector<std::size_t> chosen;
    for (std::size_t i = 0; i < n; ++i) {
      if ((mask >> i & 1U) != 0) chosen.push_back(i);
    }
    // pick[k]: which alternative of corrections[chosen[k]], counted like an odometer.
    std::vector<std::size_t> pick(chosen.size(), 0);
    while (true) {
      CaseSpec fixed = lecture;
      std::vector<std::string> names;
      for (std::size_t k = 0; k < chosen.size(); ++k) {
        const auto& [option, fixes] = corrections[chosen[k]];
        fixed.corrections.Set(fixes[pick[k]]);
        names.push_back(pick[k] == 0 ? option
                                     : option + "=" +
                                           std::string(reference::CorrectionValue(fixes[pick[k]])));
      }
      add(kFixedFormula, std::move(names), std::move(fixed));
      std::size_t k = chosen.size();
      while (k > 0 && ++pick[k - 1] == corrections[chosen[k - 1]].second.size()) pick[--k] = 0;
      if (k == 0) break;
    }
  }
  if (spec.expect_xfail) {
    CaseSpec as_written = spec;
    as_written.expect_xfail = false;
    as_written.expect_reason.clear();
    std::vector<std::string> names;
    for (const reference::Correction c : spec.corrections.Items()) {
      names.emplace_back(reference::CorrectionOption(c));
    }
    if (spec.reference_provoking_vertex) names.emplace_back(kProvokingVertexOption);
    std::ranges::sort(names);  // by option, as the file's [reference] table is read
    add(kFixedFormula, std::move(names), std::move(as_written));
  }
  // A shader without defects has no fixed variant: its formula is the lecture's.
  if (formulas.empty()) add(kAsWrittenFormula, {}, lecture);
  return formulas;
}

}  // namespace shadecheck
