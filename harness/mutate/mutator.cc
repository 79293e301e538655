#include "harness/mutate/mutator.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

#include "harness/mutate/glsl_parser.h"

namespace shadecheck {
namespace {

using TokenKind = StageSyntax::TokenKind;
using Token = StageSyntax::Token;
using NodeKind = StageSyntax::NodeKind;
using Node = StageSyntax::Node;

// `text` of an expression binding at `level`, parenthesised if its slot needs more.
std::string Fit(std::string_view text, int level, int required) {
  if (level >= required) return std::string(text);
  return "(" + std::string(text) + ")";
}

// Whitespace runs (line breaks included) as one space: descriptions stay on one line.
std::string Collapse(std::string_view text) {
  std::string out;
  bool space = false;
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Operators.

// An edit of `display`'s text: [offset, offset + length) of the source becomes `replacement`.
Edit MakeEdit(const StageSyntax& s, const Node& display, int offset, int length,
              std::string replacement, int site) {
  Edit edit;
  edit.offset = offset;
  edit.length = length;
  edit.site = site;
  const std::string_view before = s.Text(display);
  std::string after(before);
  after.replace(offset - s.Begin(display), length, replacement);
  edit.before = Collapse(before);
  edit.after = Collapse(after);
  edit.replacement = std::move(replacement);
  return edit;
}

// Replaces the whole of `node` by `replacement`, shown as the node itself.
Edit ReplaceNode(const StageSyntax& s, const Node& node, std::string replacement, int site) {
  return MakeEdit(s, node, s.Begin(node), s.End(node) - s.Begin(node), std::move(replacement),
                  site);
}

// Identifiers and literals are shown with the expression around them, for context.
const Node& DisplayFor(const StageSyntax& s, const Node& node) {
  const Node* parent = s.Parent(node);
  if (parent != nullptr &&
      (node.kind == NodeKind::kIdentifier || node.kind == NodeKind::kLiteral)) {
    return *parent;
  }
  return node;
}

// Replaces literal `node`'s token by `replacement`, shown with the expression around it.
Edit ReplaceLiteral(const StageSyntax& s, const Node& node, std::string replacement) {
  const Token& token = s.OpToken(node);
  return MakeEdit(s, DisplayFor(s, node), token.offset, static_cast<int>(token.text.size()),
                  std::move(replacement), token.offset);
}

// `text` to be written at `offset`: a leading '-' kept apart from a '-' or '+' right before it,
// which it would fuse with into '--' or '+-'.
std::string ApartFromSign(const StageSyntax& s, int offset, std::string text) {
  const char before = offset > 0 ? s.text[offset - 1] : ' ';
  if (text.starts_with('-') && (before == '-' || before == '+')) return " " + text;
  return text;
}

// A float literal's digits and its suffix ("f", "lf" or "").
std::pair<std::string, std::string_view> SplitSuffix(std::string_view literal) {
  size_t digits = literal.size();
  while (digits > 0 && (literal[digits - 1] == 'f' || literal[digits - 1] == 'F' ||
                        literal[digits - 1] == 'l' || literal[digits - 1] == 'L')) {
    --digits;
  }
  return {std::string(literal.substr(0, digits)), literal.substr(digits)};
}

// `value` as a GLSL float literal with `suffix`: `digits` significant digits (0: the shortest
// that round-trips), with a '.' or an exponent.
std::string FloatLiteral(double value, std::string_view suffix, int digits = 0) {
  std::array<char, 64> buffer{};
  char* const first = buffer.data();
  char* const last = first + buffer.size();
  const auto [end, error] =
      digits > 0 ? std::to_chars(first, last, value, std::chars_format::general, digits)
                 : std::to_chars(first, last, value);
  std::string out(first, error == std::errc() ? end : first);
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out + std::string(suffix);
}

// A decimal integer literal: its value and its unsigned suffix ("u", "U" or ""); none for a hex
// literal or one out of range.
struct IntLiteral {
  long long value = 0;
  std::string_view suffix;
};
std::optional<IntLiteral> ParseInt(std::string_view literal) {
  if (literal.starts_with("0x") || literal.starts_with("0X")) return std::nullopt;
  const bool is_unsigned = literal.ends_with("u") || literal.ends_with("U");
  const std::string_view digits = literal.substr(0, literal.size() - is_unsigned);
  IntLiteral parsed{0, literal.substr(digits.size())};
  if (std::from_chars(digits.data(), digits.data() + digits.size(), parsed.value).ec !=
      std::errc()) {
    return std::nullopt;
  }
  return parsed;
}

// The value of a literal node, float or decimal integer; none for a hex one.
std::optional<double> LiteralValue(const StageSyntax& s, const Node& node) {
  const Token& token = s.OpToken(node);
  if (token.kind == TokenKind::kFloat) {
    return std::strtod(SplitSuffix(token.text).first.c_str(), nullptr);
  }
  const auto integer = ParseInt(token.text);
  if (!integer) return std::nullopt;
  return static_cast<double>(integer->value);
}

// Scalar and vector constructors: float(...), vec3(...), ivec2(...).
bool IsVectorConstructor(std::string_view callee) {
  static const std::set<std::string_view, std::less<>> kConstructors{
      "float", "int",   "uint",  "double", "vec2",  "vec3",  "vec4",  "ivec2",
      "ivec3", "ivec4", "uvec2", "uvec3",  "uvec4", "dvec2", "dvec3", "dvec4"};
  return kConstructors.contains(callee);
}

// A literal equal to `value`, or a constructor of such literals: 1.0, 1, vec3(1.0), (0.0).
bool ConstantEqual(const StageSyntax& s, const Node& node, double value) {
  switch (node.kind) {
    case NodeKind::kLiteral:
      return LiteralValue(s, node) == value;
    case NodeKind::kParen:
      return ConstantEqual(s, s.nodes[node.children[0]], value);
    case NodeKind::kCall:
      return IsVectorConstructor(s.Callee(node)) && !node.children.empty() &&
             std::all_of(node.children.begin(), node.children.end(),
                         [&](int child) { return ConstantEqual(s, s.nodes[child], value); });
    default:
      return false;
  }
}

// a + b, a - b, a * b, a / b.
bool IsArithmetic(const StageSyntax& s, const Node& node) {
  if (node.kind != NodeKind::kBinary) return false;
  const std::string_view op = s.Op(node);
  return op == "+" || op == "-" || op == "*" || op == "/";
}

class SwapOperator final : public MutationOperator {
 public:
  std::string_view name() const override { return "swap-operator"; }
  std::string_view summary() const override {
    return "a + b <-> a - b, a * b <-> a / b, and their compound assignments";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    static constexpr std::array<std::pair<std::string_view, std::string_view>, 8> kSwaps{{
        {"+", "-"},
        {"-", "+"},
        {"*", "/"},
        {"/", "*"},
        {"+=", "-="},
        {"-=", "+="},
        {"*=", "/="},
        {"/=", "*="},
    }};
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kBinary && node.kind != NodeKind::kAssign) continue;
      const Token& op = s.OpToken(node);
      for (const auto& [from, to] : kSwaps) {
        if (op.text == from) {
          edits.push_back(MakeEdit(s, node, op.offset, static_cast<int>(op.text.size()),
                                   std::string(to), op.offset));
        }
      }
    }
  }
};

class ReverseComparison final : public MutationOperator {
 public:
  std::string_view name() const override { return "reverse-comparison"; }
  std::string_view summary() const override {
    return "a < b <-> a >= b, a > b <-> a <= b, a == b <-> a != b";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    static constexpr std::array<std::pair<std::string_view, std::string_view>, 6> kSwaps{{
        {"<", ">="},
        {">=", "<"},
        {">", "<="},
        {"<=", ">"},
        {"==", "!="},
        {"!=", "=="},
    }};
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kBinary) continue;
      const Token& op = s.OpToken(node);
      for (const auto& [from, to] : kSwaps) {
        if (op.text == from) {
          edits.push_back(MakeEdit(s, node, op.offset, static_cast<int>(op.text.size()),
                                   std::string(to), op.offset));
        }
      }
    }
  }
};

