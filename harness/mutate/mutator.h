// Mutant generation on GLSL source text: the expressions inside function bodies, as
// glsl_parser.h parses them, each operator rewriting one site at a time.
//
// Only function bodies are mutated: comments, preprocessor lines, global declarations (uniforms,
// inputs, blocks, initialisers) and the types and names of local declarations stay as written.
// Mutants come in a fixed order (stage, then position in the source, then operator), with no
// randomness: the same sources always give the same mutants.
//
// Two selections of operators: the mutation check's (CheckOperatorNames()), whose score says how
// well a shader's cases catch wrong shaders, and all of them (MutationOperators()), which add the
// one-edit mistakes students make (a variable, a constant or an exponent changed, a statement
// dropped...), which the check does not run.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace shadecheck {

/// The pipeline stage a mutant changes.
enum class Stage { kVertex, kFragment };

/// "vertex", "fragment".
constexpr std::string_view StageName(Stage stage) {
  return stage == Stage::kVertex ? "vertex" : "fragment";
}

/// One mutated version of one stage of a shader.
struct Mutant {
  Stage stage = Stage::kFragment;
  std::string file;         // the stage's file, as the binding names it ("directional.frag")
  int line = 0;             // 1-based, of the mutated site in the original source
  int column = 0;           // 1-based
  std::string op;           // the operator's name ("remove-clamp")
  std::string description;  // "line 27: max(0.0, dot(N, L)) → dot(N, L)", one line
  std::string text;         // the whole mutated source of the stage
};

/// Nudge of a float literal: x → x + max(kNudgeRelative·|x|, kNudgeAbsolute). Both are far above
/// the comparison tolerance (2^-13), so a surviving nudge means the cases do not pin the constant.
inline constexpr double kNudgeRelative = 0.05;  // 5 % of the constant's magnitude
inline constexpr double kNudgeAbsolute = 0.05;  // at least this much, so 0.0 and 0.001 move too

/// The parsed expressions of one stage's function bodies; defined in glsl_parser.h.
class StageSyntax;

/// One rewrite of the original source: replace [offset, offset + length) by `replacement`.
struct Edit {
  int offset = 0;  // byte offset of the replaced text
  int length = 0;  // bytes replaced
  std::string replacement;
  int site = 0;        // byte offset the mutant is reported at (its line:col)
  std::string before;  // the expression (or statement) as written, whitespace collapsed
  std::string after;   // the same mutated, whitespace collapsed; "(removed)" for a dropped one
};

/// A mutation operator; name() is also how it is selected (as SPIRV-Tools names its passes).
class MutationOperator {
 public:
  virtual ~MutationOperator() = default;
  /// The operator's flag: "swap-operator".
  virtual std::string_view name() const = 0;
  /// One line: what it rewrites.
  virtual std::string_view summary() const = 0;
  /// Appends one edit per site in `syntax`, in source order.
  virtual void Generate(const StageSyntax& syntax, std::vector<Edit>& edits) const = 0;
  /// Whether it rewrites a stage of this kind (most operators rewrite any).
  virtual bool AppliesTo(Stage) const { return true; }
};

/// Every operator, in the order their mutants are listed at one site: the mutation check's,
/// then those of students' mistakes, which are not the check's.
const std::vector<std::unique_ptr<MutationOperator>>& MutationOperators();

/// The names of MutationOperators(), in order.
std::vector<std::string_view> OperatorNames();

/// The names of the mutation check's operators, in MutationOperators()' order: the selection to
/// pass MutateStage or ShaderMutants for the check's mutants.
std::span<const std::string> CheckOperatorNames();

/// Every mutant of one stage's `text` (`file` is used in mutants and messages) by the operators
/// named in `operators` (empty: all of MutationOperators(); CheckOperatorNames(): the check's),
/// ordered by position, then operator. A mutated text equal to the original or to an earlier
/// mutant's is left out, so at one site the operator listed first keeps it. Fails with
/// `file:line:col: what` when the source cannot be tokenised or an expression cannot be parsed,
/// or naming an unknown operator.
Result<std::vector<Mutant>> MutateStage(Stage stage, std::string_view file, std::string_view text,
                                        std::span<const std::string> operators = {});

}  // namespace shadecheck
