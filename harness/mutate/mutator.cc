#include "harness/mutate/mutator.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <tuple>
#include <utility>

namespace shadecheck {

/// Tokens and expression trees of one stage's function bodies.
class StageSyntax {
 public:
  enum class TokenKind { kIdentifier, kInt, kFloat, kPunct, kEnd };

  struct Token {
    TokenKind kind = TokenKind::kEnd;
    std::string_view text;
    int offset = 0;  // bytes into the source
    int line = 0;    // 1-based
    int column = 0;  // 1-based
    int end() const { return offset + static_cast<int>(text.size()); }
  };

  enum class NodeKind {
    kIdentifier,
    kLiteral,
    kParen,    // ( child )
    kCall,     // op = callee token; children = arguments
    kMember,   // child . op
    kIndex,    // child [ child ]
    kPostfix,  // child op (++ or --)
    kUnary,    // op child
    kBinary,   // child op child
    kTernary,  // child ? child : child
    kAssign,   // child op child
    kComma,    // child , child
  };

  struct Node {
    NodeKind kind = NodeKind::kIdentifier;
    int first = 0;  // first token, inclusive
    int last = 0;   // last token, inclusive
    int op = -1;    // operator, callee or field token
    std::vector<int> children;
    int parent = -1;
    int required = 1;     // least precedence the node's slot takes without parentheses
    bool lvalue = false;  // written to: an assignment target, an operand of ++ or --
  };

  std::string_view file;
  std::string_view text;
  std::vector<Token> tokens;  // the whole source's, ending with a kEnd token
  std::vector<Node> nodes;    // every expression node of every function body, in parse order

