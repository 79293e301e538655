// Suites of one's own (--suite, SHADECHECK_SUITE; docs/using.md): a course's or a studio's
// shaders, binding files and cases outside this repository, alone or several combined, through
// the real binary.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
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
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::Outcome;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

// A suite folder of the lecture's directional shader renamed `sun`, with two cases.
fs::path SunSuite(const TempFolder& scratch, const std::string& name) {
  return testing::DirectionalSuite(scratch, name, "sun");
}

Outcome Shadecheck(const TempFolder& scratch, const std::string& args,
                   const std::string& env = "") {
  return testing::RunShadecheckIn(scratch.root(), scratch.root(), args, env);
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// report.json's cases as "id shader status".
std::vector<std::string> CasesOf(const fs::path& report_dir) {
  const nlohmann::json report = nlohmann::json::parse(Slurp(report_dir / "report.json"));
  std::vector<std::string> cases;
  for (const nlohmann::json& c : report["cases"]) {
    cases.push_back(c["id"].get<std::string>() + " " + c["shader"].get<std::string>() + " " +
                    c["status"].get<std::string>());
  }
  return cases;
}

TEST(Suites, AnOwnSuiteRunsWithItsOwnBindingsAndCasesAndNothingOfTheLectures) {
  const TempFolder scratch;
  SunSuite(scratch, "course");
  const Outcome run = Shadecheck(scratch, "run --suite course --report-dir out");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_THAT(CasesOf(scratch.root() / "out"),
              ElementsAre("sun/backlit sun pass", "sun/head_on sun pass"));
  // Messages and reports name the suite's own files, as given.
  const nlohmann::json report = nlohmann::json::parse(Slurp(scratch.root() / "out/report.json"));
  EXPECT_EQ(report["cases"][0]["path"], "course/cases/sun/backlit.toml");

  // The same suite from the environment, for every command that loads one.
  const Outcome listed = Shadecheck(scratch, "list --ids", "SHADECHECK_SUITE=course");
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_THAT(Lines(listed.out), ElementsAre("sun/backlit", "sun/head_on"));
  const Outcome explained = Shadecheck(scratch, "explain sun/head_on --pixel 10,10",
                                       "SHADECHECK_SUITE=does-not-exist:course");
  EXPECT_EQ(explained.exit_code, 2) << explained.out;
  EXPECT_THAT(explained.err, HasSubstr("error: does-not-exist: no such suite folder"));
  const Outcome explain = Shadecheck(scratch, "explain sun/head_on --pixel 10,10 --suite course");
  EXPECT_EQ(explain.exit_code, 0) << explain.err;
  EXPECT_THAT(explain.out, HasSubstr("case sun/head_on (course/cases/sun/head_on.toml)"));
  // --suite wins over the variable.
  const Outcome both =
      Shadecheck(scratch, "list --ids --suite course", "SHADECHECK_SUITE=does-not-exist");
  EXPECT_EQ(both.exit_code, 0) << both.err;
}

TEST(Suites, ASuitesOwnShaderIsWhatItsCasesTest) {
  const TempFolder scratch;
  const fs::path root = SunSuite(scratch, "course");
  // The diffuse term without its clamp: the backlit case sees it, head_on does not.
  const std::string frag = Slurp(root / "shaders/sun.frag");
  const std::string broken = testing::UnclampedDirectionalFragment();
  ASSERT_NE(broken, frag);
  scratch.Write("course/shaders/sun.frag", broken);
  const Outcome run = Shadecheck(scratch, "run --suite course --report-dir out");
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_THAT(CasesOf(scratch.root() / "out"),
              ElementsAre("sun/backlit sun fail", "sun/head_on sun pass"));
}

TEST(Suites, IdsThatWouldCollideKeepTheirSuitesNameAndTheOthersDoNot) {
  const TempFolder scratch;
  SunSuite(scratch, "alpha");
  SunSuite(scratch, "beta");
  // A third suite whose ids and shader are its own: its ids stay as they are.
  testing::DirectionalSuite(scratch, "gamma", "moon");
  // beta's shader is wrong: only beta's cases may fail, so sources are read per suite.
  scratch.Write("beta/shaders/sun.frag", testing::UnclampedDirectionalFragment());
  // alpha skips its backlit case: the skip follows alpha's ids, not beta's.
  scratch.Write("alpha/cases/expectations.toml",
                "[[skip]]\ncase = \"sun/backlit\"\nreason = \"shown elsewhere\"\n");

  const Outcome run =
      Shadecheck(scratch, "run --suite alpha --suite beta/ --suite gamma --report-dir out");
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_THAT(CasesOf(scratch.root() / "out"),
              ElementsAre("alpha/sun/backlit alpha/sun skip", "alpha/sun/head_on alpha/sun pass",
                          "beta/sun/backlit beta/sun fail", "beta/sun/head_on beta/sun pass",
                          "moon/backlit moon pass", "moon/head_on moon pass"));
  const Outcome selected =
      Shadecheck(scratch, "list --ids --suite alpha --suite beta --suite gamma --filter 'beta/*'");
  EXPECT_THAT(Lines(selected.out), ElementsAre("beta/sun/backlit", "beta/sun/head_on"));
  // The mutation check takes a prefixed shader by its prefixed name.
  const Outcome unknown = Shadecheck(scratch, "mutate --suite alpha --suite beta --shader sun");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("unknown shader 'sun' (known: alpha/sun, beta/sun)"));
}