class FlipSign final : public MutationOperator {
 public:
  std::string_view name() const override { return "flip-sign"; }
  std::string_view summary() const override {
    return "-x for a call, parenthesis, variable or field read; -x -> x";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind == NodeKind::kUnary && s.Op(node) == "-") {
        // Removing a minus flips the sign back.
        const Node& operand = s.nodes[node.children[0]];
        edits.push_back(ReplaceNode(s, node, Fit(s.Text(operand), Level(operand, s), node.required),
                                    s.Begin(node)));
        continue;
      }
      if (!Flippable(s, node)) continue;
      const int begin = s.Begin(node);
      edits.push_back(
          MakeEdit(s, DisplayFor(s, node), begin, 0, ApartFromSign(s, begin, "-"), begin));
    }
  }

 private:
  static bool Flippable(const StageSyntax& s, const Node& node) {
    if (node.lvalue) return false;
    if (node.kind != NodeKind::kCall && node.kind != NodeKind::kParen &&
        node.kind != NodeKind::kIdentifier && node.kind != NodeKind::kMember &&
        node.kind != NodeKind::kIndex) {
      return false;
    }
    if (node.kind == NodeKind::kIdentifier && (s.Op(node) == "true" || s.Op(node) == "false")) {
      return false;
    }
    const Node* parent = s.Parent(node);
    if (parent == nullptr) return true;
    switch (parent->kind) {
      case NodeKind::kUnary:   // -x is flipped by removing the minus; !x, ~x are not numbers
      case NodeKind::kMember:  // -p.xyz is the flip of p.xyz, not of p
      case NodeKind::kParen:   // the parenthesis is flipped instead
        return false;
      case NodeKind::kIndex:  // a[i]: the element is flipped, the array is not
        return parent->children[1] == Index(s, node);
      case NodeKind::kBinary: {
        // -a * b = a * -b, -a / b = a / -b: the left operand's flip stands for both.
        const std::string_view op = s.Op(*parent);
        return !((op == "*" || op == "/") && parent->children[1] == Index(s, node));
      }
      case NodeKind::kCall:
        return !SignBlind(s.Callee(*parent), parent->children.size());
      default:
        return true;
    }
  }
  // Calls whose arguments' flips are already generated or change nothing: linear ones
  // (dot(-a, b) = -dot(a, b), vec3(-p) = -vec3(p); the call's own flip stands for them) and even
  // ones (length(-v) = length(v); reflect(i, -n) = reflect(i, n)). A constructor of several
  // arguments is neither: vec4(-rgb, a) keeps a's sign.
  static bool SignBlind(std::string_view callee, size_t arguments) {
    static const std::set<std::string_view, std::less<>> kFunctions{
        "dot", "cross", "normalize", "reflect", "length", "abs"};
    static const std::set<std::string_view, std::less<>> kConstructors{
        "float", "int",   "vec2",  "vec3",  "vec4",  "mat2",  "mat3",  "mat4", "dvec2",
        "dvec3", "dvec4", "ivec2", "ivec3", "ivec4", "uvec2", "uvec3", "uvec4"};
    return kFunctions.contains(callee) || (arguments == 1 && kConstructors.contains(callee));
  }
  static int Index(const StageSyntax& s, const Node& node) {
    return static_cast<int>(&node - s.nodes.data());
  }
};

class DropTerm final : public MutationOperator {
 public:
  std::string_view name() const override { return "drop-term"; }
  std::string_view summary() const override {
    return "a + b -> a | b, a - b -> a | -b, a * b -> a | b, a / b -> a | b";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kBinary) continue;
      const std::string_view op = s.Op(node);
      if (op != "+" && op != "-" && op != "*" && op != "/") continue;
      const Node& left = s.nodes[node.children[0]];
      const Node& right = s.nodes[node.children[1]];
      const int site = s.OpToken(node).offset;
      edits.push_back(ReplaceNode(s, node, Fit(s.Text(left), Level(left, s), node.required), site));
      std::string kept;
      if (op == "-") {
        kept =
            Fit("-" + Fit(s.Text(right), Level(right, s), kUnaryLevel), kUnaryLevel, node.required);
      } else {
        kept = Fit(s.Text(right), Level(right, s), node.required);
      }
      edits.push_back(ReplaceNode(s, node, std::move(kept), site));
    }
  }
};

