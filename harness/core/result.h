// Errors are values: every fallible stage returns Result<T>.
#pragma once

#include <expected>
#include <string>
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

}  // namespace shadecheck
