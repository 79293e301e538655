#include "harness/grade/formulas.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace shadecheck {
namespace {

using ::testing::ElementsAre;
using reference::Correction;
using reference::CorrectionSet;

const std::vector<std::string> kBoth = {"as_written", "fixed"};

ShaderBinding Directional() {
  ShaderBinding binding;
  binding.name = "directional";
  binding.corrections = {{"gate_specular", {Correction::kGateSpecular}},
                         {"renormalize_normal", {Correction::kRenormalizeNormal}}};
  return binding;
}

CaseSpec DefectCase() {
  CaseSpec spec;
  spec.id = "directional/defects/directional_ungated_specular";
  spec.shader = "directional";
  spec.corrections = {Correction::kGateSpecular};
  spec.expect_xfail = true;
  spec.expect_reason = "lecture defect 4";
  return spec;
}

std::vector<std::string> Names(const std::vector<CaseFormula>& formulas) {
  std::vector<std::string> names;
  for (const CaseFormula& f : formulas) {
    std::string name = f.name;
    for (const std::string& c : f.corrections) name += " " + c;
    names.push_back(name);
  }
  return names;
}

TEST(Formulas, PlainCaseIsTheLecturesThenEveryCombinationOfCorrectionsFewestFirst) {
  CaseSpec spec;
  spec.shader = "directional";
  const auto formulas = FormulasFor(spec, Directional(), kBoth);
  EXPECT_THAT(Names(formulas),
              ElementsAre("as_written", "fixed gate_specular", "fixed renormalize_normal",
                          "fixed gate_specular renormalize_normal"));
  EXPECT_TRUE(formulas[0].spec.corrections.empty());
  EXPECT_EQ(formulas[3].spec.corrections,
            (CorrectionSet{Correction::kGateSpecular, Correction::kRenormalizeNormal}));
}

TEST(Formulas, DefectCaseUnderTheLecturesFormulaDropsItsCorrectionsAndIsExpectedToPass) {
  const auto formulas = FormulasFor(DefectCase(), Directional(), kBoth);
  ASSERT_FALSE(formulas.empty());
  EXPECT_EQ(formulas[0].name, "as_written");
  EXPECT_TRUE(formulas[0].spec.corrections.empty());
  for (const CaseFormula& f : formulas) EXPECT_FALSE(f.spec.expect_xfail) << f.name;
  // The case as written (the gate) is one of the fixed formulas, not repeated.
  EXPECT_THAT(Names(formulas),
              ElementsAre("as_written", "fixed gate_specular", "fixed renormalize_normal",
                          "fixed gate_specular renormalize_normal"));
}

TEST(Formulas, AnOptionOfAlternativeFixesTakesEachInTurnInEveryCombination) {
  ShaderBinding binding = Directional();
  binding.corrections["renormalize_normal"] = {Correction::kRenormalizeNormal,
                                               Correction::kNormalizeFragmentOnly};
  CaseSpec spec;
  spec.shader = "directional";
  const auto formulas = FormulasFor(spec, binding, kBoth);
  EXPECT_THAT(Names(formulas),
              ElementsAre("as_written", "fixed gate_specular", "fixed renormalize_normal",
                          "fixed renormalize_normal=fragment_only",
                          "fixed gate_specular renormalize_normal",
                          "fixed gate_specular renormalize_normal=fragment_only"));
  EXPECT_EQ(formulas[5].spec.corrections,
            (CorrectionSet{Correction::kGateSpecular, Correction::kNormalizeFragmentOnly}));
}

TEST(Formulas, OnlyFixedAcceptedLeavesTheLecturesOut) {
  const auto formulas = FormulasFor(DefectCase(), Directional(), std::vector<std::string>{"fixed"});
  EXPECT_THAT(Names(formulas), ElementsAre("fixed gate_specular", "fixed renormalize_normal",
                                           "fixed gate_specular renormalize_normal"));
}

TEST(Formulas, OnlyLectureAcceptedIsTheLecturesAlone) {
  const auto formulas =
      FormulasFor(DefectCase(), Directional(), std::vector<std::string>{"as_written"});
  EXPECT_THAT(Names(formulas), ElementsAre("as_written"));
}

TEST(Formulas, DefectCaseWhoseProvokingVertexIsNoCorrectionKeepsItAsAFixedFormula) {
  // flat_first_vertex: the slide's claim (the first vertex's colour), which no shader controls.
  ShaderBinding flat;
  flat.name = "flat";
  CaseSpec spec;
  spec.shader = "flat";
  spec.reference_provoking_vertex = ProvokingVertex::kFirst;
  spec.expect_xfail = true;
  const auto formulas = FormulasFor(spec, flat, kBoth);
  EXPECT_THAT(Names(formulas), ElementsAre("as_written", "fixed provoking_vertex"));
  EXPECT_FALSE(formulas[0].spec.reference_provoking_vertex);
}

TEST(Formulas, ShaderWithoutDefectsIsJudgedByTheLecturesWhateverIsAccepted) {
  ShaderBinding ambient;
  ambient.name = "ambient";
  CaseSpec spec;
  spec.shader = "ambient";
  EXPECT_THAT(Names(FormulasFor(spec, ambient, kBoth)), ElementsAre("as_written"));
  EXPECT_THAT(Names(FormulasFor(spec, ambient, std::vector<std::string>{"fixed"})),
              ElementsAre("as_written"));
}

}  // namespace
}  // namespace shadecheck