class SwapArguments final : public MutationOperator {
 public:
  std::string_view name() const override { return "swap-arguments"; }
  std::string_view summary() const override {
    return "f(a, b) -> f(b, a) for max, min, pow, dot, cross, reflect, refract, distance, step, "
           "atan, mod, mix; smoothstep's edges; clamp's bounds";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    struct Swap {
      std::string_view callee;
      size_t arguments;  // the call's argument count
      int a, b;          // the arguments swapped
    };
    static constexpr std::array<Swap, 14> kSwaps{{
        {"max", 2, 0, 1},
        {"min", 2, 0, 1},
        {"pow", 2, 0, 1},
        {"dot", 2, 0, 1},
        {"cross", 2, 0, 1},
        {"reflect", 2, 0, 1},
        {"refract", 3, 0, 1},
        {"distance", 2, 0, 1},
        {"step", 2, 0, 1},
        {"atan", 2, 0, 1},
        {"mod", 2, 0, 1},
        {"mix", 3, 0, 1},
        {"smoothstep", 3, 0, 1},
        {"clamp", 3, 1, 2},
    }};
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kCall) continue;
      for (const Swap& swap : kSwaps) {
        if (s.Callee(node) != swap.callee || node.children.size() != swap.arguments) continue;
        const Node& a = s.nodes[node.children[swap.a]];
        const Node& b = s.nodes[node.children[swap.b]];
        if (s.Text(a) == s.Text(b)) continue;
        const std::string_view between = s.text.substr(s.End(a), s.Begin(b) - s.End(a));
        edits.push_back(
            MakeEdit(s, node, s.Begin(a), s.End(b) - s.Begin(a),
                     std::string(s.Text(b)) + std::string(between) + std::string(s.Text(a)),
                     s.OpToken(node).offset));
      }
    }
  }
};

// x + max(kNudgeRelative·|x|, kNudgeAbsolute), shortest round-trip spelling, still a float.
std::string Nudged(std::string_view literal) {
  const auto [number, suffix] = SplitSuffix(literal);
  const double value = std::strtod(number.c_str(), nullptr);
  return FloatLiteral(value + std::max(kNudgeRelative * std::abs(value), kNudgeAbsolute), suffix);
}

class NudgeConstant final : public MutationOperator {
 public:
  std::string_view name() const override { return "nudge-constant"; }
  std::string_view summary() const override {
    return "a float literal x -> x + max(5% of |x|, 0.05); an integer literal n -> n + 1";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kLiteral) continue;
      const Token& token = s.OpToken(node);
      std::string replacement;
      if (token.kind == TokenKind::kFloat) {
        replacement = Nudged(token.text);
      } else if (const auto integer = ParseInt(token.text)) {
        replacement = std::to_string(integer->value + 1) + std::string(integer->suffix);
      } else {
        continue;
      }
      edits.push_back(ReplaceLiteral(s, node, std::move(replacement)));
    }
  }
};

class RemoveNormalize final : public MutationOperator {
 public:
  std::string_view name() const override { return "remove-normalize"; }
  std::string_view summary() const override { return "normalize(x) -> x"; }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (s.Callee(node) != "normalize" || node.children.size() != 1) continue;
      const Node& argument = s.nodes[node.children[0]];
      edits.push_back(ReplaceNode(s, node, Fit(s.Text(argument), Level(argument, s), node.required),
                                  s.OpToken(node).offset));
    }
  }
};

class RemoveClamp final : public MutationOperator {
 public:
  std::string_view name() const override { return "remove-clamp"; }
  std::string_view summary() const override {
    return "max(c, x) | max(x, c) | min(c, x) | min(x, c) -> x for a constant c; "
           "clamp(x, a, b) -> x";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      const std::string_view callee = s.Callee(node);
      int kept = -1;
      if ((callee == "max" || callee == "min") && node.children.size() == 2) {
        const bool first = Constant(s, s.nodes[node.children[0]]);
        const bool second = Constant(s, s.nodes[node.children[1]]);
        if (first != second) kept = first ? node.children[1] : node.children[0];
      } else if (callee == "clamp" && node.children.size() == 3) {
        kept = node.children[0];
      }
      if (kept < 0) continue;
      const Node& argument = s.nodes[kept];
      edits.push_back(ReplaceNode(s, node, Fit(s.Text(argument), Level(argument, s), node.required),
                                  s.OpToken(node).offset));
    }
  }

 private:
  // A literal, a negated constant, or a constructor of constants: vec3(1.0), -0.5.
  static bool Constant(const StageSyntax& s, const Node& node) {
    switch (node.kind) {
      case NodeKind::kLiteral:
        return true;
      case NodeKind::kParen:
      case NodeKind::kUnary:
        return Constant(s, s.nodes[node.children[0]]);
      case NodeKind::kCall:
        if (!IsVectorConstructor(s.Callee(node))) return false;
        return std::all_of(node.children.begin(), node.children.end(),
                           [&](int child) { return Constant(s, s.nodes[child]); });
      default:
        return false;
    }
  }
};

class SwapComponent final : public MutationOperator {
 public:
  std::string_view name() const override { return "swap-component"; }
  std::string_view summary() const override {
    return "a swizzle reversed (.xyz -> .zyx); one component to another (.x -> .y, .z -> .x)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kMember) continue;
      const Token& field = s.OpToken(node);
      const std::string_view set = SwizzleSet(field.text);
      if (set.empty()) continue;
      std::string swapped(field.text);
      if (swapped.size() == 1) {
        swapped[0] = swapped[0] == set[0] ? set[1] : set[0];
      } else {
        std::reverse(swapped.begin(), swapped.end());
        if (swapped == field.text) continue;
      }
      edits.push_back(MakeEdit(s, node, field.offset, static_cast<int>(field.text.size()),
                               std::move(swapped), field.offset));
    }
  }

 private:
  // The component set all of `field`'s letters come from, or "" if it is no swizzle.
  static std::string_view SwizzleSet(std::string_view field) {
    if (field.empty() || field.size() > 4) return {};
    for (const std::string_view set : {"xyzw", "rgba", "stpq"}) {
      if (field.find_first_not_of(set) == std::string_view::npos) return set;
    }
    return {};
  }
};

