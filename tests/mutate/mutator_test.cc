#include "harness/mutate/mutator.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/compare/comparator.h"

namespace shadecheck {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

// The mutated texts `op` makes of `text`, in order.
std::vector<std::string> Texts(const std::string& op, const std::string& text) {
  const std::vector<std::string> only{op};
  auto mutants = MutateStage(Stage::kFragment, "t.frag", text, only);
  EXPECT_TRUE(mutants) << mutants.error().message;
  std::vector<std::string> texts;
  if (mutants) {
    for (const Mutant& m : *mutants) texts.push_back(m.text);
  }
  return texts;
}

// `statement` inside a function body, as Texts() sees it.
std::string Body(const std::string& statement) { return "void main() { " + statement + " }"; }

std::string ReadShader(const std::string& name) {
  std::ifstream in(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders" / name,
                   std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Mutator, OperatorsAreListedInGenerationOrder) {
  EXPECT_THAT(OperatorNames(),
              ElementsAre("swap-operator", "reverse-comparison", "flip-sign", "drop-term",
                          "swap-arguments", "nudge-constant", "remove-normalize", "remove-clamp",
                          "swap-component", "constant-output"));
}

TEST(SwapOperator, SwapsAdditiveAndMultiplicativeOperators) {
  EXPECT_THAT(Texts("swap-operator", Body("x = a + b * c - d / e;")),
              ElementsAre(Body("x = a - b * c - d / e;"), Body("x = a + b / c - d / e;"),
                          Body("x = a + b * c + d / e;"), Body("x = a + b * c - d * e;")));
}

TEST(SwapOperator, SwapsCompoundAssignments) {
  EXPECT_THAT(Texts("swap-operator", Body("x *= a; y += b;")),
              ElementsAre(Body("x /= a; y += b;"), Body("x *= a; y -= b;")));
}

TEST(ReverseComparison, NegatesEachComparison) {
  EXPECT_THAT(Texts("reverse-comparison", Body("if (a < b) x = 1.0; if (c == d) y = e > f;")),
              ElementsAre(Body("if (a >= b) x = 1.0; if (c == d) y = e > f;"),
                          Body("if (a < b) x = 1.0; if (c != d) y = e > f;"),
                          Body("if (a < b) x = 1.0; if (c == d) y = e <= f;")));
}

TEST(FlipSign, NegatesCallsVariablesAndParenthesesButNotAssignmentTargets) {
  EXPECT_THAT(
      Texts("flip-sign", Body("x = f(a) + (b);")),
      ElementsAre(Body("x = -f(a) + (b);"), Body("x = f(-a) + (b);"), Body("x = f(a) + -(b);")));
}

TEST(FlipSign, RemovesAMinusInsteadOfAddingOne) {
  EXPECT_THAT(Texts("flip-sign", Body("x = -a.xyz;")), ElementsAre(Body("x = a.xyz;")));
}

TEST(FlipSign, FlipsOnlyTheLeftFactorOfAProduct) {
  // -a * b = a * -b: one mutant stands for both.
  EXPECT_THAT(Texts("flip-sign", Body("x = a * b;")), ElementsAre(Body("x = -a * b;")));
}

TEST(FlipSign, LeavesArgumentsOfLinearAndEvenFunctionsAlone) {
  // dot(-a, b) = -dot(a, b) and length(-v) = length(v): only the calls themselves flip.
  EXPECT_THAT(
      Texts("flip-sign", Body("x = dot(a, b) + length(v);")),
      ElementsAre(Body("x = -dot(a, b) + length(v);"), Body("x = dot(a, b) + -length(v);")));
}

TEST(FlipSign, KeepsANewMinusApartFromAMinusBeforeIt) {
  EXPECT_THAT(Texts("flip-sign", Body("x = a-b;")),
              ElementsAre(Body("x = -a-b;"), Body("x = a- -b;")));
}

TEST(DropTerm, KeepsEitherOperand) {
  EXPECT_THAT(Texts("drop-term", Body("x = a + b;")), ElementsAre(Body("x = a;"), Body("x = b;")));
}

TEST(DropTerm, KeepsTheNegatedRightOperandOfADifference) {
  EXPECT_THAT(
      Texts("drop-term", Body("x = a - b * c;")),
      ElementsAre(Body("x = a;"), Body("x = -(b * c);"), Body("x = a - b;"), Body("x = a - c;")));
}

TEST(DropTerm, DropsFactorsAndDivisors) {
  EXPECT_THAT(Texts("drop-term", Body("x = 1.0 / (a * b);")),
              ElementsAre(Body("x = 1.0;"), Body("x = (a * b);"), Body("x = 1.0 / (a);"),
                          Body("x = 1.0 / (b);")));
}

TEST(SwapArguments, SwapsTwoArgumentsSmoothstepEdgesAndClampBounds) {
  EXPECT_THAT(Texts("swap-arguments",
                    Body("x = pow(a, 2.0) + smoothstep(0.0, 1.0, t) + clamp(t, lo, hi);")),
              ElementsAre(Body("x = pow(2.0, a) + smoothstep(0.0, 1.0, t) + clamp(t, lo, hi);"),
                          Body("x = pow(a, 2.0) + smoothstep(1.0, 0.0, t) + clamp(t, lo, hi);"),
                          Body("x = pow(a, 2.0) + smoothstep(0.0, 1.0, t) + clamp(t, hi, lo);")));
}

TEST(SwapArguments, SkipsIdenticalArgumentsAndOtherFunctions) {
  EXPECT_THAT(Texts("swap-arguments", Body("x = max(a, a) + f(a, b) + mix(a, b, t);")),
              ElementsAre(Body("x = max(a, a) + f(a, b) + mix(b, a, t);")));
}

TEST(NudgeConstant, MovesFloatsByFivePercentButAtLeastFiveHundredthsAndIntegersByOne) {
  EXPECT_THAT(Texts("nudge-constant", Body("x = 0.0 + 0.5 + 100.0 + 1.5f + 3;")),
              ElementsAre(Body("x = 0.05 + 0.5 + 100.0 + 1.5f + 3;"),
                          Body("x = 0.0 + 0.55 + 100.0 + 1.5f + 3;"),
                          Body("x = 0.0 + 0.5 + 105.0 + 1.5f + 3;"),
                          Body("x = 0.0 + 0.5 + 100.0 + 1.575f + 3;"),
                          Body("x = 0.0 + 0.5 + 100.0 + 1.5f + 4;")));
}

TEST(NudgeConstant, NudgeIsFarAboveTheComparisonTolerance) {
  // A nudge within the tolerance could not be caught by any case: it would be a weak mutant.
  EXPECT_GT(kNudgeAbsolute, 100.0 * kAbsTolerance);
  EXPECT_GT(kNudgeRelative, 100.0 * kAbsTolerance);
}

TEST(RemoveNormalize, KeepsTheArgumentParenthesisedOnlyWhereNeeded) {
  EXPECT_THAT(Texts("remove-normalize", Body("n = normalize(m * v); c = normalize(a + b).x;")),
              ElementsAre(Body("n = m * v; c = normalize(a + b).x;"),
                          Body("n = normalize(m * v); c = (a + b).x;")));
}

TEST(RemoveClamp, RemovesMaxAndMinAgainstConstantsAndClamp) {
  EXPECT_THAT(Texts("remove-clamp", Body("x = max(0.0, d) + min(c, vec3(1.0)) * clamp(t, 0.0, "
                                         "1.0) + max(a, b);")),
              ElementsAre(Body("x = d + min(c, vec3(1.0)) * clamp(t, 0.0, 1.0) + max(a, b);"),
                          Body("x = max(0.0, d) + c * clamp(t, 0.0, 1.0) + max(a, b);"),
                          Body("x = max(0.0, d) + min(c, vec3(1.0)) * t + max(a, b);")));
}

TEST(RemoveClamp, ParenthesisesASumInAProduct) {
  EXPECT_THAT(Texts("remove-clamp", Body("y = min(a + b, 1.0) * c;")),
              ElementsAre(Body("y = (a + b) * c;")));
}

TEST(SwapComponent, ReversesSwizzlesAndMovesSingleComponents) {
  EXPECT_THAT(Texts("swap-component", Body("x = c.rgb + p.x + p.z + v.xx + s.color;")),
              ElementsAre(Body("x = c.bgr + p.x + p.z + v.xx + s.color;"),
                          Body("x = c.rgb + p.y + p.z + v.xx + s.color;"),
                          Body("x = c.rgb + p.x + p.x + v.xx + s.color;")));
}

TEST(ConstantOutput, WritesEachColourInPlaceOfMainsBody) {
  const std::string head =
      "layout (location = 0) out vec4 FragColor;\nflat in vec4 VertexColor;\n"
      "vec4 Lit(vec4 c) { return c * 0.5; }\nvoid main(void) {";
  EXPECT_THAT(Texts("constant-output", head + " FragColor = Lit(VertexColor); }"),
              ElementsAre(head + "\n    FragColor = vec4(0.0, 0.0, 0.0, 1.0);\n}",
                          head + "\n    FragColor = vec4(1.0);\n}",
                          head + "\n    FragColor = vec4(0.5, 0.5, 0.5, 1.0);\n}",
                          head + "\n    FragColor = VertexColor;\n}"));
}

TEST(ConstantOutput, NoVertexColourWhereMainWritesJustThat) {
  const std::string text =
      "in vec4 Color;\nout vec4 FragColor;\nvoid main() {\n  FragColor = Color;\n}";
  EXPECT_EQ(Texts("constant-output", text).size(), 3u);  // black, white and grey only
}

TEST(ConstantOutput, LeavesVertexStagesAndStagesWithoutAColourOutputAlone) {
  const std::vector<std::string> only{"constant-output"};
  const std::string vertex =
      "in vec4 p;\nout vec4 Color;\nvoid main() { Color = p; gl_Position = p; }";
  auto mutants = MutateStage(Stage::kVertex, "t.vert", vertex, only);
  ASSERT_TRUE(mutants) << mutants.error().message;
  EXPECT_THAT(*mutants, IsEmpty());
  EXPECT_THAT(Texts("constant-output", "out vec3 c;\nvoid main() { c = vec3(1.0); }"), IsEmpty());
}

TEST(Mutator, LeavesCommentsDirectivesAndDeclarationsAlone) {
  const std::string text = R"(#version 330 core
#define SCALE(a) (a * 2.0 + 1.0)
uniform float k = 2.0 * 3.0;  // a + b
/* x * y - z */
layout (std140) uniform Block { vec4 c; };
in vec3 n;
out vec4 FragColor;
void main() {
  vec3 v = n; // -n
}
)";
  std::vector<std::string> rewriting_expressions;  // every operator but constant-output's body
  for (const std::string_view name : OperatorNames()) {
    if (name != "constant-output") rewriting_expressions.emplace_back(name);
  }
  auto mutants = MutateStage(Stage::kFragment, "t.frag", text, rewriting_expressions);
  ASSERT_TRUE(mutants) << mutants.error().message;
  ASSERT_EQ(mutants->size(), 1u);
  EXPECT_EQ((*mutants)[0].op, "flip-sign");
  EXPECT_EQ((*mutants)[0].line, 9);
  EXPECT_EQ((*mutants)[0].column, 12);
  std::string expected = text;
  expected.replace(expected.find("= n;"), 4, "= -n;");
  EXPECT_EQ((*mutants)[0].text, expected);
}

TEST(Mutator, MutatesEveryFunctionBody) {
  const std::string text = "vec4 f(vec4 c) { return c * 2.0; }\nvoid main(void) { o = f(i); }\n";
  const std::vector<std::string> only{"nudge-constant"};
  auto mutants = MutateStage(Stage::kFragment, "t.frag", text, only);
  ASSERT_TRUE(mutants) << mutants.error().message;
  ASSERT_EQ(mutants->size(), 1u);
  EXPECT_EQ((*mutants)[0].text,
            "vec4 f(vec4 c) { return c * 2.1; }\nvoid main(void) { o = f(i); }\n");
}

TEST(Mutator, RecordsStageFileSiteOperatorAndDescription) {
  const std::vector<std::string> only{"remove-clamp"};
  auto mutants =
      MutateStage(Stage::kFragment, "directional.frag", ReadShader("directional.frag"), only);
  ASSERT_TRUE(mutants) << mutants.error().message;
  ASSERT_EQ(mutants->size(), 3u);
  const Mutant& m = (*mutants)[0];
  EXPECT_EQ(m.stage, Stage::kFragment);
  EXPECT_EQ(m.file, "directional.frag");
  EXPECT_EQ(m.line, 27);
  EXPECT_EQ(m.column, 21);
  EXPECT_EQ(m.op, "remove-clamp");
  EXPECT_EQ(m.description,
            "line 27: max(0.0, dot(Normal, LightDirection)) \u2192 dot(Normal, LightDirection)");
  EXPECT_NE(m.text.find("float diffuse = dot(Normal, LightDirection);"), std::string::npos);
}

TEST(Mutator, DescriptionOfAMultiLineExpressionIsOneLine) {
  const std::vector<std::string> only{"swap-operator"};
  auto mutants =
      MutateStage(Stage::kFragment, "t.frag", "void main() {\n  x = a +\n\n  b;\n}\n", only);
  ASSERT_TRUE(mutants) << mutants.error().message;
  ASSERT_EQ(mutants->size(), 1u);
  EXPECT_EQ((*mutants)[0].description, "line 2: a + b \u2192 a - b");
}

TEST(Mutator, OrdersBySiteThenOperator) {
  auto mutants = MutateStage(Stage::kFragment, "t.frag", Body("x = max(0.0, d);"));
  ASSERT_TRUE(mutants) << mutants.error().message;
  std::vector<std::string> sites;
  for (const Mutant& m : *mutants) sites.push_back(std::to_string(m.column) + " " + m.op);
  EXPECT_THAT(sites, ElementsAre("19 flip-sign", "19 swap-arguments", "19 remove-clamp",
                                 "23 nudge-constant", "28 flip-sign"));
}

TEST(Mutator, DirectionalShaderGivesTheSameMutantsEveryTime) {
  const std::string text = ReadShader("directional.frag");
  auto first = MutateStage(Stage::kFragment, "directional.frag", text);
  auto second = MutateStage(Stage::kFragment, "directional.frag", text);
  ASSERT_TRUE(first && second);
  ASSERT_EQ(first->size(), 53u);  // 4 of them constant-output's
  ASSERT_EQ(second->size(), first->size());
  for (size_t i = 0; i < first->size(); ++i) {
    EXPECT_EQ((*first)[i].text, (*second)[i].text) << i;
    EXPECT_EQ((*first)[i].description, (*second)[i].description) << i;
  }
  auto vertex = MutateStage(Stage::kVertex, "directional.vert", ReadShader("directional.vert"));
  ASSERT_TRUE(vertex);
  EXPECT_EQ(vertex->size(), 11u);
}

TEST(Mutator, NoMutantRepeatsAnotherOrTheOriginal) {
  const std::string text = ReadShader("spot.frag");
  auto mutants = MutateStage(Stage::kFragment, "spot.frag", text);
  ASSERT_TRUE(mutants) << mutants.error().message;
  std::set<std::string> texts{text};
  for (const Mutant& m : *mutants) EXPECT_TRUE(texts.insert(m.text).second) << m.description;
}

TEST(Mutator, EveryLectureShaderParses) {
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".vert" && ext != ".frag") continue;
    const std::string name = entry.path().filename().string();
    auto mutants =
        MutateStage(ext == ".vert" ? Stage::kVertex : Stage::kFragment, name, ReadShader(name));
    ASSERT_TRUE(mutants) << mutants.error().message;
    EXPECT_LE(mutants->size(), 150u) << name;
  }
}

