// The rule that a case gives points only for output the shader controls: some pixel of its
// reference has a defined band (docs/cases.md, "Definedness"). A case none of whose pixels is
// defined accepts anything, a constant colour included; it must declare itself informational
// (`points = 0`) or be refused.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/compile/compiler.h"
#include "core/result.h"
#include "harness/cases/suite.h"
#include "harness/runner/case_reference.h"
#include "reference/image.h"

namespace shadecheck {

/// Pixels per side of the sparse grid a case's bands are first evaluated on (CaseIsDefined):
/// 64 bands for any image size, and a case with defined pixels almost always has some there.
inline constexpr int kDefinednessGridSide = 8;

/// "no pixel of this case is defined", the message's text after `path:line:col: `.
inline constexpr std::string_view kNoDefinedPixel = "no pixel of this case is defined";

/// Whether pixel `i` of `image` (with bands) is defined: kCovered, its band not undefined, and
/// bounded on both sides in at least one colour channel (R, G or B): a band that bounds alpha
/// alone, or a colour only from one side (`min(x, 1)` of anything), accepts a constant colour.
bool IsDefinedPixel(const reference::ReferenceImage& image, std::size_t i);

/// Whether some pixel of `image` whose x and y are multiples of `grid` (>= 1) is defined.
bool HasDefinedPixel(const reference::ReferenceImage& image, int grid = 1);

/// Whether `case_reference` (of `spec`) has a defined pixel: bands on a kDefinednessGridSide grid
/// first, every pixel only if none of those is. No GPU: the reference alone.
Result<bool> CaseIsDefined(const CaseReference& case_reference, const CaseSpec& spec);

/// Checks `cases` of `suite` on `threads` threads (>= 1), the reference alone, each shader
/// compiled once from its binding's own files (the lecture's, whatever folder the run takes its
/// shaders from: whether a case has a defined pixel is the case's property): fails with the first
/// case in order that is not informational and has no defined pixel, `path:line:col: no pixel of
/// this case is defined` at the [uniforms] value without which it would have one (else line 1). A
/// case whose shader does not compile or whose reference cannot be built passes here: running it
/// reports that.
Result<void> CheckCasesDefined(const Suite& suite, const Compiler& compiler,
                               const std::vector<CaseSpec>& cases, int threads);

/// The binding's own shader of each shader `cases` use, compiled from its binding's own files
/// (whatever folder the run takes its shaders from), by shader name: what the load-time checks
/// read. A shader whose files cannot be read or do not compile has that error.
using OwnPrograms = std::map<std::string, Result<CompiledProgram>, std::less<>>;
OwnPrograms CompileOwnPrograms(const Suite& suite, const Compiler& compiler,
                               const std::vector<CaseSpec>& cases);

/// CheckCasesDefined with the own shaders compiled already (CompileOwnPrograms).
Result<void> CheckCasesDefined(const Suite& suite, const OwnPrograms& programs,
                               const std::vector<CaseSpec>& cases, int threads);

}  // namespace shadecheck