// The colours a case with points must not accept (docs/grading.md, guarantee 3): GLSL source of
// each, written to the stage's colour output in place of everything main computes.
constexpr std::string_view kConstantColours[] = {
    "vec4(0.0, 0.0, 0.0, 1.0)",  // black
    "vec4(1.0)",                 // white
    "vec4(0.5, 0.5, 0.5, 1.0)",  // grey
};

class ConstantOutput final : public MutationOperator {
 public:
  std::string_view name() const override { return "constant-output"; }
  std::string_view summary() const override {
    return "main's body -> the colour output = black | white | grey | the vertex colour "
           "(fragment stages)";
  }
  bool AppliesTo(Stage stage) const override { return stage == Stage::kFragment; }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    std::string_view output;  // the first global `out vec4`
    std::string_view colour;  // the first global `in vec4` named like a colour
    int main_name = -1;       // the token `main` of main's definition
    int open = -1;            // its body's braces
    int close = -1;
    int depth = 0;
    const int count = static_cast<int>(s.tokens.size());
    for (int i = 0; i < count && close < 0; ++i) {
      const Token& token = s.tokens[i];
      if (token.text == "{") ++depth;
      if (token.text == "}") {
        --depth;
        if (depth == 0 && open >= 0) close = i;
      }
      if (depth != 0 || token.kind != TokenKind::kIdentifier || i + 2 >= count) continue;
      const Token& type = s.tokens[i + 1];
      const Token& name = s.tokens[i + 2];
      const bool vec4_named = type.text == "vec4" && name.kind == TokenKind::kIdentifier;
      if (token.text == "out" && vec4_named && output.empty()) output = name.text;
      if (token.text == "in" && vec4_named && colour.empty() && LikeColour(name.text)) {
        colour = name.text;
      }
      if (token.text == "void" && type.text == "main" && name.text == "(") {
        for (int j = i + 3; j < count; ++j) {
          if (s.tokens[j].text == "{") {
            open = j;
            main_name = i + 1;
            depth = 1;
            i = j;
            break;
          }
          if (s.tokens[j].text == ";") break;  // a prototype, not the definition
        }
      }
    }
    if (output.empty() || close < 0) return;
    std::vector<std::string_view> values(std::begin(kConstantColours), std::end(kConstantColours));
    if (!colour.empty()) values.push_back(colour);
    const int body = s.tokens[open].end();
    const std::string as_written = Collapse(s.text.substr(body, s.tokens[close].offset - body));
    for (const std::string_view value : values) {
      const std::string write = std::string(output) + " = " + std::string(value) + ";";
      if (write == as_written) continue;  // the stage writes just that already (smooth's)
      Edit edit;
      edit.offset = body;
      edit.length = s.tokens[close].offset - body;
      edit.replacement = "\n    " + write + "\n";
      edit.site = s.tokens[main_name].offset;
      edit.before = "main's body";
      edit.after = write;
      edits.push_back(std::move(edit));
    }
  }

 private:
  // "Color", "vertex_colour", "fragColor": an input that carries the vertex colour.
  static bool LikeColour(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower.find("color") != std::string::npos || lower.find("colour") != std::string::npos;
  }
};

// ---------------------------------------------------------------------------------------------
// Operators of students' one-edit mistakes, beyond the mutation check's.

class ReplaceVariable final : public MutationOperator {
 public:
  std::string_view name() const override { return "replace-variable"; }
  std::string_view summary() const override {
    return "a variable read -> each other variable of its type in scope (a local declared "
           "before, a parameter, a uniform, an input), in declaration order";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.lvalue) continue;
      const Variable* read = s.VariableOf(node);
      if (read == nullptr || read->array) continue;
      const Node* parent = s.Parent(node);
      const Node& display = parent != nullptr ? *parent : node;
      const int begin = s.Begin(node);
      for (const Variable& other : s.variables) {
        if (&other == read || other.type != read->type || other.array || other.storage == "out" ||
            !Readable(s, other, node.op)) {
          continue;
        }
        std::string spelling(other.name);
        if (!other.instance.empty()) spelling = std::string(other.instance) + "." + spelling;
        edits.push_back(MakeEdit(s, display, begin, s.End(node) - begin, spelling, begin));
      }
    }
  }

 private:
  using Variable = StageSyntax::Variable;
  // Whether `variable` is in scope at token `at`, its name not hidden by another's.
  static bool Readable(const StageSyntax& s, const Variable& variable, int at) {
    if (at < variable.visible || at > variable.end) return false;
    if (variable.instance.empty()) return s.Resolve(variable.name, at) == &variable;
    return s.Resolve(variable.instance, at) == nullptr;
  }
};

// Significant digits of a changed float literal: clean decimals (1.7, not 1.7000000000000002)
// and still more than a float holds.
constexpr int kChangedDigits = 15;

