// `#line` directives blanked out, so that compile errors name the file and line the text is at.
#pragma once

#include <string>
#include <string_view>

namespace shadecheck {

/// `source` with every `#line` directive (comments before the `#` and line continuations
/// included) replaced by blanks, each newline kept: glslang then reports the physical line of
/// the file it was given, which a submission cannot move onto the lecture's file or another line.
/// The one observable change to a program is that `__LINE__` counts physical lines.
std::string WithoutLineDirectives(std::string_view source);

}  // namespace shadecheck
