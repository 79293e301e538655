// Reading TOML documents and nodes with `path:line:col:` errors; shared by binding and case files.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/result.h"

namespace shadecheck {

/// Reads and parses `file`; a syntax error reads `path:line:col: ` and toml++'s description.
Result<toml::table> ParseTomlFile(const std::filesystem::path& file);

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

/// The keys of `table` in the order the file writes them (toml++ iterates them sorted).
std::vector<const toml::key*> KeysInFileOrder(const toml::table& table);

/// `x` as its shortest decimal that reads back to the same double; "0" for -0.
std::string FormatNumber(double x);

/// `x` with at most `digits` significant digits ("%g"-like), integers without exponent or point.
std::string FormatNumber(double x, int digits);

/// Quotes and joins `options` for messages: `"a", "b" or "c"`.
std::string QuoteOptions(std::span<const std::string_view> options);

}  // namespace shadecheck
