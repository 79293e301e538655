#include "reference/correction.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/lecture_models.h"
namespace shadecheck::reference {
namespace {

using ::testing::ElementsAre;


TEST(CorrectionTest, EachIsNamedByTheOptionAndValueFilesWrite) {
  EXPECT_EQ(CorrectionNamed("renormalize_normal", "true"), Correction::kRenormalizeNormal);
  EXPECT_EQ(CorrectionNamed("renormalize_normal", "fragment_only"),
            Correction::kNormalizeFragmentOnly);
  EXPECT_EQ(CorrectionNamed("gate_specular", "true"), Correction::kGateSpecular);
  EXPECT_EQ(CorrectionNamed("fog_space", "eye"), Correction::kFogSpaceEye);
  EXPECT_EQ(CorrectionNamed("normal_transform", "inverse_transpose"),
            Correction::kInverseTransposeNormal);
  EXPECT_EQ(CorrectionNamed("light_vector_from", "eye_position"), Correction::kLightVectorFromEye);
  EXPECT_EQ(CorrectionOption(Correction::kNormalizeFragmentOnly), "renormalize_normal");
  EXPECT_EQ(CorrectionValue(Correction::kNormalizeFragmentOnly), "fragment_only");
}

TEST(CorrectionTest, TheValueLeavingThePartAsWrittenOrAnotherIsNone) {
  EXPECT_FALSE(CorrectionNamed("gate_specular", "false"));
  EXPECT_FALSE(CorrectionNamed("gate_specular", "yes"));
  EXPECT_FALSE(CorrectionNamed("fix_all", "true"));
}

TEST(CorrectionTest, ChoicesListTheValueAsWrittenFirst) {
  EXPECT_THAT(CorrectionChoices("renormalize_normal"),
              ElementsAre("false", "true", "fragment_only"));
  EXPECT_THAT(CorrectionChoices("light_vector_from"),
              ElementsAre("object_position", "eye_position"));
  EXPECT_TRUE(CorrectionChoices("fix_all").empty());
}

TEST(CorrectionTest, EveryOptionHasChoicesAndNamesItsCorrections) {
  for (const std::string_view option : kCorrectionOptions) {
    const std::vector<std::string_view> choices = CorrectionChoices(option);
    ASSERT_GE(choices.size(), 2U) << option;
    for (std::size_t i = 1; i < choices.size(); ++i) {
      const std::optional<Correction> c = CorrectionNamed(option, choices[i]);
      ASSERT_TRUE(c) << option << " = " << choices[i];
      EXPECT_EQ(CorrectionOption(*c), option);
      EXPECT_EQ(CorrectionValue(*c), choices[i]);
    }
  }
}

TEST(CorrectionTest, RenormalizingANormalNormalisedPerVertexNormalisesItInBothStages) {
  auto c = Corrected(Lecture("directional"), {Correction::kRenormalizeNormal});
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->normal.normalize, NormalizeAt::kBoth);
}

TEST(CorrectionTest, NormalizingInTheFragmentStageOnlyLeavesTheVertexStagesNormal) {
  auto c = Corrected(Lecture("directional"), {Correction::kNormalizeFragmentOnly});
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->normal.normalize, NormalizeAt::kFragment);
}

TEST(CorrectionTest, EachEditsItsPart) {
  EXPECT_TRUE(Corrected(Lecture("directional"), {Correction::kGateSpecular})->specular.gate);
  EXPECT_EQ(Corrected(Lecture("fog"), {Correction::kFogSpaceEye})->fog->space, FogSpace::kEye);
  EXPECT_EQ(Corrected(Lecture("gouraud"), {Correction::kInverseTransposeNormal})->normal.transform,
            NormalMatrix::kInverseTranspose);
  EXPECT_EQ(Corrected(Lecture("point_vertex"), {Correction::kLightVectorFromEye})->light.surface,
            Surface::kEye);
}

TEST(CorrectionTest, NoneLeavesTheCompositionAsWritten) {
  EXPECT_EQ(*Corrected(Lecture("spot"), {}), Lecture("spot"));
}

/// A lecture composition and a correction of a part it lacks, with what the part needs.
struct Mismatch {
  std::string_view model;
  Correction correction;
  std::string_view needs;
};

constexpr std::string_view kNormalNeeds = "lit per fragment, the normal not yet normalised there";
constexpr std::string_view kGateNeeds = "a specular and a diffuse term, ungated";

constexpr Mismatch kMismatches[] = {
    {"ambient", Correction::kGateSpecular, kGateNeeds},
    {"flat", Correction::kRenormalizeNormal, kNormalNeeds},
    {"smooth", Correction::kNormalizeFragmentOnly, kNormalNeeds},
    {"fog", Correction::kRenormalizeNormal, kNormalNeeds},
    {"gouraud", Correction::kRenormalizeNormal, kNormalNeeds},  // lit per vertex
    {"phong", Correction::kRenormalizeNormal, kNormalNeeds},    // normalised per fragment
    {"point", Correction::kGateSpecular, kGateNeeds},           // gated already
    {"point_vertex", Correction::kGateSpecular, kGateNeeds},
    {"spot", Correction::kFogSpaceEye, "a fog"},
    {"directional", Correction::kInverseTransposeNormal, "normal.matrix = \"mat3(model_view)\""},
    {"phong", Correction::kLightVectorFromEye, "a point light with light.surface = \"object\""},
};

TEST(CorrectionTest, ACorrectionOfAPartTheCompositionLacksFailsNamingIt) {
  for (const Mismatch& m : kMismatches) {
    SCOPED_TRACE(m.model);
    const auto c = Corrected(Lecture(m.model), {m.correction});
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error().message, "reference model '" + std::string(m.model) + "' has no part " +
                                     std::string(CorrectionOption(m.correction)) + " corrects (" +
                                     std::string(m.needs) + ")");
  }
  EXPECT_EQ(CorrectionMismatch(Lecture("point_vertex"), "light_vector_from"), std::nullopt);
}

TEST(CorrectionSetTest, HoldsOneValueOfEachOption) {
  CorrectionSet set{Correction::kRenormalizeNormal, Correction::kGateSpecular};
  set.Set(Correction::kNormalizeFragmentOnly);
  EXPECT_THAT(set.Items(),
              ElementsAre(Correction::kNormalizeFragmentOnly, Correction::kGateSpecular));
  set.Clear("renormalize_normal");
  EXPECT_EQ(set, CorrectionSet{Correction::kGateSpecular});
  set.Clear("gate_specular");
  EXPECT_TRUE(set.empty());
}

}  // namespace
}  // namespace shadecheck::reference
