// Golden images (docs/cases.md#golden-images): a shader no formula describes, recorded once with
// `run --record` and compared with later runs, through the real binary, glslang and OSMesa.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/suite_folder.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Outcome;
using testing::Replaced;
using testing::Slurp;

Outcome Shadecheck(const TempFolder& scratch, const std::string& args) {
  return testing::RunShadecheckIn(scratch.root(), scratch.root(), args);
}

// A suite "course" whose model-less shader `toon` has two golden cases.
fs::path ToonSuite(const TempFolder& scratch) { return testing::GoldenSuite(scratch, "course"); }

nlohmann::json CaseOf(const TempFolder& scratch, const std::string& id) {
  const nlohmann::json report = nlohmann::json::parse(Slurp(scratch.root() / "out/report.json"));
  for (const nlohmann::json& c : report["cases"]) {
    if (c["id"] == id) return c;
  }
  return {};
}

TEST(Golden, ARecordedImageIsWhatLaterRunsAreJudgedAgainst) {
  const TempFolder scratch;
  const fs::path root = ToonSuite(scratch);
  const fs::path image = root / "cases/toon/backlit.golden.exr";

  // Nothing recorded yet: an error naming the image and how to record it.
  const Outcome unrecorded = Shadecheck(scratch, "run --suite course --report-dir out");
  EXPECT_EQ(unrecorded.exit_code, 1) << unrecorded.out << unrecorded.err;
  EXPECT_EQ(CaseOf(scratch, "toon/backlit")["status"], "error");
  EXPECT_THAT(CaseOf(scratch, "toon/backlit")["message"].get<std::string>(),
              HasSubstr(image.lexically_relative(scratch.root()).string() +
                        ": no golden image; record it with `shadecheck run --record`"));

  const Outcome recorded = Shadecheck(scratch, "run --suite course --record --report-dir out");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.out << recorded.err;
  ASSERT_TRUE(fs::is_regular_file(image));
  EXPECT_TRUE(fs::is_regular_file(root / "cases/toon/head_on.golden.exr"));
  EXPECT_THAT(CaseOf(scratch, "toon/backlit")["notes"][0].get<std::string>(),
              HasSubstr("recorded its golden image"));
  const std::string bytes = Slurp(image);

  // The same shader again: it passes, and every report says it is golden, not checked.
  const Outcome again = Shadecheck(scratch, "run --suite course --report-dir out");
  EXPECT_EQ(again.exit_code, 0) << again.out << again.err;
  const nlohmann::json passed = CaseOf(scratch, "toon/backlit");
  EXPECT_EQ(passed["status"], "pass");
  EXPECT_EQ(passed["golden"], true);
  EXPECT_THAT(passed["message"].get<std::string>(),
              HasSubstr("(same as before, not checked against a formula): 0 of "));
  EXPECT_FALSE(passed.contains("notes"));
  EXPECT_THAT(Slurp(scratch.root() / "out/junit.xml"),
              HasSubstr("<system-out>golden image course/cases/toon/backlit.golden.exr (same as "
                        "before, not checked against a formula)"));
  EXPECT_THAT(Slurp(scratch.root() / "out/report.html"), HasSubstr("(golden)</span>"));
  EXPECT_EQ(Slurp(image), bytes);  // a run without --record leaves the image alone

  // An edit changing backlit pixels (the diffuse clamp dropped) fails backlit, not head_on.
  scratch.Write("course/shaders/toon.frag", testing::UnclampedDirectionalFragment());
  const Outcome edited = Shadecheck(scratch, "run --suite course --report-dir out");
  EXPECT_EQ(edited.exit_code, 1) << edited.out << edited.err;
  EXPECT_EQ(CaseOf(scratch, "toon/head_on")["status"], "pass");
  const nlohmann::json failed = CaseOf(scratch, "toon/backlit");
  EXPECT_EQ(failed["status"], "fail");
  EXPECT_GT(failed["metrics"]["over_tolerance"].get<int>(), 0);
  EXPECT_TRUE(failed["images"].contains("heatmap")) << failed.dump();
  EXPECT_EQ(Slurp(image), bytes);
}

TEST(Golden, TheCasesToleranceDecides) {
  const TempFolder scratch;
  const fs::path root = ToonSuite(scratch);
  ASSERT_EQ(Shadecheck(scratch, "run --suite course --record --report-dir out").exit_code, 0);
  // Every channel a little darker: over an exact image, within abs = 0.02.
  scratch.Write("course/shaders/toon.frag",
                Replaced(Slurp(root / "shaders/toon.frag"), "FragColor = vec4(rgb, Color.a);",
                         "FragColor = vec4(rgb * 0.99, Color.a);"));
  EXPECT_EQ(Shadecheck(scratch, "run --suite course --report-dir out").exit_code, 1);
  for (const char* id : {"head_on", "backlit"}) {
    const fs::path file = scratch.root() / "course/cases/toon" / (std::string(id) + ".toml");
    const std::string text = Slurp(file) + "\n[golden]\nabs = 0.02\n";
    std::ofstream(file) << text;
  }
  const Outcome within = Shadecheck(scratch, "run --suite course --report-dir out");
  EXPECT_EQ(within.exit_code, 0) << within.out << within.err;
  // An RMSE bound the darkening exceeds fails it again, whatever the per-pixel tolerance.
  for (const char* id : {"head_on", "backlit"}) {
    const fs::path file = scratch.root() / "course/cases/toon" / (std::string(id) + ".toml");
    const std::string text = Slurp(file) + "rmse = 1e-6\n";
    std::ofstream(file) << text;
  }
  const Outcome rmse = Shadecheck(scratch, "run --suite course --report-dir out");
  EXPECT_EQ(rmse.exit_code, 1) << rmse.out;
  EXPECT_THAT(CaseOf(scratch, "toon/head_on")["message"].get<std::string>(),
              HasSubstr("(at most 1e-06)"));
}