  const Token& OpToken(const Node& node) const { return tokens[node.op]; }
  std::string_view Op(const Node& node) const { return tokens[node.op].text; }
  int Begin(const Node& node) const { return tokens[node.first].offset; }
  int End(const Node& node) const { return tokens[node.last].end(); }
  std::string_view Text(const Node& node) const {
    return text.substr(Begin(node), End(node) - Begin(node));
  }
  const Node* Parent(const Node& node) const {
    return node.parent < 0 ? nullptr : &nodes[node.parent];
  }
  // A call's callee, or "" for other nodes.
  std::string_view Callee(const Node& node) const {
    return node.kind == NodeKind::kCall ? Op(node) : std::string_view();
  }
};

namespace {

using TokenKind = StageSyntax::TokenKind;
using Token = StageSyntax::Token;
using NodeKind = StageSyntax::NodeKind;
using Node = StageSyntax::Node;

// Binding strength, higher binds tighter (GLSL 4.60 §5.1).
constexpr int kComma = 1;
constexpr int kAssignment = 2;
constexpr int kConditional = 3;
constexpr int kUnaryLevel = 15;
constexpr int kPostfixLevel = 16;
constexpr int kPrimaryLevel = 17;

int BinaryLevel(std::string_view op) {
  static constexpr std::array<std::pair<std::string_view, int>, 19> kLevels{{
      {"||", 4},  {"^^", 5}, {"&&", 6}, {"|", 7},   {"^", 8},   {"&", 9},   {"==", 10},
      {"!=", 10}, {"<", 11}, {">", 11}, {"<=", 11}, {">=", 11}, {"<<", 12}, {">>", 12},
      {"+", 13},  {"-", 13}, {"*", 14}, {"/", 14},  {"%", 14},
  }};
  for (const auto& [name, level] : kLevels) {
    if (name == op) return level;
  }
  return 0;
}

bool IsAssignmentOp(std::string_view op) {
  static constexpr std::array<std::string_view, 11> kOps{
      "=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="};
  return std::find(kOps.begin(), kOps.end(), op) != kOps.end();
}

int Level(const Node& node, const StageSyntax& syntax) {
  switch (node.kind) {
    case NodeKind::kIdentifier:
    case NodeKind::kLiteral:
    case NodeKind::kParen:
      return kPrimaryLevel;
    case NodeKind::kCall:
    case NodeKind::kMember:
    case NodeKind::kIndex:
    case NodeKind::kPostfix:
      return kPostfixLevel;
    case NodeKind::kUnary:
      return kUnaryLevel;
    case NodeKind::kBinary:
      return BinaryLevel(syntax.Op(node));
    case NodeKind::kTernary:
      return kConditional;
    case NodeKind::kAssign:
      return kAssignment;
    case NodeKind::kComma:
      return kComma;
  }
  return kComma;
}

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

std::string Located(std::string_view file, int line, int column, std::string_view message) {
  return std::string(file) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
         std::string(message);
}

// ---------------------------------------------------------------------------------------------
// Tokenizer: comments and preprocessor lines vanish; every other byte belongs to a token.

bool IsIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsIdentChar(char c) { return IsIdentStart(c) || IsDigit(c); }

Result<std::vector<Token>> Tokenize(std::string_view file, std::string_view text) {
  static constexpr std::array<std::string_view, 21> kLongPuncts{
      "<<=", ">>=", "++", "--", "<=", ">=", "==", "!=", "&&", "||", "^^",
      "+=",  "-=",  "*=", "/=", "%=", "&=", "|=", "^=", "<<", ">>"};
  static constexpr std::string_view kShortPuncts = "()[]{}.,;+-*/%<>=!~?:&|^";

  std::vector<Token> tokens;
  const int size = static_cast<int>(text.size());
  int i = 0;
  int line = 1;
  int line_start = 0;
  bool line_blank = true;  // only whitespace so far on this line: '#' starts a directive
  const auto newline = [&](int at) {
    ++line;
    line_start = at + 1;
    line_blank = true;
  };
  while (i < size) {
    const char c = text[i];
    const int column = i - line_start + 1;
    if (c == '\n') {
      newline(i);
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else if (c == '/' && i + 1 < size && text[i + 1] == '/') {
      while (i < size && text[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < size && text[i + 1] == '*') {
      const int start_line = line;
      i += 2;
      while (i < size && !(text[i] == '*' && i + 1 < size && text[i + 1] == '/')) {
        if (text[i] == '\n') newline(i);  // a comment is blank space: '#' may follow it
        ++i;
      }
      if (i >= size) return Fail(Located(file, start_line, column, "unterminated comment"));
      i += 2;
    } else if (c == '#') {
      if (!line_blank) return Fail(Located(file, line, column, "'#' in the middle of a line"));
      // A directive runs to the end of the line, continued by a backslash before the break.
      while (i < size && text[i] != '\n') {
        if (text[i] == '\\' && i + 1 < size && text[i + 1] == '\n') {
          newline(i + 1);
          i += 2;
          continue;
        }
        ++i;
      }
    } else if (IsIdentStart(c)) {
      const int start = i;
      while (i < size && IsIdentChar(text[i])) ++i;
      tokens.push_back(
          {TokenKind::kIdentifier, text.substr(start, i - start), start, line, column});
      line_blank = false;
    } else if (IsDigit(c) || (c == '.' && i + 1 < size && IsDigit(text[i + 1]))) {
      const int start = i;
      bool is_float = false;
      if (c == '0' && i + 1 < size && (text[i + 1] == 'x' || text[i + 1] == 'X')) {
        i += 2;
        while (i < size && std::isxdigit(static_cast<unsigned char>(text[i]))) ++i;
      } else {
        while (i < size && IsDigit(text[i])) ++i;
        if (i < size && text[i] == '.') {
          is_float = true;
          ++i;
          while (i < size && IsDigit(text[i])) ++i;
        }
        if (i < size && (text[i] == 'e' || text[i] == 'E')) {
          is_float = true;
          ++i;
          if (i < size && (text[i] == '+' || text[i] == '-')) ++i;
          while (i < size && IsDigit(text[i])) ++i;
        }
      }
      if (i < size && (text[i] == 'f' || text[i] == 'F')) {
        is_float = true;
        ++i;
      } else if (i + 1 < size && (text.substr(i, 2) == "lf" || text.substr(i, 2) == "LF")) {
        is_float = true;
        i += 2;
      } else if (i < size && (text[i] == 'u' || text[i] == 'U')) {
        ++i;
      }
      if (i < size && IsIdentChar(text[i])) {
        return Fail(Located(file, line, column, "malformed number"));
      }
      tokens.push_back({is_float ? TokenKind::kFloat : TokenKind::kInt,
                        text.substr(start, i - start), start, line, column});
      line_blank = false;
    } else {
      std::string_view punct;
      for (const std::string_view candidate : kLongPuncts) {
        if (text.substr(i, candidate.size()) == candidate) {
          punct = candidate;
          break;
        }
      }
      if (punct.empty() && kShortPuncts.find(c) != std::string_view::npos) {
        punct = text.substr(i, 1);
      }
      if (punct.empty()) {
        return Fail(
            Located(file, line, column, "unexpected character '" + std::string(1, c) + "'"));
      }
      tokens.push_back({TokenKind::kPunct, text.substr(i, punct.size()), i, line, column});
      i += static_cast<int>(punct.size());
      line_blank = false;
    }
  }
  tokens.push_back({TokenKind::kEnd, text.substr(size), size, line, size - line_start + 1});
  return tokens;
}

// ---------------------------------------------------------------------------------------------
// Parser: statements of function bodies, expressions as trees; declarations' types and names
// are stepped over, their initialisers parsed.

class Parser {
 public:
  explicit Parser(StageSyntax& syntax) : s_(syntax) {}

  // Finds every function definition at file scope and parses its body.
  Result<void> Parse() {
    int depth = 0;
    for (pos_ = 0; Peek().kind != TokenKind::kEnd;) {
      const Token& token = Peek();
      if (Is(token, "{") && depth == 0 && pos_ > 0 && Is(s_.tokens[pos_ - 1], ")")) {
        if (auto ok = Block(); !ok) return ok;
        continue;
      }
      if (Is(token, "{") || Is(token, "(")) ++depth;
      if (Is(token, "}") || Is(token, ")")) {
        if (--depth < 0) return ErrorAt(token, "unbalanced '" + std::string(token.text) + "'");
      }
      ++pos_;
    }
    if (depth != 0) return ErrorAt(Peek(), "unbalanced brackets at the end of the file");
    MarkLvalues();
    return {};
  }

 private:
  const Token& Peek(int ahead = 0) const {
    const size_t at = std::min(pos_ + ahead, s_.tokens.size() - 1);
    return s_.tokens[at];
  }
  static bool Is(const Token& token, std::string_view punct) {
    return token.kind == TokenKind::kPunct && token.text == punct;
  }
  static bool IsWord(const Token& token, std::string_view word) {
    return token.kind == TokenKind::kIdentifier && token.text == word;
  }
  bool At(std::string_view punct) const { return Is(Peek(), punct); }
  bool AtWord(std::string_view word) const { return IsWord(Peek(), word); }

  std::unexpected<Error> ErrorAt(const Token& token, std::string_view message) const {
    return Fail(Located(s_.file, token.line, token.column, message));
  }
  Result<void> Expect(std::string_view punct, std::string_view after) {
    if (!At(punct)) {
      const std::string found = Peek().kind == TokenKind::kEnd
                                    ? "the end of the file"
                                    : "'" + std::string(Peek().text) + "'";
      return ErrorAt(Peek(), "expected '" + std::string(punct) + "' " + std::string(after) +
                                 ", found " + found);
    }
    ++pos_;
    return {};
  }

  int New(NodeKind kind, int first, int last, int op) {
    Node node;
    node.kind = kind;
    node.first = first;
    node.last = last;
    node.op = op;
    s_.nodes.push_back(std::move(node));
    return static_cast<int>(s_.nodes.size()) - 1;
  }
  void Adopt(int parent, int child, int required) {
    s_.nodes[parent].children.push_back(child);
    s_.nodes[child].parent = parent;
    s_.nodes[child].required = required;
  }
  int Here() const { return static_cast<int>(pos_); }

  // An expression at the root of a statement, initialiser or condition.
  Result<int> Root(int min_level) {
    auto root = Expression(min_level);
    if (root) s_.nodes[*root].required = min_level;
    return root;
  }

  // `{` statements `}`.
  Result<void> Block() {
    if (auto ok = Expect("{", "to open a block"); !ok) return ok;
    while (!At("}")) {
      if (Peek().kind == TokenKind::kEnd) return ErrorAt(Peek(), "unterminated block");
      if (auto ok = Statement(); !ok) return ok;
    }
    ++pos_;
    return {};
  }

  Result<void> Condition(std::string_view keyword) {
    if (auto ok = Expect("(", "after '" + std::string(keyword) + "'"); !ok) return ok;
    if (auto root = Root(kComma); !root) return std::unexpected(root.error());
    return Expect(")", "after the condition");
  }

  Result<void> Statement() {
    if (At("{")) return Block();
    if (At(";")) {
      ++pos_;
      return {};
    }
    if (AtWord("if")) {
      ++pos_;
      if (auto ok = Condition("if"); !ok) return ok;
      if (auto ok = Statement(); !ok) return ok;
      if (AtWord("else")) {
        ++pos_;
        return Statement();
      }
      return {};
    }
    if (AtWord("while")) {
      ++pos_;
      if (auto ok = Condition("while"); !ok) return ok;
      return Statement();
    }
    if (AtWord("do")) {
      ++pos_;
      if (auto ok = Statement(); !ok) return ok;
      if (!AtWord("while")) return ErrorAt(Peek(), "expected 'while' after a do body");
      ++pos_;
      if (auto ok = Condition("while"); !ok) return ok;
      return Expect(";", "after do-while");
    }
    if (AtWord("for")) {
      ++pos_;
      if (auto ok = Expect("(", "after 'for'"); !ok) return ok;
      if (auto ok = SimpleStatement(); !ok) return ok;
      if (!At(";")) {
        if (auto root = Root(kComma); !root) return std::unexpected(root.error());
      }
      if (auto ok = Expect(";", "after the loop condition"); !ok) return ok;
      if (!At(")")) {
        if (auto root = Root(kComma); !root) return std::unexpected(root.error());
      }
      if (auto ok = Expect(")", "after the loop clauses"); !ok) return ok;
      return Statement();
    }
    if (AtWord("switch")) {
      ++pos_;
      if (auto ok = Condition("switch"); !ok) return ok;
      return Block();
    }
    if (AtWord("case")) {
      ++pos_;
      if (auto root = Root(kComma); !root) return std::unexpected(root.error());
      return Expect(":", "after the case label");
    }
    if (AtWord("default")) {
      ++pos_;
      return Expect(":", "after 'default'");
    }
    if (AtWord("return")) {
      ++pos_;
      if (!At(";")) {
        if (auto root = Root(kComma); !root) return std::unexpected(root.error());
      }
      return Expect(";", "after the returned value");
    }
    if (AtWord("break") || AtWord("continue") || AtWord("discard")) {
      ++pos_;
      return Expect(";", "after '" + std::string(s_.tokens[pos_ - 1].text) + "'");
    }
    return SimpleStatement();
  }

  // A declaration or an expression, then ';'.
  Result<void> SimpleStatement() {
    static constexpr std::array<std::string_view, 7> kQualifiers{
        "const", "highp", "mediump", "lowp", "precise", "invariant", "flat"};
    size_t type = pos_;
    while (std::find(kQualifiers.begin(), kQualifiers.end(), s_.tokens[type].text) !=
               kQualifiers.end() &&
           s_.tokens[type].kind == TokenKind::kIdentifier) {
      ++type;
    }
    if (s_.tokens[type].kind == TokenKind::kIdentifier &&
        s_.tokens[type + 1].kind == TokenKind::kIdentifier) {
      pos_ = type + 1;
      return Declarators();
    }
    if (At(";")) {
      ++pos_;
      return {};
    }
    if (auto root = Root(kComma); !root) return std::unexpected(root.error());
    return Expect(";", "after the expression");
  }

  // `name [size] = initialiser, ...;` after the type: names and sizes stay, initialisers parse.
  Result<void> Declarators() {
    while (true) {
      if (Peek().kind != TokenKind::kIdentifier) return ErrorAt(Peek(), "expected a variable name");
      ++pos_;
      while (At("[")) {
        int depth = 0;
        do {
          if (Peek().kind == TokenKind::kEnd) return ErrorAt(Peek(), "unterminated array size");
          if (At("[")) ++depth;
          if (At("]")) --depth;
          ++pos_;
        } while (depth > 0);
      }
      if (At("=")) {
        ++pos_;
        if (auto root = Root(kAssignment); !root) return std::unexpected(root.error());
      }
      if (!At(",")) break;
      ++pos_;
    }
    return Expect(";", "after the declaration");
  }

  // Precedence climbing over binary, conditional, assignment and comma operators.
  Result<int> Expression(int min_level) {
    auto left = Unary();
    if (!left) return left;
    int node = *left;
    while (true) {
      const Token& op = Peek();
      if (op.kind != TokenKind::kPunct) break;
      const int at = Here();
      if (Is(op, ",")) {
        if (min_level > kComma) break;
        ++pos_;
        auto right = Expression(kAssignment);
        if (!right) return right;
        node = Combine(NodeKind::kComma, at, node, *right, kComma, kAssignment);
      } else if (IsAssignmentOp(op.text)) {
        if (min_level > kAssignment) break;
        ++pos_;
        auto right = Expression(kAssignment);  // right-associative
        if (!right) return right;
        node = Combine(NodeKind::kAssign, at, node, *right, kUnaryLevel, kAssignment);
      } else if (Is(op, "?")) {
        if (min_level > kConditional) break;
        ++pos_;
        auto middle = Expression(kComma);
        if (!middle) return middle;
        if (auto ok = Expect(":", "in a conditional expression"); !ok) {
          return std::unexpected(ok.error());
        }
        auto right = Expression(kAssignment);
        if (!right) return right;
        const int cond = node;
        node = New(NodeKind::kTernary, s_.nodes[cond].first, s_.nodes[*right].last, at);
        Adopt(node, cond, kConditional + 1);
        Adopt(node, *middle, kComma);
        Adopt(node, *right, kAssignment);
      } else if (const int level = BinaryLevel(op.text); level > 0) {
        if (level < min_level) break;
        ++pos_;
        auto right = Expression(level + 1);  // left-associative
        if (!right) return right;
        node = Combine(NodeKind::kBinary, at, node, *right, level, level + 1);
      } else {
        break;
      }
    }
    return node;
  }

  int Combine(NodeKind kind, int op, int left, int right, int left_required, int right_required) {
    const int node = New(kind, s_.nodes[left].first, s_.nodes[right].last, op);
    Adopt(node, left, left_required);
    Adopt(node, right, right_required);
    return node;
  }

  Result<int> Unary() {
    const Token& op = Peek();
    if (Is(op, "-") || Is(op, "+") || Is(op, "!") || Is(op, "~") || Is(op, "++") || Is(op, "--")) {
      const int at = Here();
      ++pos_;
      auto operand = Unary();
      if (!operand) return operand;
      const int node = New(NodeKind::kUnary, at, s_.nodes[*operand].last, at);
      Adopt(node, *operand, kUnaryLevel);
      return node;
    }
    return Postfix();
  }

  Result<int> Postfix() {
    auto primary = Primary();
    if (!primary) return primary;
    int node = *primary;
    while (true) {
      const int at = Here();
      if (At("(") && s_.nodes[node].kind == NodeKind::kIdentifier) {
        // A call or a constructor: the callee is the identifier itself.
        const int callee = s_.nodes[node].first;
        s_.nodes.pop_back();  // the identifier node was the last one added
        node = New(NodeKind::kCall, callee, callee, callee);
        ++pos_;
        if (AtWord("void") && Is(Peek(1), ")")) ++pos_;
        while (!At(")")) {
          auto argument = Expression(kAssignment);
          if (!argument) return argument;
          Adopt(node, *argument, kAssignment);
          if (!At(",")) break;
          ++pos_;
        }
        if (auto ok = Expect(")", "after the arguments"); !ok) return std::unexpected(ok.error());
        s_.nodes[node].last = Here() - 1;
      } else if (At("[")) {
        ++pos_;
        auto index = Expression(kComma);
        if (!index) return index;
        if (auto ok = Expect("]", "after the index"); !ok) return std::unexpected(ok.error());
        const int base = node;
        node = New(NodeKind::kIndex, s_.nodes[base].first, Here() - 1, at);
        Adopt(node, base, kPostfixLevel);
        Adopt(node, *index, kComma);
      } else if (At(".")) {
        ++pos_;
        if (Peek().kind != TokenKind::kIdentifier)
          return ErrorAt(Peek(), "expected a field after '.'");
        const int field = Here();
        ++pos_;
        const int base = node;
        node = New(NodeKind::kMember, s_.nodes[base].first, field, field);
        Adopt(node, base, kPostfixLevel);
      } else if (At("++") || At("--")) {
        ++pos_;
        const int base = node;
        node = New(NodeKind::kPostfix, s_.nodes[base].first, at, at);
        Adopt(node, base, kPostfixLevel);
      } else {
        return node;
      }
    }
  }

  Result<int> Primary() {
    const Token& token = Peek();
    const int at = Here();
    if (token.kind == TokenKind::kIdentifier) {
      ++pos_;
      return New(NodeKind::kIdentifier, at, at, at);
    }
    if (token.kind == TokenKind::kInt || token.kind == TokenKind::kFloat) {
      ++pos_;
      return New(NodeKind::kLiteral, at, at, at);
    }
    if (Is(token, "(")) {
      ++pos_;
      auto inner = Expression(kComma);
      if (!inner) return inner;
      if (auto ok = Expect(")", "to close the parenthesis"); !ok)
        return std::unexpected(ok.error());
      const int node = New(NodeKind::kParen, at, Here() - 1, at);
      Adopt(node, *inner, kComma);
      return node;
    }
    const std::string found =
        token.kind == TokenKind::kEnd ? "the end of the file" : "'" + std::string(token.text) + "'";
    return ErrorAt(token, "expected an expression, found " + found);
  }

  // Assignment targets and ++/-- operands are written, not read: no sign to flip there.
  void MarkLvalues() {
    for (size_t i = 0; i < s_.nodes.size(); ++i) {
      const Node& node = s_.nodes[i];
      const bool increments = (node.kind == NodeKind::kUnary || node.kind == NodeKind::kPostfix) &&
                              (s_.Op(node) == "++" || s_.Op(node) == "--");
      if (node.kind == NodeKind::kAssign || increments) MarkWritten(node.children[0]);
    }
  }
  void MarkWritten(int index) {
    Node& node = s_.nodes[index];
    node.lvalue = true;
    if (node.kind == NodeKind::kMember || node.kind == NodeKind::kIndex ||
        node.kind == NodeKind::kParen) {
      MarkWritten(node.children[0]);
    }
  }

  StageSyntax& s_;
  size_t pos_ = 0;
};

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
      // A '-' or '+' right before would fuse with the new '-' into '--' or '+-'... keep apart.
      const int begin = s.Begin(node);
      const char before = begin > 0 ? s.text[begin - 1] : ' ';
      const std::string minus = before == '-' || before == '+' ? " -" : "-";
      edits.push_back(MakeEdit(s, DisplayFor(s, node), begin, 0, minus, begin));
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
  size_t digits = literal.size();
  while (digits > 0 && (literal[digits - 1] == 'f' || literal[digits - 1] == 'F' ||
                        literal[digits - 1] == 'l' || literal[digits - 1] == 'L')) {
    --digits;
  }
  const std::string number(literal.substr(0, digits));
  const double value = std::strtod(number.c_str(), nullptr);
  const double nudged = value + std::max(kNudgeRelative * std::abs(value), kNudgeAbsolute);
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), nudged);
  std::string out(buffer.data(), error == std::errc() ? end : buffer.data());
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out + std::string(literal.substr(digits));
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
      } else if (token.text.starts_with("0x") || token.text.starts_with("0X")) {
        continue;
      } else {
        const bool is_unsigned = token.text.ends_with("u") || token.text.ends_with("U");
        const std::string_view digits = token.text.substr(0, token.text.size() - is_unsigned);
        long long value = 0;
        if (std::from_chars(digits.data(), digits.data() + digits.size(), value).ec !=
            std::errc()) {
          continue;
        }
        replacement = std::to_string(value + 1) +
                      (is_unsigned ? std::string(1, token.text.back()) : std::string());
      }
      edits.push_back(MakeEdit(s, DisplayFor(s, node), token.offset,
                               static_cast<int>(token.text.size()), std::move(replacement),
                               token.offset));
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
    static const std::set<std::string_view, std::less<>> kConstructors{
        "float", "int",   "uint",  "double", "vec2",  "vec3",  "vec4",  "ivec2",
        "ivec3", "ivec4", "uvec2", "uvec3",  "uvec4", "dvec2", "dvec3", "dvec4"};
    switch (node.kind) {
      case NodeKind::kLiteral:
        return true;
      case NodeKind::kParen:
      case NodeKind::kUnary:
        return Constant(s, s.nodes[node.children[0]]);
      case NodeKind::kCall:
        if (!kConstructors.contains(s.Callee(node))) return false;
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

}  // namespace

const std::vector<std::unique_ptr<MutationOperator>>& MutationOperators() {
  static const std::vector<std::unique_ptr<MutationOperator>> operators = [] {
    std::vector<std::unique_ptr<MutationOperator>> all;
    all.push_back(std::make_unique<SwapOperator>());
    all.push_back(std::make_unique<ReverseComparison>());
    all.push_back(std::make_unique<FlipSign>());
    all.push_back(std::make_unique<DropTerm>());
    all.push_back(std::make_unique<SwapArguments>());
    all.push_back(std::make_unique<NudgeConstant>());
    all.push_back(std::make_unique<RemoveNormalize>());
    all.push_back(std::make_unique<RemoveClamp>());
    all.push_back(std::make_unique<SwapComponent>());
    return all;
  }();
  return operators;
}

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
  StageSyntax syntax;
  syntax.file = file;
  syntax.text = text;
  auto tokens = Tokenize(file, text);
  if (!tokens) return std::unexpected(tokens.error());
  syntax.tokens = std::move(*tokens);
  if (auto parsed = Parser(syntax).Parse(); !parsed) return std::unexpected(parsed.error());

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
    std::vector<Edit> edits;
    all[i]->Generate(syntax, edits);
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