TEST(Mutator, UnparsableExpressionFailsWithItsPosition) {
  auto mutants = MutateStage(Stage::kFragment, "t.frag", "void main() {\n  x = (a + ;\n}\n");
  ASSERT_FALSE(mutants);
  EXPECT_EQ(mutants.error().message, "t.frag:2:12: expected an expression, found ';'");
}

TEST(Mutator, UnterminatedCommentFailsWithItsPosition) {
  auto mutants = MutateStage(Stage::kFragment, "t.frag", "void main() {}\n  /* open\n");
  ASSERT_FALSE(mutants);
  EXPECT_EQ(mutants.error().message, "t.frag:2:3: unterminated comment");
}

TEST(Mutator, UnknownOperatorFails) {
  const std::vector<std::string> only{"invert-everything"};
  auto mutants = MutateStage(Stage::kFragment, "t.frag", Body("x = a;"), only);
  ASSERT_FALSE(mutants);
  EXPECT_EQ(mutants.error().message, "unknown mutation operator 'invert-everything'");
}

TEST(Mutator, SourceWithoutFunctionsHasNoMutants) {
  auto mutants = MutateStage(Stage::kVertex, "t.vert", "uniform float k = 1.0 + 2.0;\n");
  ASSERT_TRUE(mutants) << mutants.error().message;
  EXPECT_THAT(*mutants, IsEmpty());
}

}  // namespace
}  // namespace shadecheck