TEST(Golden, BadGoldenSetUpsAreErrorsNamingTheirPlace) {
  const TempFolder scratch;
  const fs::path root = ToonSuite(scratch);
  // A shader without a model whose case is not golden.
  scratch.Write("course/cases/toon/plain.toml", "shader = \"toon\"\n");
  Outcome o = Shadecheck(scratch, "list --suite course");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("course/cases/toon/plain.toml:1:1: shader 'toon' has no model in "
                               "its binding file: its cases must be golden"));
  fs::remove(root / "cases/toon/plain.toml");
  // [golden] without the golden status, on a shader that has a model.
  testing::DirectionalSuite(scratch, "other", "sun");
  scratch.Write("other/cases/sun/tolerant.toml", "shader = \"sun\"\n[golden]\nabs = 0.1\n");
  o = Shadecheck(scratch, "list --suite other");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("other/cases/sun/tolerant.toml:3:7: golden.abs needs "
                               "expect.status = \"golden\""));
  // An image that is no OpenEXR file, and one of another size.
  scratch.Write("course/cases/toon/head_on.golden.exr", "not an image");
  ASSERT_EQ(
      Shadecheck(scratch, "run --suite course --filter toon/backlit --record --report-dir out")
          .exit_code,
      0);
  fs::copy_file(root / "cases/toon/backlit.golden.exr", root / "cases/toon/wide.golden.exr");
  o = Shadecheck(scratch, "run --suite course --report-dir out");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_THAT(CaseOf(scratch, "toon/head_on")["message"].get<std::string>(),
              HasSubstr("course/cases/toon/head_on.golden.exr: not a readable golden image"));
  const std::string head_on = Slurp(root / "cases/toon/head_on.toml");
  std::ofstream(root / "cases/toon/wide.toml")
      << Replaced(head_on, "[quad]", "[image]\nwidth = 17\nheight = 9\n\n[quad]");
  o = Shadecheck(scratch, "run --suite course --filter toon/wide --report-dir out");
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_THAT(CaseOf(scratch, "toon/wide")["message"].get<std::string>(),
              HasSubstr("the case draws 17 x 9: record it again with `shadecheck run --record`"));
  // explain has no formula to show.
  o = Shadecheck(scratch, "explain toon/backlit --pixel 1,1 --suite course");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, ::testing::StartsWith("error: toon/backlit is a golden case: no formula to "
                                           "explain"));
}

TEST(Golden, ASweepRecordsOneImagePerCase) {
  const TempFolder scratch;
  const fs::path root = ToonSuite(scratch);
  const std::string head_on = Slurp(root / "cases/toon/head_on.toml");
  std::ofstream(root / "cases/toon/shiny.toml")
      << head_on + "\n[sweep]\n\"material.strength\" = [0.25, 0.5]\n";
  const Outcome o =
      Shadecheck(scratch, "run --suite course --filter 'toon/shiny*' --record --report-dir out");
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_TRUE(fs::is_regular_file(root / "cases/toon/shiny[material.strength=0.25].golden.exr"));
  EXPECT_TRUE(fs::is_regular_file(root / "cases/toon/shiny[material.strength=0.5].golden.exr"));
  // Each sweep case's image is its own: swapping them fails both.
  fs::rename(root / "cases/toon/shiny[material.strength=0.25].golden.exr", root / "cases/toon/x");
  fs::rename(root / "cases/toon/shiny[material.strength=0.5].golden.exr",
             root / "cases/toon/shiny[material.strength=0.25].golden.exr");
  fs::rename(root / "cases/toon/x", root / "cases/toon/shiny[material.strength=0.5].golden.exr");
  EXPECT_EQ(
      Shadecheck(scratch, "run --suite course --filter 'toon/shiny*' --report-dir out").exit_code,
      1);
}

TEST(Golden, TheExampleSuitesImagesReproduceAndItsEditFailsThem) {
  const TempFolder scratch;
  const fs::path toon = fs::path(SHADECHECK_SOURCE_DIR) / "examples/golden-toon";
  const std::string suite = " --suite " + testing::Quote(toon.string());
  const Outcome as_recorded = Shadecheck(scratch, "run" + suite + " --report-dir out");
  EXPECT_EQ(as_recorded.exit_code, 0) << as_recorded.out << as_recorded.err;
  EXPECT_THAT(as_recorded.out, HasSubstr("\n3 passed, 0 failed\n"));
  const Outcome edited =
      Shadecheck(scratch, "run" + suite + " --shaders " +
                              testing::Quote((toon / "edited").string()) + " --shaders " +
                              testing::Quote((toon / "shaders").string()) + " --report-dir out");
  EXPECT_EQ(edited.exit_code, 1) << edited.out << edited.err;
  EXPECT_THAT(edited.out, HasSubstr("\n0 passed, 3 failed\n"));
}

}  // namespace
}  // namespace shadecheck
