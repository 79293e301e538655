// The GLSL the mutation operators walk: a small tokenizer and expression parser over one stage's
// source, giving its tokens and the expression trees of its function bodies.
//
// Comments and preprocessor lines vanish; global declarations (uniforms, inputs, blocks,
// initialisers) and the types and names of local declarations are stepped over, the initialisers
// of local declarations parsed.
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

/// Binding strength, higher binds tighter (GLSL 4.60 §5.1).
inline constexpr int kComma = 1;
inline constexpr int kAssignment = 2;
inline constexpr int kConditional = 3;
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
