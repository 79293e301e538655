#include "harness/mutate/mutator.h"

#include <algorithm>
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

// The mutants of `text` by every operator whose descriptions contain `part`.
std::vector<std::string> Describing(Stage stage, const std::string& file, const std::string& text,
                                    const std::string& part) {
  auto mutants = MutateStage(stage, file, text);
  EXPECT_TRUE(mutants) << mutants.error().message;
  std::vector<std::string> found;
  if (mutants) {
    for (const Mutant& m : *mutants) {
      if (m.description.find(part) != std::string::npos)
        found.push_back(m.op + " " + m.description);
    }
  }
  return found;
}

TEST(Mutator, OperatorsAreListedInGenerationOrder) {
  EXPECT_THAT(OperatorNames(),
              ElementsAre("swap-operator", "reverse-comparison", "flip-sign", "drop-term",
                          "swap-arguments", "nudge-constant", "remove-normalize", "remove-clamp",
                          "swap-component", "constant-output", "replace-variable",
                          "change-constant", "change-exponent", "max-to-abs", "drop-complement",
                          "swap-add-multiply", "move-parenthesis", "drop-statement", "set-alpha",
                          "swap-operands", "change-component", "complement", "repeat-factor",
                          "regroup-sum", "transform-vector", "drop-call"));
}

TEST(Mutator, TheChecksOperatorsAreTheFirstTen) {
  EXPECT_THAT(CheckOperatorNames(),
              ElementsAre("swap-operator", "reverse-comparison", "flip-sign", "drop-term",
                          "swap-arguments", "nudge-constant", "remove-normalize", "remove-clamp",
                          "swap-component", "constant-output"));
}

