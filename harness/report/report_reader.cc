#include "harness/report/report_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kOldestReadableSchema = 1;  // version 1 lacks `submission` and `skip`, else alike

using Json = nlohmann::json;

// A field read failed; nlohmann's exceptions are turned into this at the entry points.
struct FieldError {
  std::string message;
};

const Json& Field(const Json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) {
    throw FieldError{"missing '" + std::string(key) + "'"};
  }
  return object.at(key);
}

std::string String(const Json& object, const char* key) {
  const Json& value = Field(object, key);
  if (!value.is_string()) throw FieldError{"'" + std::string(key) + "' is not a string"};
  return value.get<std::string>();
}

std::string OptionalString(const Json& object, const char* key) {
  return object.contains(key) ? String(object, key) : std::string();
}

// An integer in [lo, hi]; one beyond them (an unsigned one past int64's range) is an error.
std::int64_t Integer(const Json& value, const std::string& key, std::int64_t lo, std::int64_t hi) {
  if (!value.is_number_integer()) throw FieldError{"'" + key + "' is not an integer"};
  const bool in_range = value.is_number_unsigned()
                            ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)
                            : value.get<std::int64_t>() >= lo && value.get<std::int64_t>() <= hi;
  if (!in_range) {
    throw FieldError{"'" + key + "' is " + value.dump() + ", outside " + std::to_string(lo) +
                     " to " + std::to_string(hi)};
  }
  return value.get<std::int64_t>();
}

// A count of a report: a non-negative int64.
std::int64_t Integer(const Json& object, const char* key) {
  return Integer(Field(object, key), key, 0, std::numeric_limits<std::int64_t>::max());
}

// A non-negative integer that the report's types hold as int.
int SmallInteger(const Json& object, const char* key) {
  return static_cast<int>(Integer(Field(object, key), key, 0, std::numeric_limits<int>::max()));
}

// A number; null stands for +inf (or, for `nan_for_null`, an unknown value).
double Number(const Json& value, const std::string& key, double null_value = kInfinity) {
  if (value.is_null()) return null_value;
  if (!value.is_number()) throw FieldError{"'" + key + "' is not a number"};
  return value.get<double>();
}

int ChannelIndex(const Json& value, const std::string& key) {
  if (value.is_null()) return -1;
  if (value.is_string()) {
    for (int c = 0; c < kChannels; ++c) {
      if (value.get<std::string>() == ChannelName(c)) return c;
    }
  }
  throw FieldError{"'" + key + "' is not \"r\", \"g\", \"b\", \"a\" or null"};
}

// [x, y] or null (-1, -1).
std::pair<int, int> Pixel(const Json& value, const std::string& key) {
  if (value.is_null()) return {-1, -1};
  if (!value.is_array() || value.size() != 2) {
    throw FieldError{"'" + key + "' is not [x, y] or null"};
  }
  constexpr std::int64_t kMaxCoordinate = std::numeric_limits<int>::max();
  return {static_cast<int>(Integer(value[0], key, 0, kMaxCoordinate)),
          static_cast<int>(Integer(value[1], key, 0, kMaxCoordinate))};
}

CompareResult MetricsFromJson(const Json& m) {
  CompareResult c;
  c.compared = Integer(m, "compared");
  c.excluded = Integer(m, "excluded");
  c.over_tolerance = Integer(m, "over_tolerance");
  c.non_finite = Integer(m, "non_finite");
  c.fraction_over = Number(Field(m, "fraction_over"), "fraction_over");
  c.max_abs_error = Number(Field(m, "max_abs_error"), "max_abs_error");
  std::tie(c.max_x, c.max_y) = Pixel(Field(m, "max_pixel"), "max_pixel");
  c.max_channel = ChannelIndex(Field(m, "max_channel"), "max_channel");
  c.rmse = Number(Field(m, "rmse"), "rmse");
  c.abs_tolerance = Number(Field(m, "tolerance"), "tolerance");
  c.passed = c.over_tolerance == 0;
  c.used_bands = m.contains("ambiguous");
  if (c.used_bands) {
    c.ambiguous = Integer(m, "ambiguous");
    c.undefined = Integer(m, "undefined");
    c.band_median = Number(Field(m, "band_median"), "band_median");
    c.band_p99 = Number(Field(m, "band_p99"), "band_p99");
    c.band_median_ulps = Number(Field(m, "band_median_ulps"), "band_median_ulps");
    c.band_p99_ulps = Number(Field(m, "band_p99_ulps"), "band_p99_ulps");
    if (m.contains("worst")) {
      const Json& w = m.at("worst");
      std::tie(c.worst.x, c.worst.y) = Pixel(Field(w, "pixel"), "worst.pixel");
      c.worst.channel = ChannelIndex(Field(w, "channel"), "worst.channel");
      c.worst.expected = Number(Field(w, "expected"), "worst.expected");
      const Json& band = Field(w, "band");
      if (!band.is_array() || band.size() != 2) throw FieldError{"'worst.band' is not [lo, hi]"};
      c.worst.lo = Number(band[0], "worst.band", -kInfinity);
      c.worst.hi = Number(band[1], "worst.band");
      c.worst.actual =
          Number(Field(w, "actual"), "worst.actual", std::numeric_limits<double>::quiet_NaN());
      c.worst.margin = Number(Field(w, "margin"), "worst.margin", -kInfinity);
    }
  }
  return c;
}