class ChangeConstant final : public MutationOperator {
 public:
  std::string_view name() const override { return "change-constant"; }
  std::string_view summary() const override {
    return "a float literal x -> x + 1 | x - 1 | 2x | x / 2 (where it differs from x); an integer "
           "literal n -> n - 1 (n + 1 is nudge-constant's)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kLiteral) continue;
      const Token& token = s.OpToken(node);
      std::vector<std::string> values;
      if (token.kind == TokenKind::kFloat) {
        const auto [number, suffix] = SplitSuffix(token.text);
        const double value = std::strtod(number.c_str(), nullptr);
        for (const double changed : {value + 1.0, value - 1.0, value * 2.0, value * 0.5}) {
          if (changed != value) values.push_back(FloatLiteral(changed, suffix, kChangedDigits));
        }
      } else if (const auto integer = ParseInt(token.text)) {
        if (integer->value == 0 && !integer->suffix.empty()) continue;  // no unsigned -1
        values.push_back(std::to_string(integer->value - 1) + std::string(integer->suffix));
      }
      for (std::string& value : values) {
        if (value.starts_with('-')) {
          value = ApartFromSign(s, token.offset, Fit(value, kUnaryLevel, node.required));
        }
        edits.push_back(ReplaceLiteral(s, node, std::move(value)));
      }
    }
  }
};

class ChangeExponent final : public MutationOperator {
 public:
  std::string_view name() const override { return "change-exponent"; }
  std::string_view summary() const override {
    return "pow(a, e) -> pow(a, e + 1.0) | pow(a, e - 1.0) | pow(a, e * 2.0) | pow(a, e * 0.5) "
           "for an exponent other than a literal (a literal is change-constant's)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    struct Change {
      std::string_view op;
      int level;  // the operator's binding strength
      std::string_view operand;
    };
    static constexpr std::array<Change, 4> kChanges{{
        {"+", kAdditiveLevel, "1.0"},
        {"-", kAdditiveLevel, "1.0"},
        {"*", kMultiplicativeLevel, "2.0"},
        {"*", kMultiplicativeLevel, "0.5"},
    }};
    for (const Node& node : s.nodes) {
      if (s.Callee(node) != "pow" || node.children.size() != 2) continue;
      const Node& exponent = s.nodes[node.children[1]];
      if (IsLiteral(s, exponent)) continue;
      for (const Change& change : kChanges) {
        edits.push_back(MakeEdit(s, node, s.Begin(exponent), s.End(exponent) - s.Begin(exponent),
                                 Fit(s.Text(exponent), Level(exponent, s), change.level) + " " +
                                     std::string(change.op) + " " + std::string(change.operand),
                                 s.OpToken(node).offset));
      }
    }
  }

 private:
  // 2.0, -2.0, (2.0).
  static bool IsLiteral(const StageSyntax& s, const Node& node) {
    if (node.kind == NodeKind::kLiteral) return true;
    if (node.kind == NodeKind::kParen || (node.kind == NodeKind::kUnary && s.Op(node) == "-")) {
      return IsLiteral(s, s.nodes[node.children[0]]);
    }
    return false;
  }
};

class MaxToAbs final : public MutationOperator {
 public:
  std::string_view name() const override { return "max-to-abs"; }
  std::string_view summary() const override { return "max(0.0, x) | max(x, 0.0) -> abs(x)"; }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (s.Callee(node) != "max" || node.children.size() != 2) continue;
      const bool first = ConstantEqual(s, s.nodes[node.children[0]], 0.0);
      const bool second = ConstantEqual(s, s.nodes[node.children[1]], 0.0);
      if (first == second) continue;
      const Node& kept = s.nodes[node.children[first ? 1 : 0]];
      edits.push_back(
          ReplaceNode(s, node, "abs(" + std::string(s.Text(kept)) + ")", s.OpToken(node).offset));
    }
  }
};

class DropComplement final : public MutationOperator {
 public:
  std::string_view name() const override { return "drop-complement"; }
  std::string_view summary() const override {
    return "1.0 - t -> t for a constant 1.0 (vec3(1.0) too)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kBinary || s.Op(node) != "-") continue;
      if (!ConstantEqual(s, s.nodes[node.children[0]], 1.0)) continue;
      const Node& t = s.nodes[node.children[1]];
      edits.push_back(
          ReplaceNode(s, node, Fit(s.Text(t), Level(t, s), node.required), s.OpToken(node).offset));
    }
  }
};

class SwapAddMultiply final : public MutationOperator {
 public:
  std::string_view name() const override { return "swap-add-multiply"; }
  std::string_view summary() const override {
    return "a + b <-> a * b (operands parenthesised as the new operator needs), a += b <-> a *= b";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      const Token& op = s.OpToken(node);
      if (node.kind == NodeKind::kAssign && (op.text == "+=" || op.text == "*=")) {
        edits.push_back(MakeEdit(s, node, op.offset, 2, op.text == "+=" ? "*=" : "+=", op.offset));
        continue;
      }
      if (node.kind != NodeKind::kBinary || (op.text != "+" && op.text != "*")) continue;
      const bool to_product = op.text == "+";
      const int level = to_product ? kMultiplicativeLevel : kAdditiveLevel;
      const Node& left = s.nodes[node.children[0]];
      const Node& right = s.nodes[node.children[1]];
      const std::string swapped = Fit(s.Text(left), Level(left, s), level) +
                                  std::string(s.text.substr(s.End(left), op.offset - s.End(left))) +
                                  (to_product ? "*" : "+") +
                                  std::string(s.text.substr(op.end(), s.Begin(right) - op.end())) +
                                  Fit(s.Text(right), Level(right, s), level + 1);
      edits.push_back(ReplaceNode(s, node, Fit(swapped, level, node.required), op.offset));
    }
  }
};