TEST(Mutator, EveryOperatorHasANameAndAOneLineSummary) {
  for (const auto& op : MutationOperators()) {
    EXPECT_FALSE(op->name().empty());
    EXPECT_FALSE(op->summary().empty()) << op->name();
    EXPECT_EQ(op->summary().find('\n'), std::string_view::npos) << op->name();
  }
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

TEST(DropTerm, DropsEachFactorOfAProductChain) {
  // What a drop-factor operator would make: every one-factor drop of a * b * c is here already.
  EXPECT_THAT(
      Texts("drop-term", Body("x = a * b * c;")),
      ElementsAre(Body("x = a * c;"), Body("x = b * c;"), Body("x = a * b;"), Body("x = c;")));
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

TEST(ReplaceVariable, UsesOnlySameTypeInScope) {
  // Not b out of its block, a before its declaration, the output o, the vec3 v or the target o.
  const std::string head = "uniform float k;\nuniform vec3 v;\nin float t;\nout float o;\n";
  const std::string body = "void main() { float a = k; { float b = t; } o = a; }";
  EXPECT_THAT(Texts("replace-variable", head + body),
              ElementsAre(head + "void main() { float a = t; { float b = t; } o = a; }",
                          head + "void main() { float a = k; { float b = k; } o = a; }",
                          head + "void main() { float a = k; { float b = a; } o = a; }",
                          head + "void main() { float a = k; { float b = t; } o = k; }",
                          head + "void main() { float a = k; { float b = t; } o = t; }"));
}

TEST(ReplaceVariable, ReadsParametersAndBlockMembers) {
  const std::string head = "in VS_OUT { vec3 N; vec3 L; } fs_in;\nvec3 f(vec3 p) { return p; }\n";
  EXPECT_THAT(
      Texts("replace-variable", head + "void main() { vec3 n = fs_in.N; }"),
      ElementsAre("in VS_OUT { vec3 N; vec3 L; } fs_in;\nvec3 f(vec3 p) { return fs_in.N; }\n"
                  "void main() { vec3 n = fs_in.N; }",
                  "in VS_OUT { vec3 N; vec3 L; } fs_in;\nvec3 f(vec3 p) { return fs_in.L; }\n"
                  "void main() { vec3 n = fs_in.N; }",
                  head + "void main() { vec3 n = fs_in.L; }"));
}

TEST(ReplaceVariable, NamesNoVariableAnInnerOneHides) {
  // The global x is hidden by the local x: the read of y may become the local only.
  const std::string text =
      "uniform float x;\nuniform float y;\nvoid main() { float x = 1.0; o = y; }";
  EXPECT_THAT(
      Texts("replace-variable", text),
      ElementsAre("uniform float x;\nuniform float y;\nvoid main() { float x = 1.0; o = x; }"));
}

TEST(ChangeConstant, AddsOneSubtractsOneDoublesAndHalvesFloatsAndDecrementsIntegers) {
  // 0.0 doubled or halved is 0.0: left out; n + 1 is nudge-constant's.
  EXPECT_THAT(Texts("change-constant", Body("x = 0.5 + 0.0 + 1.5f + 3;")),
              ElementsAre(Body("x = 1.5 + 0.0 + 1.5f + 3;"), Body("x = -0.5 + 0.0 + 1.5f + 3;"),
                          Body("x = 1.0 + 0.0 + 1.5f + 3;"), Body("x = 0.25 + 0.0 + 1.5f + 3;"),
                          Body("x = 0.5 + 1.0 + 1.5f + 3;"), Body("x = 0.5 + -1.0 + 1.5f + 3;"),
                          Body("x = 0.5 + 0.0 + 2.5f + 3;"), Body("x = 0.5 + 0.0 + 0.5f + 3;"),
                          Body("x = 0.5 + 0.0 + 3.0f + 3;"), Body("x = 0.5 + 0.0 + 0.75f + 3;"),
                          Body("x = 0.5 + 0.0 + 1.5f + 2;")));
}

TEST(ChangeConstant, KeepsANegativeResultApartFromAMinusBeforeIt) {
  EXPECT_THAT(Texts("change-constant", Body("x = a-0.5;")),
              ElementsAre(Body("x = a-1.5;"), Body("x = a- -0.5;"), Body("x = a-1.0;"),
                          Body("x = a-0.25;")));
}

TEST(ChangeExponent, RewritesPowsSecondArgument) {
  EXPECT_THAT(Texts("change-exponent", Body("x = pow(s, e);")),
              ElementsAre(Body("x = pow(s, e + 1.0);"), Body("x = pow(s, e - 1.0);"),
                          Body("x = pow(s, e * 2.0);"), Body("x = pow(s, e * 0.5);")));
}

TEST(ChangeExponent, ParenthesisesASumInAProduct) {
  EXPECT_THAT(Texts("change-exponent", Body("x = pow(s, a + b);")),
              ElementsAre(Body("x = pow(s, a + b + 1.0);"), Body("x = pow(s, a + b - 1.0);"),
                          Body("x = pow(s, (a + b) * 2.0);"), Body("x = pow(s, (a + b) * 0.5);")));
}

TEST(ChangeExponent, LeavesALiteralExponentToChangeConstant) {
  EXPECT_THAT(Texts("change-exponent", Body("x = pow(s, 2.0) + pow(s, -1.0);")), IsEmpty());
}

TEST(MaxToAbs, MaxAgainstZeroBecomesAbs) {
  EXPECT_THAT(Texts("max-to-abs", Body("x = max(0.0, d) + max(v, vec3(0.0)) + max(a, b);")),
              ElementsAre(Body("x = abs(d) + max(v, vec3(0.0)) + max(a, b);"),
                          Body("x = max(0.0, d) + abs(v) + max(a, b);")));
}

TEST(DropComplement, OneMinusTBecomesT) {
  EXPECT_THAT(Texts("drop-complement",
                    Body("x = 1.0 - t; y = f * (1.0 - a * b); z = 2.0 - c; w = vec3(1.0) - v;")),
              ElementsAre(Body("x = t; y = f * (1.0 - a * b); z = 2.0 - c; w = vec3(1.0) - v;"),
                          Body("x = 1.0 - t; y = f * (a * b); z = 2.0 - c; w = vec3(1.0) - v;"),
                          Body("x = 1.0 - t; y = f * (1.0 - a * b); z = 2.0 - c; w = v;")));
}

// Declarations the typed operators read, before a function body.
std::string Typed(const std::string& statement) {
  return "uniform mat4 M; in vec4 c; out vec4 o; void main() { float t = 1.0; " + statement + " }";
}

TEST(SetAlpha, AnAlphaOrAWholeColourBecomesOpaque) {
  EXPECT_THAT(Texts("set-alpha", Typed("o = vec4(c.rgb, c.a) + c;")),
              ElementsAre(Typed("o = vec4(c.rgb, 1.0) + c;"),
                          Typed("o = vec4(c.rgb, c.a) + vec4(c.rgb, 1.0);")));
}

TEST(SwapOperands, AMatrixProductTurnedRound) {
  EXPECT_THAT(Texts("swap-operands", Typed("o = M * c; t = t * t;")),
              ElementsAre(Typed("o = c * M; t = t * t;")));
}

TEST(ChangeComponent, OneComponentToEachOtherOrToThree) {
  EXPECT_THAT(Texts("change-component", Typed("t = c.z;")),
              ElementsAre(Typed("t = c.x;"), Typed("t = c.y;"), Typed("t = c.w;"),
                          Typed("t = c.xyz;")));
}

TEST(Complement, AFloatFactorBecomesOneMinusIt) {
  EXPECT_THAT(Texts("complement", Typed("o = c * t + c;")),
              ElementsAre(Typed("o = c * (1.0 - t) + c;")));
}

TEST(RepeatFactor, AFloatFactorSquared) {
  EXPECT_THAT(Texts("repeat-factor", Typed("o = c * t;")), ElementsAre(Typed("o = c * t * t;")));
}

TEST(RegroupSum, TheOtherSideTakenWholeAndAFactorMovedIntoACall) {
  EXPECT_THAT(Texts("regroup-sum", Body("x = a * b + c * d;")),
              ElementsAre(Body("x = (a * b + c) * d;"), Body("x = a * (b + c * d);")));
  EXPECT_THAT(Texts("regroup-sum", Body("x = pow(s, e) * k;")),
              ElementsAre(Body("x = pow(s * k, e);")));
}

TEST(DropCall, AFunctionLeftOutKeepsItsFirstArgument) {
  EXPECT_THAT(Texts("drop-call", Typed("o = fog(c) * vec4(exp(t));")),
              ElementsAre(Typed("o = c * vec4(exp(t));"), Typed("o = fog(c) * vec4(t);")));
}

TEST(DropStatement, NeverLeavesAStageOutputUndefined) {
  EXPECT_THAT(Texts("drop-statement", Typed("t = t * 2.0; o = c; gl_Position = c; o = o * t;")),
              ElementsAre(Typed(" o = c; gl_Position = c; o = o * t;"),
                          Typed("t = t * 2.0;  gl_Position = c; o = o * t;"),
                          Typed("t = t * 2.0; o = c; gl_Position = c; ")));
}

TEST(TransformVector, AVectorReadInAnotherSpace) {
  EXPECT_THAT(Texts("transform-vector", Typed("o = vec4(vec3(c), 1.0); o = M * c;")),
              ElementsAre(Typed("o = vec4(vec3((M * c)), 1.0); o = M * c;")));
}

TEST(SwapAddMultiply, SwapsSumsAndProductsParenthesisingWhereNeeded) {
  EXPECT_THAT(Texts("swap-add-multiply", Body("x = a - b + c * d;")),
              ElementsAre(Body("x = (a - b) * (c * d);"), Body("x = a - b + (c + d);")));
}

TEST(SwapAddMultiply, SwapsCompoundAssignments) {
  EXPECT_THAT(Texts("swap-add-multiply", Body("x *= a; y += b; z -= c;")),
              ElementsAre(Body("x += a; y += b; z -= c;"), Body("x *= a; y *= b; z -= c;")));
}

TEST(MoveParenthesis, GroupsASumWithItsNearestOperands) {
  EXPECT_THAT(Texts("move-parenthesis", Body("x = a * b + c; y = a + b * c; z = a * b - c * d;")),
              ElementsAre(Body("x = a * (b + c); y = a + b * c; z = a * b - c * d;"),
                          Body("x = a * b + c; y = (a + b) * c; z = a * b - c * d;"),
                          Body("x = a * b + c; y = a + b * c; z = a * (b - c) * d;")));
}

TEST(MoveParenthesis, RemovesParenthesesThatMatter) {
  // (a + b) + c's parentheses change nothing: left alone; a + b + c has no product to regroup.
  EXPECT_THAT(Texts("move-parenthesis", Body("x = k / (a + b); y = (a + b) + c; z = a - (b - c);")),
              ElementsAre(Body("x = k / a + b; y = (a + b) + c; z = a - (b - c);"),
                          Body("x = k / (a + b); y = (a + b) + c; z = a - b - c;")));
}

TEST(DropStatement, RemovesAnAssignment) {
  // Not a declaration (its uses would not compile), not a return.
  EXPECT_THAT(
      Texts("drop-statement", Body("float a = 1.0; x = a; f(x); return;")),
      ElementsAre(Body("float a = 1.0;  f(x); return;"), Body("float a = 1.0; x = a;  return;")));
}

TEST(DropStatement, LeavesAnEmptyStatementAsAWholeBranchOrLoopBody) {
  // A for loop's init and step stay.
  EXPECT_THAT(Texts("drop-statement",
                    Body("if (c) x = 1.0; else y = 2.0; for (i = 0; i < 3; ++i) s += i;")),
              ElementsAre(Body("if (c) ; else y = 2.0; for (i = 0; i < 3; ++i) s += i;"),
                          Body("if (c) x = 1.0; else ; for (i = 0; i < 3; ++i) s += i;"),
                          Body("if (c) x = 1.0; else y = 2.0; for (i = 0; i < 3; ++i) ;")));
}

TEST(DropStatement, DescribesTheStatementRemoved) {
  const std::vector<std::string> only{"drop-statement"};
  auto mutants =
      MutateStage(Stage::kFragment, "t.frag", "void main() {\n  x = a *\n    b;\n}\n", only);
  ASSERT_TRUE(mutants) << mutants.error().message;
  ASSERT_EQ(mutants->size(), 1u);
  EXPECT_EQ((*mutants)[0].description, "line 2: x = a * b; \u2192 (removed)");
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
  auto mutants =
      MutateStage(Stage::kFragment, "t.frag", Body("x = max(0.0, d);"), CheckOperatorNames());
  ASSERT_TRUE(mutants) << mutants.error().message;
  std::vector<std::string> sites;
  for (const Mutant& m : *mutants) sites.push_back(std::to_string(m.column) + " " + m.op);
  EXPECT_THAT(sites, ElementsAre("19 flip-sign", "19 swap-arguments", "19 remove-clamp",
                                 "23 nudge-constant", "28 flip-sign"));
}

TEST(Mutator, DirectionalShaderGivesTheSameMutantsEveryTime) {
  const std::string text = ReadShader("directional.frag");
  auto first = MutateStage(Stage::kFragment, "directional.frag", text, CheckOperatorNames());
  auto second = MutateStage(Stage::kFragment, "directional.frag", text, CheckOperatorNames());
  ASSERT_TRUE(first && second);
  ASSERT_EQ(first->size(), 53u);  // 4 of them constant-output's
  ASSERT_EQ(second->size(), first->size());
  for (size_t i = 0; i < first->size(); ++i) {
    EXPECT_EQ((*first)[i].text, (*second)[i].text) << i;
    EXPECT_EQ((*first)[i].description, (*second)[i].description) << i;
  }
  auto vertex = MutateStage(Stage::kVertex, "directional.vert", ReadShader("directional.vert"),
                            CheckOperatorNames());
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

TEST(Mutator, EveryLectureShaderMutatesUnderEveryOperator) {
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".vert" && ext != ".frag") continue;
    const std::string name = entry.path().filename().string();
    const Stage stage = ext == ".vert" ? Stage::kVertex : Stage::kFragment;
    auto checked = MutateStage(stage, name, ReadShader(name), CheckOperatorNames());
    ASSERT_TRUE(checked) << checked.error().message;
    EXPECT_LE(checked->size(), 150u) << name;  // the check runs every case on each
    auto all = MutateStage(stage, name, ReadShader(name));
    ASSERT_TRUE(all) << all.error().message;
    EXPECT_GT(all->size(), checked->size()) << name;
  }
}

TEST(Mutator, SpotsExponentIsChanged) {
  EXPECT_THAT(Describing(Stage::kFragment, "spot.frag", ReadShader("spot.frag"), "pow(spotCos"),
              ::testing::Contains("change-exponent line 65: pow(spotCos, SpotExponent) \u2192 "
                                  "pow(spotCos, SpotExponent + 1.0)"));
}

// The fog never applied is its call left out; its branches' only writes of FragColor are never
// dropped (FragColor would be undefined there).
TEST(Mutator, FogsCallIsLeftOut) {
  const std::string text = ReadShader("fog.frag");
  EXPECT_THAT(Describing(Stage::kFragment, "fog.frag", text, "(removed)"), IsEmpty());
  const std::vector<std::string> only{"drop-call"};
  auto mutants = MutateStage(Stage::kFragment, "fog.frag", text, only);
  ASSERT_TRUE(mutants) << mutants.error().message;
  std::string expected = text;
  expected.replace(expected.find("FragColor = fog(Color);"), 23, "FragColor = Color;");
  EXPECT_TRUE(std::any_of(mutants->begin(), mutants->end(),
                          [&](const Mutant& m) { return m.text == expected; }));
}

TEST(Mutator, PointLightsNormalisationIsDropped) {
  EXPECT_THAT(
      Describing(Stage::kVertex, "point_vertex.vert", ReadShader("point_vertex.vert"), "(removed)"),
      ::testing::Contains("drop-statement line 47: LightDirection = LightDirection / "
                          "lightDistance; \u2192 (removed)"));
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
