// The example suites whose formulas are [model] compositions (examples/phong-ambient,
// examples/blinn-phong, examples/smooth-spot, examples/linear-fog, examples/tutorial-phong;
// docs/models.md), run by the real
// binary: each passes with its shader, and its wrong shader fails exactly the cases that can see
// the mistake.
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAreArray;
using testing::Outcome;

/// One example suite and what its wrong shader fails.
struct Example {
  std::string folder;                // under examples/
  std::vector<std::string> passing;  // every case id, sorted
  std::vector<std::string> failing;  // those the wrong shader fails, sorted
};

/// Each case id of `report` (report.json) and its status.
std::vector<std::pair<std::string, std::string>> Statuses(const fs::path& report) {
  const nlohmann::json json = nlohmann::json::parse(testing::Slurp(report));
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& c : json.at("cases")) out.emplace_back(c.at("id"), c.at("status"));
  return out;
}

/// The ids of `statuses` with status `status`.
std::vector<std::string> WithStatus(
    const std::vector<std::pair<std::string, std::string>>& statuses, const std::string& status) {
  std::vector<std::string> ids;
  for (const auto& [id, s] : statuses) {
    if (s == status) ids.push_back(id);
  }
  return ids;
}

class ComposedExamples : public ::testing::TestWithParam<Example> {};

TEST_P(ComposedExamples, PassWithTheirShaderAndFailWithTheWrongOne) {
  const Example& example = GetParam();
  const TempFolder scratch;
  const fs::path root = fs::path(SHADECHECK_SOURCE_DIR) / "examples" / example.folder;
  const std::string suite = " --suite " + testing::Quote(root.string());
  const Outcome right = testing::RunShadecheckIn(scratch.root(), scratch.root(),
                                                 "run" + suite + " --report-dir right");
  EXPECT_EQ(right.exit_code, 0) << right.out << right.err;
  const auto right_statuses = Statuses(scratch.root() / "right" / "report.json");
  EXPECT_THAT(WithStatus(right_statuses, "pass"), ElementsAreArray(example.passing));

  const Outcome wrong = testing::RunShadecheckIn(
      scratch.root(), scratch.root(),
      "run" + suite + " --shaders " + testing::Quote((root / "wrong").string()) + " --shaders " +
          testing::Quote((root / "shaders").string()) + " --report-dir wrong");
  EXPECT_EQ(wrong.exit_code, 1) << wrong.out << wrong.err;
  EXPECT_THAT(WithStatus(Statuses(scratch.root() / "wrong" / "report.json"), "fail"),
              ElementsAreArray(example.failing));
}

INSTANTIATE_TEST_SUITE_P(
    Examples, ComposedExamples,
    ::testing::Values(
        Example{
            "phong-ambient",
            {"phong_ambient/default_material", "phong_ambient/grazing", "phong_ambient/highlight"},
            {"phong_ambient/default_material", "phong_ambient/grazing", "phong_ambient/highlight"}},
        Example{"blinn-phong",
                {"blinn/grazing", "blinn/highlight", "blinn/perspective"},
                {"blinn/grazing", "blinn/highlight", "blinn/perspective"}},
        // Inside the inner cone the hard edge and the smoothstep agree: inside passes both.
        Example{"smooth-spot",
                {"smooth_spot/across", "smooth_spot/edge", "smooth_spot/inside"},
                {"smooth_spot/across", "smooth_spot/edge"}},
        // The camera taken to sit at the origin (viewDir = normalize(-FragPos)): every case's
        // camera is elsewhere.
        Example{"tutorial-phong",
                {"tutorial_phong/front", "tutorial_phong/grazing", "tutorial_phong/highlight",
                 "tutorial_phong/moved_camera"},
                {"tutorial_phong/front", "tutorial_phong/grazing", "tutorial_phong/highlight",
                 "tutorial_phong/moved_camera"}},
        // Between FogStart and FogEnd the clamp changes nothing: mid passes both.
        Example{"linear-fog",
                {"linear_fog/across", "linear_fog/mid", "linear_fog/near"},
                {"linear_fog/across", "linear_fog/near"}}),
    [](const ::testing::TestParamInfo<Example>& test) {
      std::string name = test.param.folder;
      for (char& c : name) {
        if (c == '-') c = '_';
      }
      return name;
    });

}  // namespace
}  // namespace shadecheck