class MoveParenthesis final : public MutationOperator {
 public:
  std::string_view name() const override { return "move-parenthesis"; }
  std::string_view summary() const override {
    return "a * b + c -> a * (b + c), a + b * c -> (a + b) * c: a + or - grouped with its nearest "
           "operands; a * (b + c) -> a * b + c: parentheses that matter removed (+ - * /)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (!IsArithmetic(s, node)) continue;
      const int site = s.OpToken(node).offset;
      if (Level(node, s) == kAdditiveLevel) {
        // The operands right beside the operator, and whether a product binds one of them.
        bool mixed = false;
        int left = node.children[0];
        for (; s.nodes[left].kind == NodeKind::kBinary; left = s.nodes[left].children[1]) {
          mixed = mixed || Level(s.nodes[left], s) > kAdditiveLevel;
        }
        int right = node.children[1];
        for (; s.nodes[right].kind == NodeKind::kBinary; right = s.nodes[right].children[0]) {
          mixed = mixed || Level(s.nodes[right], s) > kAdditiveLevel;
        }
        if (mixed) {
          const int begin = s.Begin(s.nodes[left]);
          const int end = s.End(s.nodes[right]);
          edits.push_back(MakeEdit(s, node, begin, end - begin,
                                   "(" + std::string(s.text.substr(begin, end - begin)) + ")",
                                   site));
        }
      }
      for (const int child : node.children) {
        const Node& paren = s.nodes[child];
        if (paren.kind != NodeKind::kParen) continue;
        const Node& inner = s.nodes[paren.children[0]];
        if (!IsArithmetic(s, inner) || Level(inner, s) >= paren.required) continue;
        edits.push_back(MakeEdit(s, node, s.Begin(paren), s.End(paren) - s.Begin(paren),
                                 std::string(s.Text(inner)), site));
      }
    }
  }
};

class DropStatement final : public MutationOperator {
 public:
  std::string_view name() const override { return "drop-statement"; }
  std::string_view summary() const override {
    return "an expression statement (an assignment, a call) removed; as a whole if, else or loop "
           "body, -> ; (never the only write of a stage output on its path, which would leave it "
           "undefined)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const StageSyntax::Statement& statement : s.statements) {
      const std::string_view output = OutputWritten(s, s.nodes[statement.root]);
      if (!output.empty() && (statement.alone || Writes(s, output) == 1)) continue;
      Edit edit;
      edit.offset = s.tokens[statement.first].offset;
      edit.length = s.tokens[statement.last].end() - edit.offset;
      edit.replacement = statement.alone ? ";" : "";
      edit.site = edit.offset;
      edit.before = Collapse(s.text.substr(edit.offset, edit.length));
      edit.after = "(removed)";
      edits.push_back(std::move(edit));
    }
  }

 private:
  // The stage output `root` assigns (an `out` variable, a block member of one, or a built-in
  // such as gl_Position), or "": without its only write on a path the output is undefined, and a
  // mutant's image would depend on what the driver left in memory.
  static std::string_view OutputWritten(const StageSyntax& s, const Node& root) {
    if (root.kind != NodeKind::kAssign) return {};
    const Node* target = &s.nodes[root.children[0]];
    while (target->kind == NodeKind::kMember || target->kind == NodeKind::kIndex) {
      if (s.VariableOf(*target) != nullptr) break;
      target = &s.nodes[target->children[0]];
    }
    if (target->kind == NodeKind::kIdentifier && s.Op(*target).starts_with("gl_")) {
      return s.Op(*target);
    }
    const StageSyntax::Variable* v = s.VariableOf(*target);
    if (v == nullptr || (v->storage != "out" && v->storage != "inout")) return {};
    return v->name;
  }
  // How many statements assign the output `name`.
  static int Writes(const StageSyntax& s, std::string_view name) {
    int writes = 0;
    for (const StageSyntax::Statement& statement : s.statements) {
      writes += OutputWritten(s, s.nodes[statement.root]) == name ? 1 : 0;
    }
    return writes;
  }
};

class DropCall final : public MutationOperator {
 public:
  std::string_view name() const override { return "drop-call"; }
  std::string_view summary() const override {
    return "f(a, ...) -> a for a function that is no constructor (a helper never applied, exp or "
           "sqrt left out)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      const std::string_view callee = s.Callee(node);
      if (callee.empty() || node.children.empty() || IsVectorConstructor(callee) ||
          callee.starts_with("mat")) {
        continue;
      }
      const Node& first = s.nodes[node.children[0]];
      edits.push_back(ReplaceNode(s, node, Fit(s.Text(first), Level(first, s), node.required),
                                  s.OpToken(node).offset));
    }
  }
};

// The variable a read of `node` is, if it is one (not written, not the base of a swizzle or a
// field, which other operators change), else null.
const StageSyntax::Variable* WholeRead(const StageSyntax& s, const Node& node) {
  if (node.lvalue) return nullptr;
  const StageSyntax::Variable* read = s.VariableOf(node);
  if (read == nullptr || read->array) return nullptr;
  const Node* parent = s.Parent(node);
  if (parent != nullptr && parent->kind == NodeKind::kMember && parent->children[0] == &node - s.nodes.data()) {
    return nullptr;
  }
  return read;
}

// The node of `node` shown with its context: its parent, if any.
const Node& Around(const StageSyntax& s, const Node& node) {
  const Node* parent = s.Parent(node);
  return parent != nullptr ? *parent : node;
}

class SetAlpha final : public MutationOperator {
 public:
  std::string_view name() const override { return "set-alpha"; }
  std::string_view summary() const override {
    return "vec4(x, a) -> vec4(x, 1.0) for an alpha a no constant; a vec4 variable v read -> "
           "vec4(v.rgb, 1.0)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (s.Callee(node) == "vec4" && node.children.size() == 2) {
        const Node& alpha = s.nodes[node.children[1]];
        if (alpha.kind == NodeKind::kLiteral) continue;
        edits.push_back(MakeEdit(s, node, s.Begin(alpha), s.End(alpha) - s.Begin(alpha), "1.0",
                                 s.Begin(alpha)));
        continue;
      }
      const StageSyntax::Variable* read = WholeRead(s, node);
      if (read == nullptr || read->type != "vec4") continue;
      const int begin = s.Begin(node);
      edits.push_back(MakeEdit(s, Around(s, node), begin, s.End(node) - begin,
                               "vec4(" + std::string(s.Text(node)) + ".rgb, 1.0)", begin));
    }
  }
};

