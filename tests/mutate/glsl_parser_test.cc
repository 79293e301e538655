// The GLSL reader the mutation operators walk: tokens with their places, expression trees with
// GLSL's precedence, statements, declared variables and their scopes, and errors at file:line:col.
#include "harness/mutate/glsl_parser.h"

#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

using Kind = StageSyntax::NodeKind;
using TokenKind = StageSyntax::TokenKind;

// `text` parsed as s.frag, which the test needs to parse.
StageSyntax Parsed(std::string_view text) {
  auto syntax = ParseStage("s.frag", text);
  EXPECT_TRUE(syntax) << syntax.error().message;
  return syntax ? *std::move(syntax) : StageSyntax{};
}

// The error of parsing `text` as s.frag, which must fail.
std::string ErrorOf(std::string_view text) {
  auto syntax = ParseStage("s.frag", text);
  EXPECT_FALSE(syntax);
  return syntax ? "" : syntax.error().message;
}

// The node of statement `i`'s expression.
const StageSyntax::Node& Root(const StageSyntax& s, std::size_t i) {
  return s.nodes[static_cast<std::size_t>(s.statements.at(i).root)];
}

const StageSyntax::Node& Child(const StageSyntax& s, const StageSyntax::Node& node, std::size_t i) {
  return s.nodes[static_cast<std::size_t>(node.children.at(i))];
}

TEST(ParseStage, TokensKeepTheirLineAndColumnAndCommentsAndDirectivesVanish) {
  const StageSyntax s = Parsed("#version 330\n// a comment\nuniform float k; /* x */ out vec4 c;\n");
  std::vector<std::string_view> texts;
  for (const StageSyntax::Token& t : s.tokens) texts.push_back(t.text);
  EXPECT_EQ(texts, (std::vector<std::string_view>{"uniform", "float", "k", ";", "out", "vec4",
                                                  "c", ";", ""}));
  EXPECT_EQ(s.tokens[2].line, 3);
  EXPECT_EQ(s.tokens[2].column, 15);
  EXPECT_EQ(s.tokens[4].column, 26);
  EXPECT_EQ(s.tokens.back().kind, TokenKind::kEnd);
}

TEST(ParseStage, NumbersAreIntsOrFloatsAsGlslWritesThem) {
  const StageSyntax s = Parsed("void main() { f(1, 2u, 0x1F, 1.0, .5, 2e3, 3.0f, 1.0lf); }");
  std::vector<TokenKind> kinds;
  for (const StageSyntax::Token& t : s.tokens) {
    if (t.kind == TokenKind::kInt || t.kind == TokenKind::kFloat) kinds.push_back(t.kind);
  }
  EXPECT_EQ(kinds, (std::vector<TokenKind>{TokenKind::kInt, TokenKind::kInt, TokenKind::kInt,
                                           TokenKind::kFloat, TokenKind::kFloat, TokenKind::kFloat,
                                           TokenKind::kFloat, TokenKind::kFloat}));
}

TEST(ParseStage, MultiplicationBindsTighterThanAdditionAndAssignmentLeast) {
  const StageSyntax s = Parsed("void main() { x = a + b * c; }");
  ASSERT_EQ(s.statements.size(), 1U);
  const StageSyntax::Node& assign = Root(s, 0);
  EXPECT_EQ(assign.kind, Kind::kAssign);
  EXPECT_EQ(s.Op(assign), "=");
  EXPECT_TRUE(Child(s, assign, 0).lvalue);
  const StageSyntax::Node& sum = Child(s, assign, 1);
  EXPECT_EQ(sum.kind, Kind::kBinary);
  EXPECT_EQ(s.Op(sum), "+");
  EXPECT_EQ(s.Text(sum), "a + b * c");
  const StageSyntax::Node& product = Child(s, sum, 1);
  EXPECT_EQ(s.Op(product), "*");
  EXPECT_EQ(s.Text(product), "b * c");
  EXPECT_EQ(s.Parent(product), &sum);
  EXPECT_EQ(Level(sum, s), kAdditiveLevel);
  EXPECT_EQ(Level(product, s), kMultiplicativeLevel);
}

