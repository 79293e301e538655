// Reading TOML documents and nodes with `path:line:col:` errors; shared by binding, expectations
// and case files. The typed readers below (numbers within bounds, integers, vectors, choices) read
// the values of a case file's Section, which a sweep may override.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <toml++/toml.h>

#include "core/result.h"
#include "core/value.h"

namespace shadecheck {

/// Largest TOML file read (a case, binding, expectations or rubric file), in bytes: far above any
/// hand-written file, and a sweep of thousands of values fits, while toml++ makes a node of each
/// value, so a file of hundreds of MB would take GBs before any check could refuse it.
inline constexpr std::uint64_t kMaxTomlFileBytes = std::uint64_t{1} << 20;

/// Reads `file` as ReadFile does (harness/io/file_reader.h), at most kMaxTomlFileBytes, and
/// parses it; a syntax error reads `path:line:col: ` and toml++'s description.
Result<toml::table> ParseTomlFile(const std::filesystem::path& file);

/// Whether a folder's entry is a `.toml` file to read: false for other names and for folders, an
/// error naming the entry when a `.toml` name is no readable regular file (a symbolic link loop, a
/// link to nothing, a fifo), which would otherwise be left out without a word.
Result<bool> IsTomlFile(const std::filesystem::directory_entry& entry);

/// The start of `region` in the file `path`.
SourcePos PosIn(const std::string& path, const toml::source_region& region);

/// The kind of `node` with its article, for messages: "an integer", "a string", "a table".
std::string_view Describe(const toml::node& node);

/// Fails at the first key of `table` in file order that is not in `allowed`, with
/// `unknown key 'k'`, followed by ` in CONTEXT` unless `context` is empty.
Result<void> CheckKeys(const std::string& path, const toml::table& table,
                       std::span<const std::string_view> allowed, std::string_view context);

/// The table at `key` of `root`, or nullptr when absent; anything but a table is an error
/// (`path:line:col: KEY must be a table, not ...`).
Result<const toml::table*> OptionalTable(const std::string& path, const toml::table& root,
                                         std::string_view key);

/// Whose messages RequiredString gives: binding and expectations files word its three errors
/// differently, and tests and reports check each byte for byte.
enum class RequiredStringWording {
  kBinding,       // `missing key 'K'`; `K must be a string, not ...`; `K must not be empty`
  kExpectations,  // `CONTEXT has no 'K'`; `'K' must be a string, not ...`; `'K' is empty`
};

/// The non-empty string at `key` of `table` and where it is written; absent, not a string or
/// empty, it is an error worded as `wording` says (`context` names the table for kExpectations).
/// An absent key is blamed at 1:1 (kBinding) or at `table` (kExpectations).
Result<std::pair<std::string, SourcePos>> RequiredString(const std::string& path,
                                                         const toml::table& table,
                                                         std::string_view key,
                                                         RequiredStringWording wording,
                                                         std::string_view context = "");

/// The keys of `table` in the order the file writes them (toml++ iterates them sorted).
std::vector<const toml::key*> KeysInFileOrder(const toml::table& table);

/// `x` as its shortest decimal that reads back to the same double; "0" for -0.
std::string FormatNumber(double x);

/// `x` with at most `digits` significant digits ("%g"-like), integers without exponent or point.
std::string FormatNumber(double x, int digits);

/// Quotes and joins `options` for messages: `"a", "b" or "c"`.
std::string QuoteOptions(std::span<const std::string_view> options);

/// The largest magnitude of a number of a scene: every one reaches the GPU as a 32-bit float.
inline constexpr double kMaxFloatMagnitude = std::numeric_limits<float>::max();
/// The largest magnitude of a length (a position, a size, a distance, a scale): the shaders square
/// them (dot, length, the attenuation's d^2), and the square must be a finite float too.
inline constexpr double kMaxLengthMagnitude = 1e19;  // below sqrt(FLT_MAX) = 1.84e19

/// Allowed values of a number; the message names the constraint.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool nonzero = false;
  double max_magnitude = kMaxFloatMagnitude;  // kMaxLengthMagnitude for a length
};
inline constexpr Bounds kAnyNumber{};
inline constexpr Bounds kPositive{.lo = 0.0, .lo_open = true};
inline constexpr Bounds kNonNegative{.lo = 0.0};
inline constexpr Bounds kUnitInterval{.lo = 0.0, .hi = 1.0};
inline constexpr Bounds kNonZero{.nonzero = true};
inline constexpr Bounds kAnyLength{.max_magnitude = kMaxLengthMagnitude};
inline constexpr Bounds kPositiveLength{
    .lo = 0.0, .lo_open = true, .max_magnitude = kMaxLengthMagnitude};
inline constexpr Bounds kNonZeroLength{.nonzero = true, .max_magnitude = kMaxLengthMagnitude};

/// One value of a case file, or the swept value that replaces it.
struct Field {
  const toml::node* node = nullptr;
  SourcePos pos;     // where to blame the value
  std::string name;  // dotted key for messages: "quad.size"
};

/// Swept values by dotted key ("material.shininess"), for one expanded case.
using Overrides = std::map<std::string, Field, std::less<>>;

/// One table of a case file (possibly absent), seen through the sweep's overrides.
class Section {
 public:
  Section(std::string name, const toml::table* table, SourcePos pos, const Overrides* overrides)
      : name_(std::move(name)), table_(table), pos_(std::move(pos)), overrides_(overrides) {}