TEST(Suites, BadSuitesAreRefusedWithTheFolderNamed) {
  const TempFolder scratch;
  SunSuite(scratch, "course");
  SunSuite(scratch, "other/course");
  fs::create_directories(scratch.root() / "no-cases/shaders");
  struct Bad {
    std::string args;
    std::string message;
  };
  for (const Bad& bad : std::vector<Bad>{
           {"run --suite missing --report-dir out", "error: missing: no such suite folder"},
           {"run --suite no-cases --report-dir out",
            "error: no-cases/cases: no such folder: a suite folder holds shaders/"},
           {"list --suite course --suite ./course/",
            "error: ./course/: suite given twice (as course)"},
           {"grade sub --suite course --suite other/course --report-dir out",
            "have case ids or shaders in common and the same name 'course': rename one folder"},
           {"run --suite course --suite other/course --cases course/cases --report-dir out",
            "error: --cases course/cases replaces one suite's cases/, but 2 suites are given"},
       }) {
    const Outcome o = Shadecheck(scratch, bad.args);
    EXPECT_EQ(o.exit_code, 2) << bad.args << "\n" << o.out;
    EXPECT_THAT(o.err, HasSubstr(bad.message)) << bad.args;
    EXPECT_FALSE(fs::exists(scratch.root() / "out")) << bad.args;
  }
}

// A [model] part reading a uniform that [uniforms] binds to a quantity of another type: the
// error is at the binding's line that gives the uniform its type.
TEST(Suites, ModelUniformOfTheWrongTypeIsAnErrorAtItsBindingLine) {
  const TempFolder scratch;
  const fs::path suite = SunSuite(scratch, "course");
  const fs::path binding = suite / "shaders/sun.toml";
  const std::string text =
      testing::Replaced(Slurp(binding), "shininess = \"Shininess\"", "shininess = \"LightColor\"");
  std::ofstream(binding) << text;
  const Outcome o = Shadecheck(scratch, "run --suite course --report-dir out");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_THAT(o.out + o.err,
              HasSubstr("course/shaders/sun.toml:16:1: reference model 'sun' needs uniform "
                        "'LightColor' (float), which [uniforms] binds to 'light.color' (vec3)"));
}

TEST(Suites, GradeScoresASuiteByItsOwnRubricAndFillsInTheStagesASubmissionLacks) {
  const TempFolder scratch;
  SunSuite(scratch, "course");
  scratch.Write("course/cases/rubric.toml", "[points]\n\"sun/*\" = 6\n");
  // A submission of the fragment stage only, with the clamp dropped: backlit fails.
  scratch.Write("sub/sun.frag", testing::UnclampedDirectionalFragment());
  const Outcome graded = Shadecheck(scratch, "grade sub --suite course --report-dir out");
  EXPECT_EQ(graded.exit_code, 1) << graded.out << graded.err;
  EXPECT_THAT(graded.out, HasSubstr("checked: the suite's shaders pass sun/"));
  const nlohmann::json report = nlohmann::json::parse(Slurp(scratch.root() / "out/report.json"));
  ASSERT_EQ(report["grades"].size(), 1u);
  EXPECT_EQ(report["grades"][0]["score"], 3);
  EXPECT_EQ(report["grades"][0]["possible"], 6);
  EXPECT_THAT(CasesOf(scratch.root() / "out"),
              ElementsAre("sun/backlit sun fail", "sun/head_on sun pass"));
}

TEST(Suites, EachSuitesRubricScoresItsOwnCasesOnly) {
  const TempFolder scratch;
  SunSuite(scratch, "alpha");
  SunSuite(scratch, "beta");
  // alpha's glob would match beta's cases too if rubrics were read over the combined ids.
  scratch.Write("alpha/cases/rubric.toml", "[points]\n\"*\" = 6\n");
  scratch.Write("sub/sun.frag", testing::UnclampedDirectionalFragment());
  const Outcome graded =
      Shadecheck(scratch, "grade sub --suite alpha --suite beta --report-dir out");
  EXPECT_EQ(graded.exit_code, 1) << graded.out << graded.err;
  const nlohmann::json report = nlohmann::json::parse(Slurp(scratch.root() / "out/report.json"));
  ASSERT_EQ(report["grades"].size(), 1u);
  EXPECT_EQ(report["grades"][0]["possible"], 8);  // alpha's 6, beta's one point per case
  EXPECT_EQ(report["grades"][0]["score"], 4);     // head_on of each: 3 + 1
  EXPECT_THAT(CasesOf(scratch.root() / "out"),
              ElementsAre("alpha/sun/backlit alpha/sun fail", "alpha/sun/head_on alpha/sun pass",
                          "beta/sun/backlit beta/sun fail", "beta/sun/head_on beta/sun pass"));
}

}  // namespace
}  // namespace shadecheck
