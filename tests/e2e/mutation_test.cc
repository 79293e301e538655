// The mutation check end to end through real glslang and OSMesa on the project's cases.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/cases/suite_loader.h"
#include "harness/mutate/mutation_run.h"
#include "harness/mutate/mutator.h"
#include "tests/support/temp_folder.h"
#include "tests/support/gl_session.h"
#include "tests/support/project_suite.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

using testing::TheCompiler;
using testing::TheRenderer;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

// The score every lecture shader's cases should reach: at most one scored mutant in twenty
// may survive (issue 5's target for a suite strong enough to catch wrong shaders).
constexpr double kMinScore = 0.95;

std::string ReadFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

using testing::ProjectSuite;

// The generated mutant of directional.frag by `op` at `line` (the first, if several).
Mutant DirectionalMutant(const std::string& op, int line) {
  const std::vector<std::string> only{op};
  auto mutants = MutateStage(Stage::kFragment, "directional.frag",
                             ReadFile(kProject / "shaders" / "directional.frag"), only);
  EXPECT_TRUE(mutants) << mutants.error().message;
  if (mutants) {
    for (const Mutant& m : *mutants) {
      if (m.line == line) return m;
    }
  }
  ADD_FAILURE() << "no " << op << " mutant on line " << line;
  return {};
}

// A hand-made mutant: directional.frag with `from` replaced by `to`.
Mutant EditedDirectional(const std::string& from, const std::string& to) {
  Mutant m;
  m.stage = Stage::kFragment;
  m.file = "directional.frag";
  m.op = "by-hand";
  m.text = ReadFile(kProject / "shaders" / "directional.frag");
  const size_t at = m.text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in directional.frag";
  if (at != std::string::npos) m.text.replace(at, from.size(), to);
  return m;
}

MutantOutcome RunOne(const Mutant& mutant) {
  const Mutant mutants[] = {mutant};
  auto result = RunMutants(ProjectSuite(), "directional", mutants, TheCompiler(), TheRenderer());
  EXPECT_TRUE(result) << result.error().message;
  if (!result || result->outcomes.size() != 1) return {};
  return result->outcomes.front();
}

TEST(Mutation, RemovingTheDiffuseClampIsKilledByABackLitCase) {
  const Mutant mutant = DirectionalMutant("remove-clamp", 27);
  ASSERT_EQ(mutant.description,
            "line 27: max(0.0, dot(Normal, LightDirection)) \u2192 dot(Normal, LightDirection)");
  const MutantOutcome outcome = RunOne(mutant);
  EXPECT_EQ(outcome.status, MutantStatus::kKilled) << outcome.detail;
  EXPECT_THAT(outcome.case_id, StartsWith("directional/"));
  EXPECT_THAT(outcome.detail, StartsWith("fail: max error "));
}

TEST(Mutation, SwappingTheArgumentsOfMaxIsEquivalent) {
  const Mutant mutant = DirectionalMutant("swap-arguments", 27);
  ASSERT_EQ(mutant.description,
            "line 27: max(0.0, dot(Normal, LightDirection)) \u2192 "
            "max(dot(Normal, LightDirection), 0.0)");
  EXPECT_EQ(RunOne(mutant).status, MutantStatus::kEquivalent);
}

TEST(Mutation, ARewriteWithTheSameOutputIsEquivalentWhateverItsText) {
  // No operator makes this one: equivalence is judged on the images, not on the text.
  const MutantOutcome outcome = RunOne(EditedDirectional(
      "max(0.0, dot(Normal, LightDirection))", "max(dot(LightDirection, Normal), 0.0) * 1.0"));
  EXPECT_EQ(outcome.status, MutantStatus::kEquivalent) << outcome.detail;
}

TEST(Mutation, AChangeWithinTheBandSurvives) {
  // One float ULP more diffuse (x * (1 + 2^-23)) changes some pixels' bits but stays inside
  // every band (saturated pixels stay at 1).
  const MutantOutcome outcome = RunOne(
      EditedDirectional("vec3 scatteredLight = Ambient + LightColor * diffuse;",
                        "vec3 scatteredLight = Ambient + LightColor * (diffuse * 1.00000012);"));
  EXPECT_EQ(outcome.status, MutantStatus::kSurvived) << outcome.detail;
}

