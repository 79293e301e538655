#include "harness/grade/worker_protocol.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace shadecheck {
namespace {

using nlohmann::json;

constexpr std::size_t kHeaderBytes = 4;  // the little-endian message length

json Floats(const std::vector<float>& values) {
  std::vector<std::uint8_t> bytes(values.size() * sizeof(float));
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return json::binary(std::move(bytes));
}

std::vector<float> FloatsOf(const json& value) {
  const auto& bytes = value.get_binary();
  std::vector<float> out(bytes.size() / sizeof(float));
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  return out;
}

json ComparisonJson(const CompareResult& c) {
  return json{
      {"passed", c.passed},
      {"compared", c.compared},
      {"excluded", c.excluded},
      {"over_tolerance", c.over_tolerance},
      {"non_finite", c.non_finite},
      {"fraction_over", c.fraction_over},
      {"max_abs_error", c.max_abs_error},
      {"max", {c.max_x, c.max_y, c.max_channel}},
      {"rmse", c.rmse},
      {"abs_tolerance", c.abs_tolerance},
      {"error_map", Floats(c.error_map)},
      {"used_bands", c.used_bands},
      {"ambiguous", c.ambiguous},
      {"undefined", c.undefined},
      {"bands", {c.band_median, c.band_p99, c.band_median_ulps, c.band_p99_ulps}},
      {"worst",
       {c.worst.x, c.worst.y, c.worst.channel, c.worst.expected, c.worst.lo, c.worst.hi,
        c.worst.actual, c.worst.margin}},
  };
}

CompareResult ComparisonOf(const json& j) {
  CompareResult c;
  c.passed = j.at("passed");
  c.compared = j.at("compared");
  c.excluded = j.at("excluded");
  c.over_tolerance = j.at("over_tolerance");
  c.non_finite = j.at("non_finite");
  c.fraction_over = j.at("fraction_over");
  c.max_abs_error = j.at("max_abs_error");
  c.max_x = j.at("max").at(0);
  c.max_y = j.at("max").at(1);
  c.max_channel = j.at("max").at(2);
  c.rmse = j.at("rmse");
  c.abs_tolerance = j.at("abs_tolerance");
  c.error_map = FloatsOf(j.at("error_map"));
  c.used_bands = j.at("used_bands");
  c.ambiguous = j.at("ambiguous");
  c.undefined = j.at("undefined");
  const json& bands = j.at("bands");
  c.band_median = bands.at(0);
  c.band_p99 = bands.at(1);
  c.band_median_ulps = bands.at(2);
  c.band_p99_ulps = bands.at(3);
  const json& w = j.at("worst");
  c.worst = WorstPixel{w.at(0), w.at(1), w.at(2), w.at(3), w.at(4), w.at(5), w.at(6), w.at(7)};
  return c;
}

// Infinities and NaN survive CBOR as they are (JSON text would turn them into null).
}  // namespace

