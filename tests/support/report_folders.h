// Compares two report folders file by file, as a resumed run or merged shards must equal the run
// they stand in for.
#pragma once

#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_runner.h"

namespace shadecheck::testing {

/// The regular files under `dir`, relative to it, the journal left out (it records the order
/// cases finished in, which differs between runs by design) and grade's feedback-cache/ (images
/// kept for later runs, which each shard or resume fills as it goes; the reports are the same
/// whatever it holds).
inline std::set<std::string> ReportFiles(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = std::filesystem::relative(entry.path(), dir).string();
    if (name != "journal.jsonl" && !name.starts_with("feedback-cache/")) names.insert(name);
  }
  return names;
}

/// `actual` holds the same files as `expected` (journal aside), each byte for byte.
inline void ExpectSameReportFolders(const std::filesystem::path& expected,
                                    const std::filesystem::path& actual) {
  ASSERT_TRUE(std::filesystem::exists(actual / "report.json"));
  const std::set<std::string> expected_files = ReportFiles(expected);
  EXPECT_EQ(ReportFiles(actual), expected_files);
  for (const std::string& file : expected_files) {
    EXPECT_TRUE(Slurp(expected / file) == Slurp(actual / file)) << file << " differs";
  }
}

}  // namespace shadecheck::testing
