// The mutation check's plain parts: its statuses' table and a gap's hint. The check itself runs
// through glslang and OSMesa in tests/e2e/mutation_test.cc.
#include "harness/mutate/mutation_run.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(MutantStatuses, TheDocsTableListsEveryStatusInTheTablesOrder) {
  std::ifstream in(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "docs" / "own-assignment.md");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::regex row(R"(\n\| `([a-z ]+)` \| [^\n]* \| (killed|not killed|left out) \|)");
  std::vector<std::string> documented;
  std::vector<std::string> scored;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator();
       ++it) {
    documented.push_back((*it)[1]);
    scored.push_back((*it)[2]);
  }
  std::vector<std::string> names;
  std::vector<std::string> in_score;
  for (const MutantStatusInfo& info : kMutantStatuses) {
    names.emplace_back(info.name);
    in_score.emplace_back(info.status == MutantStatus::kKilled ? "killed"
                          : info.scored                        ? "not killed"
                                                               : "left out");
  }
  EXPECT_EQ(documented, names);
  EXPECT_EQ(scored, in_score);
}

TEST(MutantStatuses, AMutantEquivalentOnTheseCasesOnlyIsScoredAndListed) {
  const MutantStatusInfo& info = StatusInfo(MutantStatus::kEquivalentOnTheseCases);
  EXPECT_EQ(info.name, "equivalent on these cases only");
  EXPECT_TRUE(info.scored);
  EXPECT_TRUE(info.listed);
  EXPECT_FALSE(StatusInfo(MutantStatus::kEquivalent).scored);
}

TEST(CaseGap, AValueEveryCaseSharesIsNamedWithWhatToChange) {
  const CaseGap gap{"s/front",
                    "the camera moved ([camera] eye and target)",
                    {{"viewPos", "camera.position", Value::Vec3(glm::dvec3(0.0))}}};
  EXPECT_EQ(gap.Hint(),
            "add a case where viewPos (camera.position) is not vec3(0.0, 0.0, 0.0) (every case "
            "has that): s/front with the camera moved ([camera] eye and target) tells this "
            "mutant from the shader");
}

TEST(CaseGap, AUniformNamedAsItsQuantityIsNamedOnce) {
  const CaseGap gap{"s/front",
                    "the camera turned ([camera] target)",
                    {{"view", "view", Value::Mat4(glm::dmat4(1.0))}}};
  EXPECT_THAT(gap.Hint(), ::testing::StartsWith("add a case where view is not the identity "));
}

TEST(CaseGap, InputsTheCasesGiveDifferentValuesAreNamedAsTheVariationChangesThem) {
  const CaseGap gap{"s/across",
                    "the vertex colours changed ([quad] color, color_b)",
                    {{"VertexColor", "color", std::nullopt}}};
  EXPECT_EQ(gap.Hint(),
            "add a case like s/across with the vertex colours changed ([quad] color, color_b): "
            "it changes VertexColor (color) and tells this mutant from the shader");
}

}  // namespace
}  // namespace shadecheck