class SwapOperands final : public MutationOperator {
 public:
  std::string_view name() const override { return "swap-operands"; }
  std::string_view summary() const override {
    return "m * v -> v * m where an operand is a matrix variable (a row vector for a column one)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kBinary || s.Op(node) != "*") continue;
      const Node& left = s.nodes[node.children[0]];
      const Node& right = s.nodes[node.children[1]];
      const auto matrix = [&](const Node& operand) {
        const StageSyntax::Variable* v = s.VariableOf(operand);
        return v != nullptr && v->type.starts_with("mat");
      };
      if (!matrix(left) && !matrix(right)) continue;
      const std::string swapped = Fit(s.Text(right), Level(right, s), kMultiplicativeLevel) +
                                  " * " +
                                  Fit(s.Text(left), Level(left, s), kMultiplicativeLevel + 1);
      edits.push_back(ReplaceNode(s, node, Fit(swapped, kMultiplicativeLevel, node.required),
                                  s.OpToken(node).offset));
    }
  }
};

class ChangeComponent final : public MutationOperator {
 public:
  std::string_view name() const override { return "change-component"; }
  std::string_view summary() const override {
    return "one component -> each other of its set (.z -> .x, .y, .w), or -> .xyz";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kMember) continue;
      const Token& field = s.OpToken(node);
      if (field.text.size() != 1) continue;
      for (const std::string_view set : {"xyzw", "rgba", "stpq"}) {
        if (set.find(field.text[0]) == std::string_view::npos) continue;
        for (const char c : set) {
          if (c == field.text[0]) continue;
          edits.push_back(
              MakeEdit(s, node, field.offset, 1, std::string(1, c), field.offset));
        }
        edits.push_back(
            MakeEdit(s, node, field.offset, 1, std::string(set.substr(0, 3)), field.offset));
        break;
      }
    }
  }
};

// One edit per read of a float variable that is a factor of a product, `rewrite` giving its new
// text from its own.
template <typename Rewrite>
void RewriteFloatFactors(const StageSyntax& s, std::vector<Edit>& edits, Rewrite rewrite) {
  for (const Node& node : s.nodes) {
    const StageSyntax::Variable* read = WholeRead(s, node);
    const Node* parent = s.Parent(node);
    if (read == nullptr || read->type != "float" || parent == nullptr ||
        parent->kind != NodeKind::kBinary || s.Op(*parent) != "*") {
      continue;
    }
    const int begin = s.Begin(node);
    edits.push_back(MakeEdit(s, *parent, begin, s.End(node) - begin, rewrite(s.Text(node)), begin));
  }
}

class Complement final : public MutationOperator {
 public:
  std::string_view name() const override { return "complement"; }
  std::string_view summary() const override {
    return "a float variable t read as a factor of a product -> (1.0 - t)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    RewriteFloatFactors(s, edits,
                        [](std::string_view t) { return "(1.0 - " + std::string(t) + ")"; });
  }
};

class RepeatFactor final : public MutationOperator {
 public:
  std::string_view name() const override { return "repeat-factor"; }
  std::string_view summary() const override {
    return "a float variable d read as a factor of a product -> d * d (a factor squared)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    RewriteFloatFactors(s, edits, [](std::string_view d) {
      return std::string(d) + " * " + std::string(d);
    });
  }
};

class RegroupSum final : public MutationOperator {
 public:
  std::string_view name() const override { return "regroup-sum"; }
  std::string_view summary() const override {
    return "a + b * c -> (a + b) * c and a * b + c -> a * (b + c), a sum's other side taken "
           "whole; f(a, ...) * c -> f(a * c, ...) for pow, max and min";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      if (node.kind != NodeKind::kBinary) continue;
      const std::string_view op = s.Op(node);
      const Node& left = s.nodes[node.children[0]];
      const Node& right = s.nodes[node.children[1]];
      const int site = s.OpToken(node).offset;
      if (op == "+" || op == "-") {
        const auto product = [&](const Node& n) {
          return n.kind == NodeKind::kBinary && (s.Op(n) == "*" || s.Op(n) == "/");
        };
        const std::string sum(op);
        if (product(right)) {
          const Node& r1 = s.nodes[right.children[0]];
          const Node& r2 = s.nodes[right.children[1]];
          const std::string text = "(" + std::string(s.Text(left)) + " " + sum + " " +
                                   std::string(s.Text(r1)) + ") " + std::string(s.Op(right)) +
                                   " " + Fit(s.Text(r2), Level(r2, s), kMultiplicativeLevel + 1);
          edits.push_back(ReplaceNode(s, node, Fit(text, kMultiplicativeLevel, node.required), site));
        }
        if (product(left)) {
          const Node& l1 = s.nodes[left.children[0]];
          const Node& l2 = s.nodes[left.children[1]];
          const std::string text = Fit(s.Text(l1), Level(l1, s), kMultiplicativeLevel) + " " +
                                   std::string(s.Op(left)) + " (" + std::string(s.Text(l2)) +
                                   " " + sum + " " + std::string(s.Text(right)) + ")";
          edits.push_back(ReplaceNode(s, node, Fit(text, kMultiplicativeLevel, node.required), site));
        }
        continue;
      }
      if (op != "*") continue;
      for (const bool call_left : {true, false}) {
        const Node& call = call_left ? left : right;
        const Node& factor = call_left ? right : left;
        const std::string_view callee = s.Callee(call);
        if ((callee != "pow" && callee != "max" && callee != "min") || call.children.empty()) {
          continue;
        }
        const Node& first = s.nodes[call.children[0]];
        const std::string moved =
            call_left ? Fit(s.Text(first), Level(first, s), kMultiplicativeLevel) + " * " +
                            Fit(s.Text(factor), Level(factor, s), kMultiplicativeLevel + 1)
                      : Fit(s.Text(factor), Level(factor, s), kMultiplicativeLevel) + " * " +
                            Fit(s.Text(first), Level(first, s), kMultiplicativeLevel + 1);
        std::string text(s.Text(call));
        const int offset = s.Begin(first) - s.Begin(call);
        text.replace(static_cast<std::size_t>(offset), s.End(first) - s.Begin(first), moved);
        edits.push_back(ReplaceNode(s, node, text, site));
      }
    }
  }
};

