// A rubric table of `"glob" = value` lines (docs/grading.md, "Rubric"): read in file order with
// `path:line:col:` errors, and looked up the way every such table is, a key equal to the name
// first, else the first glob in file order that matches it.
#pragma once

#include <fnmatch.h>

#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/result.h"
#include "harness/cases/toml_fields.h"

namespace shadecheck {

/// Whether fnmatch(3) pattern `glob` matches `name`; `*` also matches `/`.
inline bool GlobMatches(const std::string& glob, const std::string& name) {
  return ::fnmatch(glob.c_str(), name.c_str(), 0) == 0;
}

/// One `"glob" = value` line of a rubric table.
template <typename T>
struct GlobRule {
  std::string glob;  // fnmatch(3) pattern
  T value;
  SourcePos where;  // the key in the rubric file
};

/// The rule of `rules` for `name`: the one whose glob is `name`, else the first in file order whose
/// glob matches it, else nullptr.
template <typename T>
const GlobRule<T>* RuleFor(const std::vector<GlobRule<T>>& rules, std::string_view name) {
  const std::string text(name);
  for (const GlobRule<T>& rule : rules) {
    if (rule.glob == text) return &rule;
  }
  for (const GlobRule<T>& rule : rules) {
    if (GlobMatches(rule.glob, text)) return &rule;
  }
  return nullptr;
}

/// The table `key` of `root` (absent: no rules), each line's value read by `value_of(node, glob)`
/// (a Result<T> whose error already names the place), each glob checked by `matches(glob)`, which
/// fails with `path:line:col: 'GLOB' matches no WHAT` at the key. A `key` that is not a table is an
/// error saying it must be `shape`.
template <typename T, typename ValueOf, typename Matches>
Result<std::vector<GlobRule<T>>> ReadGlobTable(const std::string& path, const toml::table& root,
                                               std::string_view key, std::string_view shape,
                                               ValueOf value_of, Matches matches,
                                               std::string_view what) {
  std::vector<GlobRule<T>> rules;
  const toml::node* node = root.get(key);
  if (node == nullptr) return rules;
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    return Fail(At(PosIn(path, node->source()),
                   "'" + std::string(key) + "' must be a table of " + std::string(shape)));
  }
  for (const toml::key* line : KeysInFileOrder(*table)) {
    std::string glob(line->str());
    Result<T> value = value_of(*table->get(line->str()), glob);
    if (!value) return std::unexpected(value.error());
    const SourcePos where = PosIn(path, line->source());
    if (!matches(glob)) return Fail(At(where, "'" + glob + "' matches no " + std::string(what)));
    rules.push_back({std::move(glob), *std::move(value), where});
  }
  return rules;
}

}  // namespace shadecheck
