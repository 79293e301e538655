// cases/expectations.toml: cases expected to fail and cases to skip, each with a reason (like
// Mesa CI's fails and skips lists). The format and how it meets a case's own [expect] status are
// in docs/regression.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "core/result.h"

namespace shadecheck {

/// The expectations file's name inside a case folder; LoadCases leaves it out.
inline constexpr std::string_view kExpectationsFileName = "expectations.toml";

/// One [[fail]] or [[skip]] entry.
struct Expectation {
  std::string pattern;  // a case id, or a glob (fnmatch) over case ids
  std::string reason;   // why, one line
  SourcePos where;      // the entry's `case` key
};

/// A parsed expectations file; both lists are empty when the file does not exist.
struct Expectations {
  std::vector<Expectation> fails;  // expected to fail: xfail when they fail, fail when they pass
  std::vector<Expectation> skips;  // not run at all: status skip
};

/// Whether `pattern` names `id`: equal to it, or a glob matching it.
bool MatchesCase(std::string_view pattern, std::string_view id);

/// Parses `file` (absent: no expectations); checks keys and types with `path:line:col:` errors.
Result<Expectations> LoadExpectations(const std::filesystem::path& file);

/// Checks the entries against every case of the folder (before any --filter or --shard): each
/// pattern names some case, and no case is both expected to fail and skipped.
Result<void> CheckExpectations(const Expectations& expectations,
                               const std::vector<CaseSpec>& cases);

/// Marks the cases a [[fail]] entry names as expected to fail (joining its reason to the case
/// file's own, if the case already expects to fail).
void ApplyExpectedFailures(const Expectations& expectations, std::vector<CaseSpec>& cases);

/// The reason of the first [[skip]] entry naming `id`, if any.
std::optional<std::string> SkipReason(const Expectations& expectations, std::string_view id);

}  // namespace shadecheck