TEST(Mutation, AChangeOfTwoToTheMinusTwentyIsKilled) {
  // 2^-20 (about 1e-6) was within the old fixed tolerance (2^-13); the bands from GLSL's
  // precision rules are a few ULPs wide, so it now fails.
  const MutantOutcome outcome = RunOne(EditedDirectional(
      "FragColor = vec4(rgb, Color.a);", "FragColor = vec4(rgb + 1.0 / 1048576.0, Color.a);"));
  EXPECT_EQ(outcome.status, MutantStatus::kKilled) << outcome.detail;
}

TEST(Mutation, AMutantThatDoesNotCompileIsStillborn) {
  const MutantOutcome outcome =
      RunOne(EditedDirectional("float diffuse = max(0.0, dot(Normal, LightDirection));",
                               "float diffuse = max(0.0, dot(Normal, LightDirection))"));
  EXPECT_EQ(outcome.status, MutantStatus::kStillborn);
  EXPECT_THAT(outcome.detail, HasSubstr("directional.frag:29: error: "));
}

TEST(Mutation, AMutantThatCompilesButErrsAtRunTimeIsKilled) {
  // The program links, but the binding's value for the retyped uniform does not fit: every case
  // errs.
  Mutant mutant = EditedDirectional("uniform vec3 Ambient;", "uniform vec4 Ambient;");
  const std::string use = "Ambient + LightColor";
  mutant.text.replace(mutant.text.find(use), use.size(), "Ambient.rgb + LightColor");
  const MutantOutcome retyped = RunOne(mutant);
  EXPECT_EQ(retyped.status, MutantStatus::kKilled);
  EXPECT_THAT(retyped.detail, StartsWith("error: "));
  EXPECT_THAT(retyped.detail, HasSubstr("uniform 'Ambient' (vec4) is bound to 'ambient.rgb', "
                                        "which is a vec3"));
}

TEST(Mutation, AMutantWithAUniformTheBindingLacksIsJudgedWithGlsZero) {
  // A uniform the lecture's shader lacks is 0, as GL leaves it: here the specular term vanishes,
  // so the mutant is killed by its image, not by an error.
  Mutant mutant =
      EditedDirectional("uniform float Strength;", "uniform float Strength;\nuniform float Extra;");
  const std::string use = "* specular * Strength;";
  mutant.text.replace(mutant.text.find(use), use.size(), "* specular * Strength * Extra;");
  const MutantOutcome with_uniform = RunOne(mutant);
  EXPECT_EQ(with_uniform.status, MutantStatus::kKilled);
  EXPECT_THAT(with_uniform.detail, Not(StartsWith("error: ")));
}

TEST(Mutation, AnOriginalThatFailsItsCasesIsAnError) {
  const TempFolder folder;
  for (const auto& entry : fs::directory_iterator(kProject / "shaders")) {
    if (entry.is_regular_file())
      fs::copy_file(entry.path(), folder.root() / entry.path().filename());
  }
  std::string text = ReadFile(kProject / "shaders" / "directional.frag");
  const std::string clamped = "max(0.0, dot(Normal, LightDirection))";
  text.replace(text.find(clamped), clamped.size(), "dot(Normal, LightDirection)");
  folder.Write("directional.frag", text);
  auto result =
      MutateShader(ProjectSuite(folder.root()), "directional", TheCompiler(), TheRenderer());
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message,
              StartsWith("directional: the original shader does not pass case directional/"));
}

TEST(Mutation, UnknownShaderIsAnError) {
  auto result = MutateShader(ProjectSuite(), "toon", TheCompiler(), TheRenderer());
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().message, "unknown shader 'toon'");
}

TEST(Mutation, ShaderWithoutCasesIsAnError) {
  Suite suite = ProjectSuite();
  std::erase_if(suite.cases, [](const CaseSpec& spec) { return spec.shader == "ambient"; });
  auto result = MutateShader(suite, "ambient", TheCompiler(), TheRenderer());
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().message, "shader 'ambient' has no cases");
}