TEST(ParseStage, ParenthesesCallsMembersAndIndicesAreNodesOfTheirOwn) {
  const StageSyntax s = Parsed("void main() { y = max(dot(n, l), 0.0) * (v.x + w[1]); }");
  const StageSyntax::Node& product = Child(s, Root(s, 0), 1);
  const StageSyntax::Node& call = Child(s, product, 0);
  EXPECT_EQ(call.kind, Kind::kCall);
  EXPECT_EQ(s.Callee(call), "max");
  ASSERT_EQ(call.children.size(), 2U);
  EXPECT_EQ(s.Callee(Child(s, call, 0)), "dot");
  const StageSyntax::Node& paren = Child(s, product, 1);
  EXPECT_EQ(paren.kind, Kind::kParen);
  const StageSyntax::Node& sum = Child(s, paren, 0);
  EXPECT_EQ(Child(s, sum, 0).kind, Kind::kMember);
  EXPECT_EQ(Child(s, sum, 1).kind, Kind::kIndex);
  EXPECT_EQ(s.Callee(sum), "");
}

TEST(ParseStage, StatementsKnowTheirExtentAndWhetherTheyStandAloneInAnIf) {
  const StageSyntax s = Parsed("void main() {\n  if (c) x = 1;\n  { i++; }\n}\n");
  ASSERT_EQ(s.statements.size(), 2U);
  EXPECT_TRUE(s.statements[0].alone);
  EXPECT_FALSE(s.statements[1].alone);
  EXPECT_EQ(s.tokens[static_cast<std::size_t>(s.statements[0].last)].text, ";");
  EXPECT_EQ(s.tokens[static_cast<std::size_t>(s.statements[0].first)].text, "x");
  const StageSyntax::Node& increment = Root(s, 1);
  EXPECT_EQ(increment.kind, Kind::kPostfix);
  EXPECT_TRUE(Child(s, increment, 0).lvalue);
}

TEST(ParseStage, ListsTheVariablesWithTheirStorageAndResolvesTheInnermost) {
  const StageSyntax s = Parsed(
      "uniform vec3 L;\n"
      "in VS_OUT { vec3 N; } fs_in;\n"
      "float w[3];\n"
      "void main() {\n"
      "  float L = 1.0;\n"
      "  x = L + fs_in.N.x;\n"
      "}\n");
  ASSERT_GE(s.variables.size(), 4U);
  EXPECT_EQ(s.variables[0].name, "L");
  EXPECT_EQ(s.variables[0].storage, "uniform");
  EXPECT_EQ(s.variables[1].name, "N");
  EXPECT_EQ(s.variables[1].type, "vec3");
  EXPECT_EQ(s.variables[1].instance, "fs_in");
  EXPECT_TRUE(s.variables[2].array);
  // In main, L is the local float, not the uniform.
  const StageSyntax::Node& sum = Child(s, Root(s, 0), 1);
  const StageSyntax::Variable* local = s.VariableOf(Child(s, sum, 0));
  ASSERT_NE(local, nullptr);
  EXPECT_EQ(local->type, "float");
  EXPECT_EQ(local->storage, "");
  // fs_in.N.x: the member's read is the block's N.
  const StageSyntax::Node& swizzle = Child(s, sum, 1);
  const StageSyntax::Variable* member = s.VariableOf(Child(s, swizzle, 0));
  ASSERT_NE(member, nullptr);
  EXPECT_EQ(member, &s.variables[1]);
  // Before main's local is declared, the name is the uniform's.
  int main_token = 0;
  while (s.tokens[static_cast<std::size_t>(main_token)].text != "main") ++main_token;
  EXPECT_EQ(s.Resolve("L", main_token), &s.variables[0]);
  EXPECT_EQ(s.Resolve("gl_Position", static_cast<int>(s.tokens.size()) - 1), nullptr);
}

TEST(ParseStage, ErrorsNameTheFileLineAndColumn) {
  EXPECT_EQ(ErrorOf("void main() {\n  x = (a + b;\n}\n"),
            "s.frag:2:13: expected ')' to close the parenthesis, found ';'");
  EXPECT_EQ(ErrorOf("void main() { x = 1; }}"), "s.frag:1:23: unbalanced '}'");
  EXPECT_EQ(ErrorOf("/* never closed\nvoid main() {}"), "s.frag:1:1: unterminated comment");
  EXPECT_EQ(ErrorOf("void main() { x = 1 #; }"), "s.frag:1:21: '#' in the middle of a line");
  EXPECT_EQ(ErrorOf("void main() { x = 12ab; }"), "s.frag:1:19: malformed number");
  EXPECT_EQ(ErrorOf("void main() { x = @; }"), "s.frag:1:19: unexpected character '@'");
}

}  // namespace
}  // namespace shadecheck