class TransformVector final : public MutationOperator {
 public:
  std::string_view name() const override { return "transform-vector"; }
  std::string_view summary() const override {
    return "a vec4 variable v read -> M * v for each mat4 uniform M (a vector in the wrong space)";
  }
  void Generate(const StageSyntax& s, std::vector<Edit>& edits) const override {
    for (const Node& node : s.nodes) {
      const StageSyntax::Variable* read = WholeRead(s, node);
      if (read == nullptr || read->type != "vec4") continue;
      const Node* parent = s.Parent(node);
      if (parent != nullptr && parent->kind == NodeKind::kBinary && s.Op(*parent) == "*") {
        continue;  // already transformed
      }
      const int begin = s.Begin(node);
      for (const StageSyntax::Variable& matrix : s.variables) {
        if (matrix.type != "mat4" || matrix.storage != "uniform" || matrix.array) continue;
        edits.push_back(MakeEdit(s, Around(s, node), begin, s.End(node) - begin,
                                 "(" + std::string(matrix.name) + " * " +
                                     std::string(s.Text(node)) + ")",
                                 begin));
      }
    }
  }
};

// Which of the default selections an operator is in.
enum class Use {
  kCheck,     // the mutation check's, and the feedback's
  kFeedback,  // the feedback's only
};

// Every operator and the names of the check's, built in one place.
struct Registry {
  std::vector<std::unique_ptr<MutationOperator>> operators;
  std::vector<std::string> check;
};

const Registry& Operators() {
  static const Registry registry = [] {
    Registry r;
    const auto add = [&r](std::unique_ptr<MutationOperator> op, Use use) {
      if (use == Use::kCheck) r.check.emplace_back(op->name());
      r.operators.push_back(std::move(op));
    };
    add(std::make_unique<SwapOperator>(), Use::kCheck);
    add(std::make_unique<ReverseComparison>(), Use::kCheck);
    add(std::make_unique<FlipSign>(), Use::kCheck);
    add(std::make_unique<DropTerm>(), Use::kCheck);
    add(std::make_unique<SwapArguments>(), Use::kCheck);
    add(std::make_unique<NudgeConstant>(), Use::kCheck);
    add(std::make_unique<RemoveNormalize>(), Use::kCheck);
    add(std::make_unique<RemoveClamp>(), Use::kCheck);
    add(std::make_unique<SwapComponent>(), Use::kCheck);
    add(std::make_unique<ConstantOutput>(), Use::kCheck);
    add(std::make_unique<ReplaceVariable>(), Use::kFeedback);
    add(std::make_unique<ChangeConstant>(), Use::kFeedback);
    add(std::make_unique<ChangeExponent>(), Use::kFeedback);
    add(std::make_unique<MaxToAbs>(), Use::kFeedback);
    add(std::make_unique<DropComplement>(), Use::kFeedback);
    add(std::make_unique<SwapAddMultiply>(), Use::kFeedback);
    add(std::make_unique<MoveParenthesis>(), Use::kFeedback);
    add(std::make_unique<DropStatement>(), Use::kFeedback);
    add(std::make_unique<SetAlpha>(), Use::kFeedback);
    add(std::make_unique<SwapOperands>(), Use::kFeedback);
    add(std::make_unique<ChangeComponent>(), Use::kFeedback);
    add(std::make_unique<Complement>(), Use::kFeedback);
    add(std::make_unique<RepeatFactor>(), Use::kFeedback);
    add(std::make_unique<RegroupSum>(), Use::kFeedback);
    add(std::make_unique<TransformVector>(), Use::kFeedback);
    add(std::make_unique<DropCall>(), Use::kFeedback);
    return r;
  }();
  return registry;
}

}  // namespace

const std::vector<std::unique_ptr<MutationOperator>>& MutationOperators() {
  return Operators().operators;
}

std::span<const std::string> CheckOperatorNames() { return Operators().check; }

std::vector<std::string_view> OperatorNames() {
  std::vector<std::string_view> names;
  for (const auto& op : MutationOperators()) names.push_back(op->name());
  return names;
}

Result<std::vector<Mutant>> MutateStage(Stage stage, std::string_view file, std::string_view text,
                                        std::span<const std::string> operators) {
  for (const std::string& wanted : operators) {
    const auto names = OperatorNames();
    if (std::find(names.begin(), names.end(), wanted) == names.end()) {
      return Fail("unknown mutation operator '" + wanted + "'");
    }
  }
  auto syntax = ParseStage(file, text);
  if (!syntax) return std::unexpected(syntax.error());

  struct Candidate {
    Edit edit;
    size_t op = 0;  // index in MutationOperators()
  };
  std::vector<Candidate> candidates;
  const auto& all = MutationOperators();
  for (size_t i = 0; i < all.size(); ++i) {
    if (!operators.empty() &&
        std::find(operators.begin(), operators.end(), all[i]->name()) == operators.end()) {
      continue;
    }
    if (!all[i]->AppliesTo(stage)) continue;
    std::vector<Edit> edits;
    all[i]->Generate(*syntax, edits);
    for (Edit& edit : edits) candidates.push_back({std::move(edit), i});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     return std::tie(a.edit.site, a.op) < std::tie(b.edit.site, b.op);
                   });

  std::vector<Mutant> mutants;
  std::set<std::string, std::less<>> seen{std::string(text)};  // no-ops and duplicates go
  for (Candidate& candidate : candidates) {
    const Edit& edit = candidate.edit;
    std::string mutated(text);
    mutated.replace(edit.offset, edit.length, edit.replacement);
    if (!seen.insert(mutated).second) continue;
    // The site's line and column, from the token that starts there or the line starts before.
    int line = 1;
    int line_start = 0;
    for (int i = 0; i < edit.site; ++i) {
      if (text[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    Mutant mutant;
    mutant.stage = stage;
    mutant.file = std::string(file);
    mutant.line = line;
    mutant.column = edit.site - line_start + 1;
    mutant.op = std::string(all[candidate.op]->name());
    mutant.description =
        "line " + std::to_string(line) + ": " + edit.before + " \u2192 " + edit.after;
    mutant.text = std::move(mutated);
    mutants.push_back(std::move(mutant));
  }
  return mutants;
}

}  // namespace shadecheck
