// A case file's [sweep]: each swept key's values (listed, or ranged evenly) printed as the case ids
// show them, and their cartesian product, which expands one file into several cases. The format
// is documented in docs/cases.md; which keys may be swept is the case file's business.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "core/result.h"
#include "harness/cases/toml_fields.h"

namespace shadecheck {

/// One swept key with its values, in the order they expand.
struct SweepAxis {
  std::string path;
  std::vector<Field> values;
  std::vector<std::string> printed;  // as the id shows them
};

/// Checks one key of [sweep] against the case file: its dotted path, and where the key is written.
using SweepKeyCheck = std::function<Result<void>(const std::string& path, const SourcePos& key)>;

/// The axes of `sweep`, the [sweep] table of the file `path`, in the order its keys are written
/// (`"material.shininess" = ...` and a nested `material.shininess = ...` name the same key). Each
/// key passes `check`, then its values are read (an array lists them; a table { from, to, steps }
/// spaces them evenly, inclusive, and those are made here and kept alive by `owned`) and printed
/// with as few digits as keeps them apart. Fails at the first bad key or value, and when the file
/// would expand to too many cases.
Result<std::vector<SweepAxis>> ReadSweep(const std::string& path, const toml::table& sweep,
                                         const SweepKeyCheck& check,
                                         std::vector<std::unique_ptr<toml::node>>* owned);

/// One case of a sweep's expansion.
struct SweepPoint {
  Overrides overrides;                                      // each axis' path -> its value here
  std::vector<std::pair<std::string, std::string>> params;  // path -> value as printed, by axis
};

/// The cartesian product of `axes`, the first axis varying slowest; without axes, one point that
/// overrides nothing.
std::vector<SweepPoint> ExpandSweep(const std::vector<SweepAxis>& axes);

}  // namespace shadecheck