  /// The dotted key of `key` in this section.
  std::string Dotted(std::string_view key) const {
    return name_.empty() ? std::string(key) : name_ + "." + std::string(key);
  }

  /// The value of `key`: the sweep's if it sweeps it, else the file's, else none.
  std::optional<Field> Get(std::string_view key) const {
    std::string dotted = Dotted(key);
    if (overrides_ != nullptr) {
      if (auto it = overrides_->find(dotted); it != overrides_->end()) return it->second;
    }
    if (table_ != nullptr) {
      if (const toml::node* node = table_->get(key)) {
        return Field{node, PosIn(pos_.path, node->source()), std::move(dotted)};
      }
    }
    return std::nullopt;
  }

  /// Where the first present of `keys` is written, else the section itself.
  SourcePos PosOf(std::initializer_list<std::string_view> keys) const {
    for (std::string_view key : keys) {
      if (std::optional<Field> field = Get(key)) return field->pos;
    }
    return pos_;
  }

  const SourcePos& pos() const { return pos_; }

 private:
  std::string name_;
  const toml::table* table_;
  SourcePos pos_;
  const Overrides* overrides_;
};

/// One allowed name of a choice and the value it stands for.
template <typename E>
struct Choice {
  std::string_view name;
  E value;
};

/// The name `value` has among `choices`, or `fallback` if none has it.
template <typename E, std::size_t M>
constexpr std::string_view ChoiceName(const Choice<E> (&choices)[M], E value,
                                      std::string_view fallback = "?") {
  for (const Choice<E>& choice : choices) {
    if (choice.value == value) return choice.name;
  }
  return fallback;
}

/// The value named `name` among `choices`, or nullopt.
template <typename E, std::size_t M>
constexpr std::optional<E> ChoiceValue(const Choice<E> (&choices)[M], std::string_view name) {
  for (const Choice<E>& choice : choices) {
    if (choice.name == name) return choice.value;
  }
  return std::nullopt;
}

/// The element `i` of `field`, an array.
Field Element(const Field& field, std::size_t i);

/// `f` as a number: an integer, or a finite float.
Result<double> ToNumber(const Field& f);

/// `f` as an integer.
Result<std::int64_t> ToInteger(const Field& f);

/// `f` as a string.
Result<std::string> ToString(const Field& f);

/// `f` as a boolean.
Result<bool> ToBool(const Field& f);

/// Fails unless `x`, the value of `f`, is within `b`.
Result<void> CheckBounds(const Field& f, double x, const Bounds& b);

/// `f` as a float of any finite value.
Result<double> ToFloat(const Field& f);

/// `f` as a uniform's value: an integer is an int, another number a float, an array of 2, 3, 4,
/// 9 or 16 numbers a vector or a matrix (or 3 or 4 columns of as many numbers).
Result<Value> ToUniformValue(const Field& f);

/// `f` as an array of exactly `n` elements; `of` names them in messages ("numbers").
Result<const toml::array*> ToArray(const Field& f, std::size_t n, std::string_view of);

/// `f` as an array of N numbers, each within `bounds`.
template <int N>
Result<glm::vec<N, double>> ToVector(const Field& f, const Bounds& bounds) {
  auto a = ToArray(f, N, "numbers");
  if (!a) return std::unexpected(a.error());
  glm::vec<N, double> out(0.0);
  for (int i = 0; i < N; ++i) {
    const Field element = Element(f, static_cast<std::size_t>(i));
    auto x = ToNumber(element);
    if (!x) return std::unexpected(x.error());
    SHADECHECK_RETURN_IF_ERROR(CheckBounds(element, *x, bounds));
    out[i] = *x;
  }
  return out;
}

/// `f` as an integer in [lo, hi].
Result<int> ToBoundedInt(const Field& f, int lo, int hi);

// The readers below leave `*out` at its default when the key is absent.

/// `key` of `s` as a number within `bounds`.
Result<void> ReadNumber(const Section& s, std::string_view key, const Bounds& bounds, double* out);

/// `key` of `s` as a boolean.
Result<void> ReadBool(const Section& s, std::string_view key, bool* out);

/// `key` of `s` as an integer in [lo, hi].
Result<void> ReadInt(const Section& s, std::string_view key, int lo, int hi, int* out);

/// `key` of `s` as N numbers, each within `bounds`.
template <int N>
Result<void> ReadVector(const Section& s, std::string_view key, const Bounds& bounds,
                        glm::vec<N, double>* out) {
  const std::optional<Field> f = s.Get(key);
  if (!f) return {};
  auto v = ToVector<N>(*f, bounds);
  if (!v) return std::unexpected(v.error());
  *out = *v;
  return {};
}

/// `key` of `s` as the value of the name it gives among `choices`.
template <typename E, std::size_t M>
Result<void> ReadChoice(const Section& s, std::string_view key, const Choice<E> (&choices)[M],
                        E* out) {
  const std::optional<Field> f = s.Get(key);
  if (!f) return {};
  auto name = ToString(*f);
  if (!name) return std::unexpected(name.error());
  std::array<std::string_view, M> names;
  for (std::size_t i = 0; i < M; ++i) {
    if (choices[i].name == *name) {
      *out = choices[i].value;
      return {};
    }
    names[i] = choices[i].name;
  }
  return Fail(At(f->pos, f->name + " must be " + QuoteOptions(names) + ", not \"" + *name + "\""));
}

}  // namespace shadecheck