Result<void> WriteMessage(int fd, const json& message) {
  const std::vector<std::uint8_t> body = json::to_cbor(message);
  std::string frame(kHeaderBytes, '\0');
  for (std::size_t i = 0; i < kHeaderBytes; ++i) {
    frame[i] = static_cast<char>((body.size() >> (8 * i)) & 0xff);
  }
  frame.append(body.begin(), body.end());
  std::size_t written = 0;
  while (written < frame.size()) {
    const ssize_t n = ::write(fd, frame.data() + written, frame.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Fail("cannot write to the grader: " + std::generic_category().message(errno));
    written += static_cast<std::size_t>(n);
  }
  return {};
}

void MessageReader::Append(const char* data, std::size_t size) { buffer_.append(data, size); }

Result<std::optional<json>> MessageReader::Next() {
  if (buffer_.size() < kHeaderBytes) return std::nullopt;
  std::size_t size = 0;
  for (std::size_t i = 0; i < kHeaderBytes; ++i) {
    size |= static_cast<std::size_t>(static_cast<unsigned char>(buffer_[i])) << (8 * i);
  }
  if (size > kMaxMessageBytes) {
    return Fail("worker message of " + std::to_string(size) + " bytes is over the limit");
  }
  if (buffer_.size() < kHeaderBytes + size) return std::nullopt;
  json message = json::from_cbor(buffer_.begin() + kHeaderBytes,
                                 buffer_.begin() + static_cast<std::ptrdiff_t>(kHeaderBytes + size),
                                 true, false);
  buffer_.erase(0, kHeaderBytes + size);
  if (message.is_discarded()) return Fail("malformed worker message");
  return std::optional<json>(std::move(message));
}

json HelloMessage(const Environment& e) {
  return json{{"hello",
               {e.backend, e.frontend, e.renderer, e.gl_version, e.glslang_version,
                e.spirv_tools_version}}};
}

json ResultMessage(const CaseResult& r) {
  json result{
      {"id", r.id},
      {"shader", r.shader},
      {"path", r.path},
      {"description", r.description},
      {"effects", r.effects},
      {"status", static_cast<int>(r.status)},
      {"message", r.message},
      {"matched", r.grade.matched},
      {"corrections", r.grade.corrections},
      {"notes", r.notes},
      {"golden", r.golden},
      {"feedback", r.grade.feedback.sentence},
      {"feedback_edits", r.grade.feedback.edits},
      {"depth_ties", r.depth_ties},
      {"times",
       {r.times.compile.count(), r.times.setup.count(), r.times.render.count(),
        r.times.readback.count(), r.times.reference.count(), r.times.compare.count(),
        r.times.report.count(), r.times.feedback.count()}},
      {"size", {r.width, r.height}},
      {"expected", Floats(r.expected)},
      {"actual", Floats(r.actual)},
  };
  if (r.comparison) result["comparison"] = ComparisonJson(*r.comparison);
  return json{{"result", std::move(result)}};
}

json JudgedMessage(const CaseResult& result) {
  json message = ResultMessage(result);
  message["judged"] = true;
  return message;
}

bool IsJudged(const json& message) { return message.contains("judged"); }

Result<Environment> ParseHello(const json& message) {
  try {
    const json& h = message.at("hello");
    return Environment{h.at(0), h.at(1), h.at(2), h.at(3), h.at(4), h.at(5)};
  } catch (const json::exception& e) {
    return Fail(std::string("malformed worker hello: ") + e.what());
  }
}

Result<CaseResult> ParseResult(const json& message) {
  try {
    const json& j = message.at("result");
    CaseResult r;
    r.id = j.at("id");
    r.shader = j.at("shader");
    r.path = j.at("path");
    r.description = j.at("description");
    r.effects = j.at("effects").get<std::vector<std::string>>();
    const int status = j.at("status");
    if (status < static_cast<int>(CaseStatus::kPass) ||
        status > static_cast<int>(CaseStatus::kMissing)) {
      return Fail("worker result with unknown status " + std::to_string(status));
    }
    r.status = static_cast<CaseStatus>(status);
    r.message = j.at("message");
    r.grade.matched = j.at("matched");
    r.grade.corrections = j.at("corrections").get<std::vector<std::string>>();
    r.notes = j.at("notes").get<std::vector<std::string>>();
    r.golden = j.at("golden");
    r.grade.feedback.sentence = j.at("feedback");
    r.grade.feedback.edits = j.at("feedback_edits").get<std::vector<std::string>>();
    r.depth_ties = j.at("depth_ties");
    const json& times = j.at("times");
    const auto ns = [&](int i) { return StageTimes::Duration(times.at(i).get<std::int64_t>()); };
    r.times = {.compile = ns(0),
               .setup = ns(1),
               .render = ns(2),
               .readback = ns(3),
               .reference = ns(4),
               .compare = ns(5),
               .report = ns(6),
               .feedback = ns(7)};
    r.width = j.at("size").at(0);
    r.height = j.at("size").at(1);
    r.expected = FloatsOf(j.at("expected"));
    r.actual = FloatsOf(j.at("actual"));
    if (j.contains("comparison")) r.comparison = ComparisonOf(j.at("comparison"));
    return r;
  } catch (const json::exception& e) {
    return Fail(std::string("malformed worker result: ") + e.what());
  }
}

}  // namespace shadecheck
