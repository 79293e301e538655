// Base64 (RFC 4648, section 4: the standard alphabet, `=` padding) for report.html's data: URIs.
#pragma once

#include <string>
#include <string_view>

namespace shadecheck {

/// `bytes` in Base64: four characters per three bytes, the last group padded with `=`.
std::string Base64(std::string_view bytes);

}  // namespace shadecheck