TEST(Mutation, ScratchFoldersAreRemoved) {
  RunOne(DirectionalMutant("nudge-constant", 37));
  const std::string ours = "shadecheck-mutate-" + std::to_string(::getpid()) + "-";
  for (const auto& entry : fs::directory_iterator(fs::temp_directory_path())) {
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(StartsWith(ours)));
  }
}

// examples/tutorial-phong on `cases` (its own cases/ when empty).
Suite TutorialSuite(const std::string& cases = "") {
  SuiteChoice choice;
  choice.suites = {(kProject / "examples" / "tutorial-phong").string()};
  choice.cases = cases;
  auto suite = LoadSuite(choice, {}, [] { return Result<fs::path>(kProject); });
  EXPECT_TRUE(suite) << suite.error().message;
  return suite ? *suite : Suite{};
}

// The tutorial's cases copied with every camera at the origin looking down -z (view the
// identity, viewPos 0): tests/mutate/identity_view_cases.
Suite IdentityViewSuite() {
  return TutorialSuite((kProject / "tests" / "mutate" / "identity_view_cases").string());
}

// The tutorial's mutant whose description ends with `change`; fails if not exactly one does.
Mutant TutorialMutant(const Suite& suite, const std::string& change) {
  auto mutants = ShaderMutants(suite, "tutorial_phong", CheckOperatorNames());
  EXPECT_TRUE(mutants) << mutants.error().message;
  std::vector<Mutant> found;
  std::string seen;
  if (mutants) {
    for (const Mutant& m : *mutants) {
      if (!m.description.ends_with(change)) continue;
      found.push_back(m);
      seen += "\n  " + m.op + " " + std::to_string(m.column) + " " + m.description;
    }
  }
  EXPECT_EQ(found.size(), 1u) << "mutants with '" << change << "':" << seen;
  return found.empty() ? Mutant{} : found.front();
}

MutantOutcome RunTutorial(const Suite& suite, const Mutant& mutant,
                          const MutationOptions& options = {}) {
  const Mutant mutants[] = {mutant};
  auto result =
      RunMutants(suite, "tutorial_phong", mutants, TheCompiler(), TheRenderer(), nullptr, options);
  EXPECT_TRUE(result) << result.error().message;
  if (!result || result->outcomes.size() != 1) return {};
  return result->outcomes.front();
}

constexpr const char* kDroppedView = "line 18: projection * view \u2192 projection";
constexpr const char* kIgnoredViewPos = "viewPos - FragPos \u2192 -FragPos";

TEST(EquivalentOnTheseCases, ADroppedViewIsKilledByTheTutorialsOwnCases) {
  const Suite suite = TutorialSuite();
  EXPECT_EQ(RunTutorial(suite, TutorialMutant(suite, kDroppedView)).status, MutantStatus::kKilled);
}

TEST(EquivalentOnTheseCases, ADroppedViewOnIdentityViewsIsEquivalentWithoutTheProbe) {
  const Suite suite = IdentityViewSuite();
  const MutantOutcome outcome = RunTutorial(suite, TutorialMutant(suite, kDroppedView),
                                            {.precision = {}, .probe_equivalents = false});
  EXPECT_EQ(outcome.status, MutantStatus::kEquivalent);
  EXPECT_FALSE(outcome.gap);
}

// What the probe finds of the tutorial's mutant `change` on the identity-view cases; fails unless
// it is equivalent on these cases only.
CaseGap IdentityViewGap(const std::string& change) {
  const Suite suite = IdentityViewSuite();
  const MutantOutcome outcome = RunTutorial(suite, TutorialMutant(suite, change));
  EXPECT_EQ(outcome.status, MutantStatus::kEquivalentOnTheseCases) << outcome.detail;
  return outcome.gap.value_or(CaseGap{});
}

