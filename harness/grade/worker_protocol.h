// The messages between `shadecheck grade` and its worker processes: each is a 4-byte
// little-endian length and that many bytes of CBOR (nlohmann/json), images as binary floats.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "harness/results/case_result.h"

namespace shadecheck {

/// The file descriptor a worker writes its messages to (stdout stays free for stray output).
inline constexpr int kWorkerMessageFd = 3;

/// The largest message a reader accepts: a case's two images and error map at 1024 x 1024.
inline constexpr std::size_t kMaxMessageBytes = std::size_t{64} << 20;

/// Writes `message` to the file descriptor `fd`, retrying short writes.
Result<void> WriteMessage(int fd, const nlohmann::json& message);

/// Splits a byte stream into messages.
class MessageReader {
 public:
  /// Adds bytes read from the stream.
  void Append(const char* data, std::size_t size);
  /// The next complete message, nullopt until one is complete; an error for a malformed one.
  Result<std::optional<nlohmann::json>> Next();

 private:
  std::string buffer_;
};

/// The worker's first message: the versions of the parts under test.
nlohmann::json HelloMessage(const Environment& environment);
/// A finished case.
nlohmann::json ResultMessage(const CaseResult& result);
/// A failing case judged, before its feedback: the result the grader keeps if the feedback does
/// not finish (ParseResult reads it; IsJudged tells it from a finished case).
nlohmann::json JudgedMessage(const CaseResult& result);
/// Whether `message` is a JudgedMessage.
bool IsJudged(const nlohmann::json& message);

/// The environment of a HelloMessage.
Result<Environment> ParseHello(const nlohmann::json& message);
/// The case of a ResultMessage.
Result<CaseResult> ParseResult(const nlohmann::json& message);

}  // namespace shadecheck
