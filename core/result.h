// Errors are values: every fallible stage returns Result<T>.
#pragma once

#include <expected>
#include <string>
#include <string_view>
#include <utility>

namespace shadecheck {

/// A failure with a message that already reads `path:line:col: what is wrong`.
struct Error {
  std::string message;
};

template <typename T>
using Result = std::expected<T, Error>;

/// Shorthand for returning a failure: `return Fail("x.toml:3:1: unknown key 'foo'");`.
inline std::unexpected<Error> Fail(std::string message) {
  return std::unexpected<Error>(Error{std::move(message)});
}

/// Where something was written, for `path:line:col:` messages.
struct SourcePos {
  std::string path;
  int line = 0;
  int column = 0;
};

/// `path:line:col: message` (`path: message` when the line is unknown, 0).
std::string At(const SourcePos& where, std::string_view message);

}  // namespace shadecheck

/// Returns the error of a `Result<void>` expression from the enclosing function.
#define SHADECHECK_RETURN_IF_ERROR(expr)                     \
  if (auto shadecheck_status_ = (expr); !shadecheck_status_) \
  return std::unexpected(std::move(shadecheck_status_.error()))