TEST(EquivalentOnTheseCases, ADroppedViewOnIdentityViewsNamesTheView) {
  const CaseGap gap = IdentityViewGap(kDroppedView);
  EXPECT_EQ(gap.case_id, "tutorial_phong/front");
  EXPECT_EQ(gap.variation, "the camera turned ([camera] target)");
  ASSERT_EQ(gap.inputs.size(), 1u);
  EXPECT_EQ(gap.inputs.front().name, "view");
  EXPECT_EQ(gap.Hint(),
            "add a case where view is not the identity (every case has that): "
            "tutorial_phong/front with the camera turned ([camera] target) tells this mutant "
            "from the shader");
}

TEST(EquivalentOnTheseCases, AnIgnoredViewPosOnCamerasAtTheOriginNamesViewPosAlone) {
  // Moving the camera changes view and viewPos; only viewPos's change alone tells them apart.
  const CaseGap gap = IdentityViewGap(kIgnoredViewPos);
  EXPECT_EQ(gap.variation, "the camera moved ([camera] eye and target)");
  ASSERT_EQ(gap.inputs.size(), 1u);
  EXPECT_EQ(gap.inputs.front().name, "viewPos");
  EXPECT_EQ(gap.inputs.front().source, "camera.position");
  EXPECT_THAT(gap.Hint(),
              StartsWith("add a case where viewPos (camera.position) is not vec3(0.0, 0.0, 0.0)"));
}

TEST(EquivalentOnTheseCases, ATrulyEquivalentMutantStaysEquivalentAfterTheProbe) {
  const Suite suite = IdentityViewSuite();
  const MutantOutcome outcome =
      RunTutorial(suite, TutorialMutant(suite, "dot(norm, lightDir) \u2192 dot(lightDir, norm)"));
  EXPECT_EQ(outcome.status, MutantStatus::kEquivalent);
  EXPECT_FALSE(outcome.gap);
}

TEST(MutationScore, KilledOverGeneratedLessStillbornAndEquivalent) {
  MutationResult result;
  for (const MutantStatus status :
       {MutantStatus::kKilled, MutantStatus::kKilled, MutantStatus::kKilled,
        MutantStatus::kSurvived, MutantStatus::kEquivalent, MutantStatus::kStillborn}) {
    result.outcomes.push_back({Mutant{}, status, "", "", std::nullopt});
  }
  EXPECT_EQ(result.Count(MutantStatus::kKilled), 3);
  ASSERT_TRUE(result.Score());
  EXPECT_DOUBLE_EQ(*result.Score(), 0.75);
}

TEST(MutationScore, AMutantEquivalentOnTheseCasesOnlyCountsAgainstTheScore) {
  MutationResult result;
  for (const MutantStatus status :
       {MutantStatus::kKilled, MutantStatus::kEquivalentOnTheseCases, MutantStatus::kEquivalent}) {
    result.outcomes.push_back({Mutant{}, status, "", "", std::nullopt});
  }
  ASSERT_TRUE(result.Score());
  EXPECT_DOUBLE_EQ(*result.Score(), 0.5);
}

TEST(MutationScore, NoScoredMutantHasNoScore) {
  MutationResult result;
  result.outcomes.push_back({Mutant{}, MutantStatus::kEquivalent, "", "", std::nullopt});
  EXPECT_FALSE(result.Score());
}

// (b) Every shader with cases, one test each: its cases must kill nearly every mutant.
class ShaderMutation : public ::testing::TestWithParam<std::string> {};

TEST_P(ShaderMutation, CasesKillNearlyEveryMutant) {
  auto result = MutateShader(ProjectSuite(), GetParam(), TheCompiler(), TheRenderer());
  ASSERT_TRUE(result) << result.error().message;
  std::string survivors;
  for (const MutantOutcome& outcome : result->outcomes) {
    if (outcome.status != MutantStatus::kSurvived) continue;
    survivors += "\n  " + outcome.mutant.file + ":" + std::to_string(outcome.mutant.line) + ":" +
                 std::to_string(outcome.mutant.column) + "  " + outcome.mutant.op + "  " +
                 outcome.mutant.description;
  }
  ASSERT_TRUE(result->Score()) << "no scored mutant";
  EXPECT_GE(*result->Score(), kMinScore)
      << result->Count(MutantStatus::kKilled) << " killed, "
      << result->Count(MutantStatus::kSurvived) << " survived, "
      << result->Count(MutantStatus::kEquivalent) << " equivalent, "
      << result->Count(MutantStatus::kStillborn) << " stillborn of " << result->outcomes.size()
      << "; survivors:" << survivors;
}

