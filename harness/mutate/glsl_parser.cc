#include "harness/mutate/glsl_parser.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <span>
#include <string>
#include <utility>

namespace shadecheck {
namespace {

using TokenKind = StageSyntax::TokenKind;
using Token = StageSyntax::Token;
using NodeKind = StageSyntax::NodeKind;
using Node = StageSyntax::Node;
using Variable = StageSyntax::Variable;

// The binding strength of binary operator `op` on glsl_parser.h's scale; 0 for any other token.
int BinaryLevel(std::string_view op) {
  static constexpr std::array<std::pair<std::string_view, int>, 19> kLevels{{
      {"||", 4},
      {"^^", 5},
      {"&&", 6},
      {"|", 7},
      {"^", 8},
      {"&", 9},
      {"==", 10},
      {"!=", 10},
      {"<", 11},
      {">", 11},
      {"<=", 11},
      {">=", 11},
      {"<<", 12},
      {">>", 12},
      {"+", kAdditiveLevel},
      {"-", kAdditiveLevel},
      {"*", kMultiplicativeLevel},
      {"/", kMultiplicativeLevel},
      {"%", kMultiplicativeLevel},
  }};
  for (const auto& [name, level] : kLevels) {
    if (name == op) return level;
  }
  return 0;
}

// Qualifiers that say where a variable's value comes from; "const" yields to any other.
constexpr std::array<std::string_view, 9> kStorageQualifiers{
    "const", "uniform", "in", "out", "inout", "varying", "attribute", "buffer", "shared"};
// The other qualifiers a declaration may start with, stepped over.
constexpr std::array<std::string_view, 16> kOtherQualifiers{
    "highp",    "mediump",  "lowp",      "precise",      "invariant", "flat",
    "smooth",   "centroid", "sample",    "patch",        "coherent",  "volatile",
    "restrict", "readonly", "writeonly", "noperspective"};

bool Contains(std::span<const std::string_view> words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

bool IsAssignmentOp(std::string_view op) {
  static constexpr std::array<std::string_view, 11> kOps{
      "=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="};
  return std::find(kOps.begin(), kOps.end(), op) != kOps.end();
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

  // Finds every function definition at file scope and parses its body; lists the variables
  // global declarations declare.
  Result<void> Parse() {
    int depth = 0;
    bool start = true;  // at the first token of a global declaration or definition
    for (pos_ = 0; Peek().kind != TokenKind::kEnd;) {
      const Token& token = Peek();
      if (Is(token, "{") && depth == 0 && pos_ > 0 && Is(s_.tokens[pos_ - 1], ")")) {
        if (auto ok = FunctionBody(); !ok) return ok;
        start = true;
        continue;
      }
      if (start && depth == 0) GlobalDeclaration();
      if (Is(token, "{") || Is(token, "(")) ++depth;
      if (Is(token, "}") || Is(token, ")")) {
        if (--depth < 0) return ErrorAt(token, "unbalanced '" + std::string(token.text) + "'");
      }
      start = depth == 0 && (Is(token, ";") || Is(token, "}"));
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
  const Token& TokenAt(size_t at) const { return s_.tokens[std::min(at, s_.tokens.size() - 1)]; }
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

  // ---------------------------------------------------------------------------------------------
  // Declarations: the variables in scope, for operators that read them.

  // The index past the bracket that closes the one at `open`.
  size_t PastClosing(size_t open) const {
    int depth = 0;
    size_t at = open;
    do {
      const Token& token = TokenAt(at);
      if (token.kind == TokenKind::kEnd) return at;
      if (Is(token, "(") || Is(token, "[") || Is(token, "{")) ++depth;
      if (Is(token, ")") || Is(token, "]") || Is(token, "}")) --depth;
      ++at;
    } while (depth > 0);
    return at;
  }

  // The first token at or after `at` that is no qualifier (a layout(...) is one); `storage` is
  // set to the storage qualifier among them.
  size_t SkipQualifiers(size_t at, std::string_view& storage) const {
    while (true) {
      const Token& token = TokenAt(at);
      if (IsWord(token, "layout") && Is(TokenAt(at + 1), "(")) {
        at = PastClosing(at + 1);
      } else if (token.kind == TokenKind::kIdentifier && Contains(kStorageQualifiers, token.text)) {
        if (storage.empty() || storage == "const") storage = token.text;
        ++at;
      } else if (token.kind == TokenKind::kIdentifier && Contains(kOtherQualifiers, token.text)) {
        ++at;
      } else {
        return at;
      }
    }
  }

  // Scopes: a variable declared inside one ends at the scope's last token.
  void OpenScope() { scopes_.push_back(s_.variables.size()); }
  void CloseScope(int last) {
    for (size_t i = scopes_.back(); i < s_.variables.size(); ++i) {
      if (s_.variables[i].end < 0) s_.variables[i].end = last;
    }
    scopes_.pop_back();
  }

  // A global declaration at the current token: its variables, or a block's members, are listed;
  // anything else (a function, a struct, a precision statement) is left alone. Reads only.
  void GlobalDeclaration() {
    std::string_view storage;
    const size_t type = SkipQualifiers(pos_, storage);
    const Token& name = TokenAt(type);
    if (name.kind != TokenKind::kIdentifier || IsWord(name, "struct") ||
        IsWord(name, "precision")) {
      return;
    }
    if (!Is(TokenAt(type + 1), "{")) {
      GlobalDeclarators(type, storage, {}, false);
      return;
    }
    // `Block { members } instance;`: each member a global, or instance.member.
    const size_t close = PastClosing(type + 1) - 1;
    const Token& instance = TokenAt(close + 1);
    const std::string_view instance_name =
        instance.kind == TokenKind::kIdentifier ? instance.text : std::string_view();
    const bool array = !instance_name.empty() && Is(TokenAt(close + 2), "[");
    for (size_t member = type + 2; member < close;) {
      std::string_view member_storage = storage;
      GlobalDeclarators(SkipQualifiers(member, member_storage), member_storage, instance_name,
                        array);
      while (member < close && !Is(TokenAt(member), ";")) ++member;
      ++member;
    }
  }

  // `type name [size] = initialiser, ...` at file scope: initialisers are stepped over.
  void GlobalDeclarators(size_t type, std::string_view storage, std::string_view instance,
                         bool array) {
    for (size_t at = type + 1; TokenAt(at).kind == TokenKind::kIdentifier;) {
      const Token& name = TokenAt(at++);
      if (Is(TokenAt(at), "(")) return;  // a function
      Variable variable{TokenAt(type).text, name.text, instance, storage, array};
      if (Is(TokenAt(at), "[")) {
        variable.array = true;
        at = PastClosing(at);
      }
      if (Is(TokenAt(at), "=")) {
        while (TokenAt(at).kind != TokenKind::kEnd && !Is(TokenAt(at), ",") &&
               !Is(TokenAt(at), ";")) {
          at = Is(TokenAt(at), "(") || Is(TokenAt(at), "[") ? PastClosing(at) : at + 1;
        }
      }
      variable.visible = static_cast<int>(at);
      variable.end = static_cast<int>(s_.tokens.size()) - 1;
      s_.variables.push_back(variable);
      if (!Is(TokenAt(at), ",")) return;
      ++at;
    }
  }

  // A function definition's body, its parameters in scope through it.
  Result<void> FunctionBody() {
    size_t open = pos_ - 1;  // the '(' of the ')' before the body
    for (int depth = 0;; --open) {
      if (Is(TokenAt(open), ")")) ++depth;
      if (Is(TokenAt(open), "(") && --depth == 0) break;
    }
    OpenScope();
    for (size_t at = open + 1; at < pos_ - 1; ++at) {
      std::string_view storage;
      const size_t type = SkipQualifiers(at, storage);
      const Token& name = TokenAt(type + 1);
      if (name.kind == TokenKind::kIdentifier) {
        s_.variables.push_back(
            {TokenAt(type).text, name.text, {}, storage, Is(TokenAt(type + 2), "["), Here(), -1});
      }
      at = type;
      while (at < pos_ - 1 && !Is(TokenAt(at), ",")) {
        at = Is(TokenAt(at), "[") ? PastClosing(at) : at + 1;
      }
    }
    auto body = Block();
    CloseScope(Here() - 1);
    return body;
  }

  // ---------------------------------------------------------------------------------------------
  // Statements.

  // Where a statement stands: which are listed, and whether dropping one leaves a ';'.
  enum class Place { kBlock, kAlone, kForInit };

  // `{` statements `}`.
  Result<void> Block() {
    if (auto ok = Expect("{", "to open a block"); !ok) return ok;
    OpenScope();
    while (!At("}")) {
      if (Peek().kind == TokenKind::kEnd) return ErrorAt(Peek(), "unterminated block");
      if (auto ok = Statement(Place::kBlock); !ok) return ok;
    }
    CloseScope(Here());
    ++pos_;
    return {};
  }

  Result<void> Condition(std::string_view keyword) {
    if (auto ok = Expect("(", "after '" + std::string(keyword) + "'"); !ok) return ok;
    if (auto root = Root(kComma); !root) return std::unexpected(root.error());
    return Expect(")", "after the condition");
  }

  Result<void> Statement(Place place) {
    if (At("{")) return Block();
    if (At(";")) {
      ++pos_;
      return {};
    }
    if (AtWord("if")) {
      ++pos_;
      if (auto ok = Condition("if"); !ok) return ok;
      if (auto ok = Statement(Place::kAlone); !ok) return ok;
      if (AtWord("else")) {
        ++pos_;
        return Statement(Place::kAlone);
      }
      return {};
    }
    if (AtWord("while")) {
      ++pos_;
      if (auto ok = Condition("while"); !ok) return ok;
      return Statement(Place::kAlone);
    }
    if (AtWord("do")) {
      ++pos_;
      if (auto ok = Statement(Place::kAlone); !ok) return ok;
      if (!AtWord("while")) return ErrorAt(Peek(), "expected 'while' after a do body");
      ++pos_;
      if (auto ok = Condition("while"); !ok) return ok;
      return Expect(";", "after do-while");
    }
    if (AtWord("for")) {
      ++pos_;
      if (auto ok = Expect("(", "after 'for'"); !ok) return ok;
      OpenScope();  // the init's variables are the loop's
      if (auto ok = SimpleStatement(Place::kForInit); !ok) return ok;
      if (!At(";")) {
        if (auto root = Root(kComma); !root) return std::unexpected(root.error());
      }
      if (auto ok = Expect(";", "after the loop condition"); !ok) return ok;
      if (!At(")")) {
        if (auto root = Root(kComma); !root) return std::unexpected(root.error());
      }
      if (auto ok = Expect(")", "after the loop clauses"); !ok) return ok;
      auto body = Statement(Place::kAlone);
      CloseScope(Here() - 1);
      return body;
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
    return SimpleStatement(place);
  }

  // A declaration or an expression, then ';'. An expression statement is listed unless it is a
  // for loop's init.
  Result<void> SimpleStatement(Place place) {
    std::string_view storage;
    const size_t type = SkipQualifiers(pos_, storage);
    if (TokenAt(type).kind == TokenKind::kIdentifier &&
        TokenAt(type + 1).kind == TokenKind::kIdentifier) {
      pos_ = type + 1;
      return Declarators(TokenAt(type).text, storage);
    }
    if (At(";")) {
      ++pos_;
      return {};
    }
    const int first = Here();
    auto root = Root(kComma);
    if (!root) return std::unexpected(root.error());
    if (auto ok = Expect(";", "after the expression"); !ok) return ok;
    if (place != Place::kForInit) {
      s_.statements.push_back({*root, first, Here() - 1, place == Place::kAlone});
    }
    return {};
  }

  // `name [size] = initialiser, ...;` after the type: names and sizes stay, initialisers parse;
  // each name is listed, in scope after its initialiser.
  Result<void> Declarators(std::string_view type, std::string_view storage) {
    while (true) {
      if (Peek().kind != TokenKind::kIdentifier) return ErrorAt(Peek(), "expected a variable name");
      Variable variable{type, Peek().text, {}, storage};
      ++pos_;
      while (At("[")) {
        variable.array = true;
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
      variable.visible = Here();
      variable.end = -1;  // until its scope closes
      s_.variables.push_back(variable);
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
  std::vector<size_t> scopes_;  // per open scope, the count of variables declared before it
};

}  // namespace

const StageSyntax::Variable* StageSyntax::Resolve(std::string_view name, int at) const {
  const Variable* found = nullptr;  // the last declared in scope is the innermost
  for (const Variable& variable : variables) {
    if (variable.instance.empty() && variable.name == name && variable.visible <= at &&
        at <= variable.end) {
      found = &variable;
    }
  }
  return found;
}

const StageSyntax::Variable* StageSyntax::VariableOf(const Node& node) const {
  if (node.kind == NodeKind::kIdentifier) return Resolve(Op(node), node.op);
  if (node.kind != NodeKind::kMember) return nullptr;
  const Node& base = nodes[node.children[0]];
  if (base.kind != NodeKind::kIdentifier || Resolve(Op(base), base.op) != nullptr) return nullptr;
  for (const Variable& variable : variables) {
    if (variable.instance == Op(base) && variable.name == Op(node) && variable.visible <= node.op &&
        node.op <= variable.end) {
      return &variable;
    }
  }
  return nullptr;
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

Result<StageSyntax> ParseStage(std::string_view file, std::string_view text) {
  StageSyntax syntax;
  syntax.file = file;
  syntax.text = text;
  auto tokens = Tokenize(file, text);
  if (!tokens) return std::unexpected(tokens.error());
  syntax.tokens = std::move(*tokens);
  if (auto parsed = Parser(syntax).Parse(); !parsed) return std::unexpected(parsed.error());
  return syntax;
}

}  // namespace shadecheck