// The array of strings at `key`, empty when absent.
std::vector<std::string> OptionalStrings(const Json& json, std::string_view key,
                                         const std::string& id) {
  std::vector<std::string> out;
  const auto found = json.find(key);
  if (found == json.end()) return out;
  if (!found->is_array())
    throw FieldError{"case '" + id + "': " + std::string(key) + " is not an array"};
  for (const Json& item : *found) {
    if (!item.is_string()) {
      throw FieldError{"case '" + id + "': an item of " + std::string(key) + " is not a string"};
    }
    out.push_back(item.get<std::string>());
  }
  return out;
}

ReportCase CaseFromJsonOrThrow(const Json& json) {
  if (!json.is_object()) throw FieldError{"a case is not an object"};
  ReportCase reported;
  CaseResult& r = reported.result;
  r.id = String(json, "id");
  r.submission = OptionalString(json, "submission");
  r.shader = String(json, "shader");
  r.path = String(json, "path");
  r.description = OptionalString(json, "description");
  r.effects = OptionalStrings(json, "effects", r.id);
  const std::string status = String(json, "status");
  const auto parsed = StatusFromName(status);
  if (!parsed) throw FieldError{"case '" + r.id + "': unknown status '" + status + "'"};
  r.status = *parsed;
  GradeOutcome& grade = r.grade;
  grade.matched = OptionalString(json, "matched");
  if (grade.matched == kOldAsWrittenFormula) grade.matched = kAsWrittenFormula;  // schema 2's name
  grade.corrections = OptionalStrings(json, "corrections", r.id);
  r.notes = OptionalStrings(json, "notes", r.id);
  if (json.contains("retried")) {
    if (!json.at("retried").is_boolean()) {
      throw FieldError{"case '" + r.id + "': retried is not true or false"};
    }
    grade.retried = json.at("retried").get<bool>();
  }
  if (json.contains("feedback")) {
    const Json& feedback = json.at("feedback");
    if (!feedback.is_object() || !feedback.contains("sentence") ||
        !feedback.at("sentence").is_string()) {
      throw FieldError{"case '" + r.id + "': feedback has no sentence"};
    }
    grade.feedback.sentence = feedback.at("sentence").get<std::string>();
    if (feedback.contains("edits")) {
      const Json& edits = feedback.at("edits");
      if (!edits.is_array()) throw FieldError{"case '" + r.id + "': feedback's edits is no list"};
      for (const Json& edit : edits) {
        if (!edit.is_string()) {
          throw FieldError{"case '" + r.id + "': feedback's edits holds a non-string"};
        }
        grade.feedback.edits.push_back(edit.get<std::string>());
      }
    }
  }
  // The message as written ends with grade's parts (docs/report.md): read apart.
  ReadReportedMessage(OptionalString(json, "message"), r);
  if (json.contains("golden")) {
    if (!json.at("golden").is_boolean()) {
      throw FieldError{"case '" + r.id + "': golden is not true or false"};
    }
    r.golden = json.at("golden").get<bool>();
  }
  if (json.contains("points")) {
    const Json& points = json.at("points");
    if (!points.is_number()) throw FieldError{"case '" + r.id + "': points is not a number"};
    reported.points = points.get<double>();
  }
  if (json.contains("metrics")) {
    const Json& metrics = json.at("metrics");
    r.comparison = MetricsFromJson(metrics);
    r.depth_ties = metrics.contains("depth_ties") ? Integer(metrics, "depth_ties") : 0;
  }
  if (json.contains("images")) {
    const Json& images = json.at("images");
    reported.images.expected = OptionalString(images, "expected");
    reported.images.actual = OptionalString(images, "actual");
    reported.images.heatmap = OptionalString(images, "heatmap");
  }
  return reported;
}

Environment EnvironmentOrThrow(const Json& json) {
  return Environment{String(json, "backend"),         OptionalString(json, "frontend"),
                     String(json, "renderer"),        String(json, "gl_version"),
                     String(json, "glslang_version"), String(json, "spirv_tools_version")};
}

// nlohmann's error id for a number beyond a double's range (out_of_range.406).
constexpr int kNumberOverflow = 406;

// What went wrong in parsing JSON, and where: `end` is the byte after the bad token.
struct JsonError {
  int id = 0;
  std::size_t end = 0;
  std::string token;
  std::string what;
};

