// Text for XML and HTML reports: valid UTF-8, characters XML 1.0 allows, markup escaped.
#pragma once

#include <string>
#include <string_view>

namespace shadecheck {

/// `text` with every invalid UTF-8 sequence, and every character XML 1.0 forbids (controls other
/// than tab, LF and CR; U+FFFE, U+FFFF), replaced by U+FFFD.
std::string XmlSafeText(std::string_view text);

/// XmlSafeText with `&`, `<`, `>`, `"` and `'` written as entities: fit for element content and
/// quoted attribute values of XML and HTML alike.
std::string EscapeMarkup(std::string_view text);

/// `x` with up to `digits` significant digits for people to read ("%g"); "inf", "nan" as such.
std::string ReadableNumber(double x, int digits = 6);

}  // namespace shadecheck
