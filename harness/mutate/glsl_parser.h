// The GLSL the mutation operators walk: a small tokenizer and expression parser over one stage's
// source, giving its tokens and the expression trees of its function bodies.
//
// Comments and preprocessor lines vanish; global declarations (uniforms, inputs, blocks,
// initialisers) and the types and names of local declarations are stepped over, the initialisers
// of local declarations parsed. The variables they declare are listed with their types and
// scopes, and the expression statements of function bodies with their extents.
#pragma once

#include <string_view>
#include <vector>

#include "core/result.h"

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

  /// A declared variable: a global (a block's member too), a function parameter or a local.
  struct Variable {
    std::string_view type;      // the type's name as written: "vec3", "VS_OUT"
    std::string_view name;      // for a block's member, the member's
    std::string_view instance;  // the block's instance name ("fs_in" of fs_in.N), or ""
    std::string_view storage;   // "uniform", "in", "out", "inout", "const"...; "" for none
    bool array = false;         // declared with a size: `float w[3]`
    int visible = 0;            // first token in its scope (after its initialiser)
    int end = 0;                // last token in its scope (its block's '}'; globals: the kEnd)
  };

  /// An expression statement of a function body: `x = y;`, `f(x);`, `i++;`.
  struct Statement {
    int root = 0;        // its expression node
    int first = 0;       // its first token
    int last = 0;        // its ';'
    bool alone = false;  // the whole body of an if, else, while, do or for (no block around it)
  };

  std::string_view file;
  std::string_view text;
  std::vector<Token> tokens;        // the whole source's, ending with a kEnd token
  std::vector<Node> nodes;          // every expression node of every function body, in parse order
  std::vector<Variable> variables;  // in declaration order
  std::vector<Statement> statements;  // in source order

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
  /// The variable `name` (no block instance) means at token `at`: the innermost one in scope
  /// there, or null (a built-in such as gl_Position, a function's name, undeclared).
  const Variable* Resolve(std::string_view name, int at) const;
  /// The variable a read of `node` is: an identifier that Resolve()s, or a member `instance.name`
  /// of a block; null for any other node.
  const Variable* VariableOf(const Node& node) const;
};

/// Binding strength, higher binds tighter (GLSL 4.60 §5.1).
inline constexpr int kComma = 1;
inline constexpr int kAssignment = 2;
inline constexpr int kConditional = 3;
inline constexpr int kAdditiveLevel = 13;        // + -
inline constexpr int kMultiplicativeLevel = 14;  // * / %
inline constexpr int kUnaryLevel = 15;
inline constexpr int kPostfixLevel = 16;
inline constexpr int kPrimaryLevel = 17;

/// How tightly `node` binds, on the scale above: what Node::required is compared with.
int Level(const StageSyntax::Node& node, const StageSyntax& syntax);

/// Tokenizes `text` and parses the expressions of its function bodies; `file` names it in
/// errors, which read `file:line:col: what` (the source cannot be tokenised, an expression cannot
/// be parsed, brackets are unbalanced). The result points into `file` and `text`.
Result<StageSyntax> ParseStage(std::string_view file, std::string_view text);

}  // namespace shadecheck
