#include "harness/csv/csv_writer.h"

namespace shadecheck::csv {
namespace {

// Characters that end a field or a record, or open a quoted field, wherever they appear.
constexpr std::string_view kSpecial = ",\"\r\n";
// Characters that a reader trimming fields drops at either end.
constexpr std::string_view kBlank = " \t";

bool NeedsQuotes(std::string_view text) {
  if (text.find_first_of(kSpecial) != std::string_view::npos) return true;
  return !text.empty() && (kBlank.find(text.front()) != std::string_view::npos ||
                           kBlank.find(text.back()) != std::string_view::npos);
}

}  // namespace

std::string Field(std::string_view text) {
  if (!NeedsQuotes(text)) return std::string(text);
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string Record(std::span<const std::string> fields) {
  std::string record;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) record += ',';
    record += Field(fields[i]);
  }
  record += kRecordEnd;
  return record;
}

}  // namespace shadecheck::csv
