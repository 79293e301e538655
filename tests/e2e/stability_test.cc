// The hard cases give the same verdict every time: over repeated runs and whatever number of
// threads llvmpipe rasterises with (LP_NUM_THREADS, read when the GL context is created).
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/temp_folder.h"
#include "tests/support/cli_runner.h"

namespace shadecheck {
namespace {

// Runs before the verdicts are compared: the issue asks for 20.
constexpr int kRepeats = 20;

// Per case id: status and the pixel counts the verdict rests on.
std::map<std::string, std::string> Verdicts(const TempFolder& scratch, const std::string& env) {
  const std::filesystem::path report = scratch.root() / "report";
  const testing::Outcome o = testing::RunShadecheck(
      scratch.root(), "run --filter '*/hard/*' --report-dir " + testing::Quote(report.string()),
      env);
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  std::map<std::string, std::string> verdicts;
  const auto json = nlohmann::json::parse(testing::Slurp(report / "report.json"));
  for (const auto& c : json["cases"]) {
    std::string verdict = c["status"].get<std::string>();
    if (c.contains("metrics")) {
      const auto& m = c["metrics"];
      for (const char* key : {"over_tolerance", "ambiguous", "undefined", "excluded"}) {
        verdict += " " + std::string(key) + "=" + (m.contains(key) ? m[key].dump() : "-");
      }
    }
    verdicts[c["id"].get<std::string>()] = verdict;
  }
  return verdicts;
}

TEST(Stability, HardCasesGiveTheSameVerdictEveryRun) {
  const TempFolder scratch;
  const auto first = Verdicts(scratch, "");
  ASSERT_FALSE(first.empty());
  for (int run = 1; run < kRepeats; ++run) {
    EXPECT_EQ(Verdicts(scratch, ""), first) << "run " << run;
  }
}

TEST(Stability, HardCasesGiveTheSameVerdictWhateverTheThreadCount) {
  const TempFolder scratch;
  const auto reference = Verdicts(scratch, "LP_NUM_THREADS=0");
  ASSERT_FALSE(reference.empty());
  for (const char* threads : {"1", "2", "4"}) {
    EXPECT_EQ(Verdicts(scratch, std::string("LP_NUM_THREADS=") + threads), reference)
        << "LP_NUM_THREADS=" << threads;
  }
}

}  // namespace
}  // namespace shadecheck
