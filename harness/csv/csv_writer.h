// CSV as RFC 4180 writes it: fields joined by commas, records ended by CRLF, a field quoted when a
// reader could otherwise misread it.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace shadecheck::csv {

/// What ends every record, header included (RFC 4180, section 2.1).
inline constexpr std::string_view kRecordEnd = "\r\n";

/// `text` as one field: unchanged, or in double quotes with each `"` doubled when it holds a
/// comma, a quote, CR or LF, or starts or ends with a space or tab (which readers that trim
/// fields would lose).
std::string Field(std::string_view text);

/// `fields`, each through Field, joined by commas and ended by kRecordEnd.
std::string Record(std::span<const std::string> fields);

}  // namespace shadecheck::csv
