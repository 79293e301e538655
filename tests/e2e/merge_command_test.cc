// `shadecheck merge` over real runs: a baseline comparison of the merged report is printed, not
// only written to report.json.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/broken_shaders.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Outcome;
using testing::Quote;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
const std::string kFilter = " --filter 'directional/b*'";  // back_facing and backlit

Outcome Shadecheck(const TempFolder& scratch, const std::string& args) {
  return testing::RunShadecheck(scratch.root(), args);
}

using testing::BrokenShaders;

TEST(MergeCommand, BaselineChangesArePrintedAndWritten) {
  const TempFolder scratch;
  const fs::path good = scratch.root() / "good";
  ASSERT_EQ(
      Shadecheck(scratch, "run" + kFilter + " --report-dir " + Quote(good.string())).exit_code, 0);
  const std::string broken = " --shaders " + Quote(BrokenShaders(scratch).string());
  for (const std::string index : {"0", "1"}) {
    const fs::path shard = scratch.root() / ("s" + index);
    ASSERT_LT(Shadecheck(scratch, "run" + kFilter + broken + " --shard " + index +
                                      "/2 --report-dir " + Quote(shard.string()))
                  .exit_code,
              2);  // 0 or 1: which of the two cases fails is the shader's business
  }
  const fs::path merged = scratch.root() / "merged";
  const std::string baseline = (good / "report.json").string();
  const Outcome o =
      Shadecheck(scratch, "merge " + Quote((scratch.root() / "s0").string()) + " " +
                              Quote((scratch.root() / "s1").string()) + " --report-dir " +
                              Quote(merged.string()) + " --baseline " + Quote(baseline));
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_THAT(o.out, HasSubstr("against " + baseline + ":\n"));
  EXPECT_THAT(o.out, HasSubstr("\n  NEW FAILURE directional/backlit  pass -> fail  max "));
  const auto json = nlohmann::json::parse(Slurp(merged / "report.json"));
  const int new_failures = json["baseline"]["new_failures"];
  EXPECT_GE(new_failures, 1);
  EXPECT_THAT(o.out, HasSubstr("\n  " + std::to_string(new_failures) + " new failures, 0 fixed, "));
}

}  // namespace
}  // namespace shadecheck
