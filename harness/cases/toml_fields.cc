#include "harness/cases/toml_fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>
#include <tuple>

#include "core/file_kind.h"
#include "harness/io/file_reader.h"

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

// toml++ makes one nested table per part of a dotted key (`a.b.c = 1`, `[a.b.c]`) recursively,
// and overflows its stack on a few thousand parts; its nested arrays and inline tables are limited
// already (TOML_MAX_NESTED_VALUES). No shadecheck file needs more than a handful.
constexpr int kMaxKeyParts = 64;

constexpr FileKind kTomlFile{"the TOML file", kMaxTomlFileBytes};

bool IsBareKeyChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '+';
}

// Where in `text` a dotted key has more than kMaxKeyParts parts, found by a scan of the tokens
// outside strings and comments: a run of bare words and strings joined by dots. Values read the
// same way (a float is two parts), which stays far from the limit.
std::optional<SourcePos> TooDeepKey(const std::string& path, std::string_view text) {
  int line = 1;
  std::size_t line_start = 0;
  int parts = 0;           // parts of the dotted run so far
  bool after_dot = false;  // the run's last token is a dot
  const auto part = [&](std::size_t at) -> std::optional<SourcePos> {
    parts = after_dot ? parts + 1 : 1;
    after_dot = false;
    if (parts <= kMaxKeyParts) return std::nullopt;
    return SourcePos{path, line, static_cast<int>(at - line_start) + 1};
  };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      parts = 0;
      after_dot = false;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#') {
      i = std::min(text.find('\n', i), text.size());
    } else if (c == '"' || c == '\'') {
      if (auto deep = part(i)) return deep;
      const std::string_view triple = c == '"' ? R"(""")" : "'''";
      const bool multi_line = text.substr(i, 3) == triple;
      std::size_t j = i + (multi_line ? 3 : 1);
      while (j < text.size()) {
        if (c == '"' && text[j] == '\\') {
          j += 2;
        } else if (multi_line ? text.substr(j, 3) == triple : text[j] == c) {
          j += multi_line ? 3 : 1;
          break;
        } else if (text[j] == '\n' && !multi_line) {
          break;  // an unterminated string: the parser says so
        } else {
          if (text[j] == '\n') {
            ++line;
            line_start = j + 1;
          }
          ++j;
        }
      }
      i = std::min(j, text.size());
    } else if (IsBareKeyChar(c)) {
      if (auto deep = part(i)) return deep;
      while (i < text.size() && IsBareKeyChar(text[i])) ++i;
    } else if (c == '.' && parts > 0 && !after_dot) {
      after_dot = true;
      ++i;
    } else {
      parts = 0;
      after_dot = false;
      ++i;
    }
  }
  return std::nullopt;
}

}  // namespace

Result<toml::table> ParseTomlFile(const std::filesystem::path& file) {
  const std::string path = file.string();
  auto text = ReadFile(file, kTomlFile);
  if (!text) return std::unexpected(text.error());
  if (const std::optional<SourcePos> deep = TooDeepKey(path, *text)) {
    return Fail(At(*deep, "a dotted key of more than " + std::to_string(kMaxKeyParts) +
                              " parts (refused before parsing: no file needs so many)"));
  }
  try {
    return toml::parse(*text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    return Fail(At(PosIn(path, e.source()), e.description()));
  }
}

Result<bool> IsTomlFile(const std::filesystem::directory_entry& entry) {
  if (entry.path().extension() != ".toml") return false;
  std::error_code error;
  const std::filesystem::file_status status = entry.status(error);  // follows links
  const std::string path = entry.path().string();
  if (error == std::errc::too_many_symbolic_link_levels) {
    return Fail(path + ": a symbolic link loop");
  }
  if (status.type() == std::filesystem::file_type::not_found) {
    return Fail(path + ": a symbolic link to nothing");
  }
  if (error) return Fail(path + ": cannot read: " + error.message());
  if (status.type() == std::filesystem::file_type::directory) return false;
  if (status.type() != std::filesystem::file_type::regular) {
    return Fail(path + ": " + std::string(kTomlFile.noun) + " is " +
                std::string(DescribeFileType(status.type())) + ", not a regular file");
  }
  return true;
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

Result<std::pair<std::string, SourcePos>> RequiredString(const std::string& path,
                                                         const toml::table& table,
                                                         std::string_view key,
                                                         RequiredStringWording wording,
                                                         std::string_view context) {
  const bool binding = wording == RequiredStringWording::kBinding;
  const toml::node* node = table.get(key);
  if (node == nullptr) {
    if (binding) {
      return Fail(At(SourcePos{path, 1, 1}, "missing key '" + std::string(key) + "'"));
    }
    return Fail(At(PosIn(path, table.source()),
                   std::string(context) + " has no '" + std::string(key) + "'"));
  }
  const SourcePos pos = PosIn(path, node->source());
  const std::string name = binding ? std::string(key) : "'" + std::string(key) + "'";
  const auto* s = node->as_string();
  if (s == nullptr) {
    return Fail(At(pos, name + " must be a string, not " + std::string(Describe(*node))));
  }
  if (s->get().empty()) return Fail(At(pos, name + (binding ? " must not be empty" : " is empty")));
  return std::pair{s->get(), pos};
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

Field Element(const Field& field, std::size_t i) {
  const toml::node& node = (*field.node->as_array())[i];
  SourcePos pos = node.source().begin.line > 0 ? PosIn(field.pos.path, node.source()) : field.pos;
  return Field{&node, std::move(pos), field.name + "[" + std::to_string(i) + "]"};
}

Result<double> ToNumber(const Field& f) {
  if (const auto* i = f.node->as_integer()) return static_cast<double>(i->get());
  const auto* x = f.node->as_floating_point();
  if (x == nullptr) {
    return Fail(At(f.pos, f.name + " must be a number, not " + std::string(Describe(*f.node))));
  }
  if (!std::isfinite(x->get())) {
    return Fail(At(f.pos, f.name + " must be finite, got " + FormatNumber(x->get())));
  }
  return x->get();
}

Result<std::int64_t> ToInteger(const Field& f) {
  const auto* i = f.node->as_integer();
  if (i == nullptr) {
    return Fail(At(f.pos, f.name + " must be an integer, not " + std::string(Describe(*f.node))));
  }
  return i->get();
}

Result<std::string> ToString(const Field& f) {
  const auto* s = f.node->as_string();
  if (s == nullptr) {
    return Fail(At(f.pos, f.name + " must be a string, not " + std::string(Describe(*f.node))));
  }
  return s->get();
}

Result<bool> ToBool(const Field& f) {
  const auto* b = f.node->as_boolean();
  if (b == nullptr) {
    return Fail(At(f.pos, f.name + " must be a boolean, not " + std::string(Describe(*f.node))));
  }
  return b->get();
}

Result<void> CheckBounds(const Field& f, double x, const Bounds& b) {
  if (!(std::abs(x) <= b.max_magnitude)) {
    const std::string rule =
        b.max_magnitude == kMaxLengthMagnitude
            ? " must be at most " + FormatNumber(b.max_magnitude, 6) +
                  " in magnitude (a length, whose square must be a finite 32-bit float)"
            : " must be a finite 32-bit float (at most " + FormatNumber(b.max_magnitude, 6) +
                  " in magnitude)";
    return Fail(At(f.pos, f.name + rule + ", got " + FormatNumber(x, 6)));
  }
  if (b.nonzero && x == 0.0) return Fail(At(f.pos, f.name + " must not be zero"));
  const bool below = b.lo_open ? !(x > b.lo) : !(x >= b.lo);
  const bool above = b.hi_open ? !(x < b.hi) : !(x <= b.hi);
  if (!below && !above) return {};
  std::string rule;
  if (std::isinf(b.hi) && b.lo == 0.0) {
    rule = b.lo_open ? "must be positive" : "must not be negative";
  } else {
    rule = std::string("must be in ") + (b.lo_open ? "(" : "[") + FormatNumber(b.lo) + ", " +
           FormatNumber(b.hi) + (b.hi_open ? ")" : "]");
  }
  return Fail(At(f.pos, f.name + " " + rule + ", got " + FormatNumber(x)));
}

Result<const toml::array*> ToArray(const Field& f, std::size_t n, std::string_view of) {
  const std::string what =
      f.name + " must be an array of " + std::to_string(n) + " " + std::string(of);
  const toml::array* a = f.node->as_array();
  if (a == nullptr) return Fail(At(f.pos, what + ", not " + std::string(Describe(*f.node))));
  if (a->size() != n) return Fail(At(f.pos, what + ", got " + std::to_string(a->size())));
  return a;
}

Result<void> ReadNumber(const Section& s, std::string_view key, const Bounds& bounds, double* out) {
  const std::optional<Field> f = s.Get(key);
  if (!f) return {};
  auto x = ToNumber(*f);
  if (!x) return std::unexpected(x.error());
  SHADECHECK_RETURN_IF_ERROR(CheckBounds(*f, *x, bounds));
  *out = *x;
  return {};
}

Result<void> ReadBool(const Section& s, std::string_view key, bool* out) {
  const std::optional<Field> f = s.Get(key);
  if (!f) return {};
  auto b = ToBool(*f);
  if (!b) return std::unexpected(b.error());
  *out = *b;
  return {};
}

Result<int> ToBoundedInt(const Field& f, int lo, int hi) {
  auto i = ToInteger(f);
  if (!i) return std::unexpected(i.error());
  if (*i < lo || *i > hi) {
    return Fail(At(f.pos, f.name + " must be in [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "], got " + std::to_string(*i)));
  }
  return static_cast<int>(*i);
}

Result<void> ReadInt(const Section& s, std::string_view key, int lo, int hi, int* out) {
  const std::optional<Field> f = s.Get(key);
  if (!f) return {};
  auto i = ToBoundedInt(*f, lo, hi);
  if (!i) return std::unexpected(i.error());
  *out = *i;
  return {};
}

Result<double> ToFloat(const Field& f) {
  auto x = ToNumber(f);
  if (!x) return x;
  SHADECHECK_RETURN_IF_ERROR(CheckBounds(f, *x, kAnyNumber));
  return x;
}

Result<Value> ToUniformValue(const Field& f) {
  if (const auto* i = f.node->as_integer()) {
    if (i->get() < std::numeric_limits<std::int32_t>::min() ||
        i->get() > std::numeric_limits<std::int32_t>::max()) {
      return Fail(At(f.pos, f.name + " must fit a 32-bit int, got " + std::to_string(i->get())));
    }
    return Value::Int(static_cast<int>(i->get()));
  }
  if (f.node->is_floating_point()) {
    auto x = ToFloat(f);
    if (!x) return std::unexpected(x.error());
    return Value::Float(*x);
  }
  const toml::array* a = f.node->as_array();
  if (a == nullptr) {
    return Fail(At(f.pos, f.name + " must be a number or an array of numbers, not " +
                              std::string(Describe(*f.node))));
  }
  Value out;
  if (!a->empty() && (*a)[0].is_array()) {
    const std::size_t n = a->size();
    const std::string shape =
        f.name + " must have 3 columns of 3 numbers (mat3) or 4 columns of 4 numbers (mat4)";
    if (n != 3 && n != 4) return Fail(At(f.pos, shape));
    out.type = n == 3 ? ValueType::kMat3 : ValueType::kMat4;
    for (std::size_t c = 0; c < n; ++c) {
      const Field column = Element(f, c);
      const toml::array* col = column.node->as_array();
      if (col == nullptr || col->size() != n) return Fail(At(column.pos, shape));
      for (std::size_t r = 0; r < n; ++r) {
        auto x = ToFloat(Element(column, r));
        if (!x) return std::unexpected(x.error());
        out.v[c * n + r] = *x;
      }
    }
    return out;
  }
  switch (a->size()) {
    case 2:
      out.type = ValueType::kVec2;
      break;
    case 3:
      out.type = ValueType::kVec3;
      break;
    case 4:
      out.type = ValueType::kVec4;
      break;
    case 9:
      out.type = ValueType::kMat3;
      break;
    case 16:
      out.type = ValueType::kMat4;
      break;
    default:
      return Fail(At(f.pos, f.name +
                                " must have 2, 3, 4, 9 or 16 numbers (vec2, vec3, vec4, mat3 or "
                                "mat4), got " +
                                std::to_string(a->size())));
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    auto x = ToFloat(Element(f, i));
    if (!x) return std::unexpected(x.error());
    out.v[i] = *x;
  }
  return out;
}

}  // namespace shadecheck