// Every case with points fails some wrong shader: a constant colour, the vertex colour or one of
// the shader's own mutants (docs/grading.md, guarantee 3); `mutate --per-case` counts them all.
// The constant colours go first, and a case is left alone at its first failure.
TEST_P(ShaderMutation, EveryCaseWithPointsFailsSomeWrongShader) {
  const Suite suite = ProjectSuite();
  auto mutants = ShaderMutants(suite, GetParam(), CheckOperatorNames());
  ASSERT_TRUE(mutants) << mutants.error().message;
  std::stable_partition(mutants->begin(), mutants->end(),
                        [](const Mutant& m) { return m.op == "constant-output"; });
  const auto kills = KillsPerCase(suite, GetParam(), *mutants, TheCompiler(), TheRenderer(), 1);
  ASSERT_TRUE(kills) << kills.error().message;
  std::set<std::string> informational;
  for (const CaseSpec& spec : suite.cases) {
    if (spec.informational) informational.insert(spec.id);
  }
  EXPECT_FALSE(kills->empty());
  for (const CaseKills& k : *kills) {
    if (informational.contains(k.id)) continue;
    EXPECT_GE(k.killed, 1) << k.id << " tests nothing: no wrong shader of " << mutants->size()
                           << " fails it";
  }
}

TEST(KillsPerCase, WithoutMutantsEveryCaseFailsNone) {
  const Suite suite = ProjectSuite();
  const auto kills = KillsPerCase(suite, "ambient", {}, TheCompiler(), TheRenderer());
  ASSERT_TRUE(kills) << kills.error().message;
  ASSERT_FALSE(kills->empty());
  EXPECT_EQ(kills->front().id, "ambient/basic");
  for (const CaseKills& k : *kills) EXPECT_EQ(k.killed, 0) << k.id;
}

TEST(KillsPerCase, CountsEveryMutantACaseFailsUpToEnough) {
  const Suite suite = ProjectSuite();
  const std::vector<std::string> only{"constant-output"};
  auto mutants = MutateStage(Stage::kFragment, "directional.frag",
                             ReadFile(kProject / "shaders" / "directional.frag"), only);
  ASSERT_TRUE(mutants) << mutants.error().message;
  ASSERT_EQ(mutants->size(), 4u);
  const auto all = KillsPerCase(suite, "directional", *mutants, TheCompiler(), TheRenderer());
  const auto one = KillsPerCase(suite, "directional", *mutants, TheCompiler(), TheRenderer(), 1);
  ASSERT_TRUE(all && one);
  ASSERT_EQ(all->size(), one->size());
  for (std::size_t i = 0; i < all->size(); ++i) {
    EXPECT_LE((*all)[i].killed, 4) << (*all)[i].id;
    EXPECT_EQ((*one)[i].killed, std::min((*all)[i].killed, 1)) << (*all)[i].id;
  }
  const auto head_on = std::find_if(
      all->begin(), all->end(), [](const CaseKills& k) { return k.id == "directional/head_on"; });
  ASSERT_NE(head_on, all->end());
  EXPECT_EQ(head_on->killed, 4);  // black, white, grey and the vertex colour all fail it
}

std::vector<std::string> ShadersWithProjectCases() {
  auto bindings = LoadBindings(kProject / "shaders");
  if (!bindings) return {};
  auto cases = LoadCases(kProject / "cases", *bindings);
  if (!cases) return {};
  Suite suite;
  suite.cases = std::move(*cases);
  return ShadersWithCases(suite);
}

std::string ShaderName(const ::testing::TestParamInfo<std::string>& param) { return param.param; }

INSTANTIATE_TEST_SUITE_P(Shaders, ShaderMutation, ::testing::ValuesIn(ShadersWithProjectCases()),
                         ShaderName);

}  // namespace
}  // namespace shadecheck