// nlohmann's tree builder keeping its error as a value instead of throwing it: a number such as
// 1e999 threw out_of_range, which no reader caught, from inside the parser.
class JsonErrorCatcher : public nlohmann::detail::json_sax_dom_parser<Json> {
 public:
  explicit JsonErrorCatcher(Json& json) : json_sax_dom_parser(json, false) {}

  template <typename Exception>
  bool parse_error(std::size_t end, const std::string& token, const Exception& e) {
    error = JsonError{e.id, end, token, e.what()};
    return false;
  }

  std::optional<JsonError> error;
};

}  // namespace

Result<nlohmann::json> ParseJson(std::string_view text, const SourcePos& where) {
  Json json;
  JsonErrorCatcher catcher(json);
  Json::sax_parse(text, &catcher);
  if (!catcher.error) return json;
  const JsonError& e = *catcher.error;
  // nlohmann gives the byte after the last one read: a number out of range is blamed where it
  // starts, any other error at the last byte read, as nlohmann's own message counts it.
  const std::size_t back = e.id == kNumberOverflow ? e.token.size() : 1;
  const std::size_t at = std::min(e.end - std::min(e.end, back), text.size());
  const std::size_t newline = at == 0 ? std::string_view::npos : text.rfind('\n', at - 1);
  const std::size_t line_begin = newline == std::string_view::npos ? 0 : newline + 1;
  const auto lines = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  const SourcePos pos{where.path, where.line + static_cast<int>(lines),
                      (line_begin == 0 ? where.column : 1) + static_cast<int>(at - line_begin)};
  if (e.id == kNumberOverflow) {
    return Fail(At(pos, "the number " + e.token + " is beyond the range of a double"));
  }
  return Fail(At(pos, "not JSON: " + e.what));
}

Result<void> CheckImagePaths(const ReportCase& reported, const std::filesystem::path& folder,
                             const std::string& where) {
  const std::pair<const char*, const std::string*> images[] = {
      {"expected", &reported.images.expected},
      {"actual", &reported.images.actual},
      {"heatmap", &reported.images.heatmap}};
  for (const auto& [kind, path] : images) {
    if (path->empty()) continue;
    auto inside = ResolveInside(folder, *path);
    if (!inside) return Fail(where + ": images." + kind + ": " + inside.error().message);
  }
  return {};
}

std::optional<CaseStatus> StatusFromName(std::string_view name) {
  for (const StatusRow& row : kStatuses) {
    if (row.spelling == name) return row.status;
  }
  return std::nullopt;
}

Result<ReportCase> CaseFromJson(const nlohmann::json& json, const std::string& where) {
  try {
    return CaseFromJsonOrThrow(json);
  } catch (const FieldError& e) {
    return Fail(where + ": " + e.message);
  } catch (const nlohmann::json::exception& e) {
    return Fail(where + ": " + e.what());
  }
}

Result<Environment> EnvironmentFromJson(const nlohmann::json& json, const std::string& where) {
  try {
    return EnvironmentOrThrow(json);
  } catch (const FieldError& e) {
    return Fail(where + ": environment: " + e.message);
  }
}

Result<Report> ReadReport(const std::filesystem::path& given) {
  std::error_code error;
  const std::filesystem::path file =
      std::filesystem::is_directory(given, error) ? given / kReportFile : given;
  auto text = ReadFile(file, kReportFileKind);
  if (!text) return std::unexpected(text.error());
  const std::string where = file.string();
  auto parsed = ParseJson(*text, SourcePos{where, 1, 1});
  if (!parsed) return std::unexpected(parsed.error());
  const Json& json = *parsed;
  Report report;
  try {
    const std::int64_t version = Integer(json, "schema_version");
    if (version < kOldestReadableSchema || version > kReportSchemaVersion) {
      return Fail(where + ": schema_version " + std::to_string(version) +
                  " is not one this build reads (" + std::to_string(kOldestReadableSchema) +
                  " to " + std::to_string(kReportSchemaVersion) + ")");
    }
    report.environment = EnvironmentOrThrow(Field(json, "environment"));
    report.graded = json.contains("grades");
    if (json.contains("shard")) {
      const Json& shard = json.at("shard");
      report.shard = ShardInfo{SmallInteger(shard, "index"), SmallInteger(shard, "total"),
                               SmallInteger(shard, "run_cases")};
    }
    const Json& cases = Field(json, "cases");
    if (!cases.is_array()) throw FieldError{"'cases' is not an array"};
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::string case_where = where + ": cases[" + std::to_string(i) + "]";
      auto reported = CaseFromJson(cases[i], case_where);
      if (!reported) return std::unexpected(reported.error());
      SHADECHECK_RETURN_IF_ERROR(CheckImagePaths(*reported, file.parent_path(), case_where));
      report.cases.push_back(std::move(*reported));
    }
  } catch (const FieldError& e) {
    return Fail(where + ": " + e.message);
  } catch (const Json::exception& e) {
    return Fail(where + ": " + e.what());
  }
  return report;
}

}  // namespace shadecheck
