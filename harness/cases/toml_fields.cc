#include "harness/cases/toml_fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>
#include <tuple>

namespace shadecheck {
namespace {

// Integral doubles below this print as plain integers; beyond it "%g" notation reads better.
constexpr double kLargestPlainInteger = 1e15;

std::string ToChars(double x, std::chars_format format, int digits) {
  char buffer[64];
  const std::to_chars_result r = digits > 0
                                     ? std::to_chars(buffer, std::end(buffer), x, format, digits)
                                     : std::to_chars(buffer, std::end(buffer), x);
  return std::string(buffer, r.ptr);
}

}  // namespace

Result<toml::table> ParseTomlFile(const std::filesystem::path& file) {
  const std::string path = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) return Fail(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Fail(path + ": cannot read file");
  try {
    return toml::parse(text.str(), std::string_view(path));
  } catch (const toml::parse_error& e) {
    return Fail(At(PosIn(path, e.source()), e.description()));
  }
}

SourcePos PosIn(const std::string& path, const toml::source_region& region) {
  return SourcePos{path, static_cast<int>(region.begin.line),
                   static_cast<int>(region.begin.column)};
}

std::string_view Describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::vector<const toml::key*> KeysInFileOrder(const toml::table& table) {
  std::vector<const toml::key*> keys;
  for (const auto& [key, node] : table) keys.push_back(&key);
  std::stable_sort(keys.begin(), keys.end(), [](const toml::key* a, const toml::key* b) {
    return std::tie(a->source().begin.line, a->source().begin.column) <
           std::tie(b->source().begin.line, b->source().begin.column);
  });
  return keys;
}

Result<void> CheckKeys(const std::string& path, const toml::table& table,
                       std::span<const std::string_view> allowed, std::string_view context) {
  for (const toml::key* key : KeysInFileOrder(table)) {
    if (std::find(allowed.begin(), allowed.end(), key->str()) != allowed.end()) continue;
    std::string message = "unknown key '" + std::string(key->str()) + "'";
    if (!context.empty()) message += " in " + std::string(context);
    return Fail(At(PosIn(path, key->source()), message));
  }
  return {};
}

Result<const toml::table*> OptionalTable(const std::string& path, const toml::table& root,
                                         std::string_view key) {
  const toml::node* node = root.get(key);
  if (node == nullptr) return nullptr;
  if (const toml::table* table = node->as_table()) return table;
  return Fail(At(PosIn(path, node->source()),
                 std::string(key) + " must be a table, not " + std::string(Describe(*node))));
}

std::string FormatNumber(double x) {
  if (x == 0.0) return "0";
  return ToChars(x, std::chars_format::general, 0);
}

std::string FormatNumber(double x, int digits) {
  if (x == 0.0) return "0";
  if (std::isfinite(x) && x == std::trunc(x) && std::abs(x) < kLargestPlainInteger) {
    return ToChars(x, std::chars_format::fixed, 0);
  }
  return ToChars(x, std::chars_format::general, digits);
}

std::string QuoteOptions(std::span<const std::string_view> options) {
  std::string out;
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (i > 0) out += i + 1 == options.size() ? " or " : ", ";
    out += "\"" + std::string(options[i]) + "\"";
  }
  return out;
}

}  // namespace shadecheck
