// The shadecheck command as a user runs it: output lines, exit codes, report files.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/temp_folder.h"
#include "tests/support/cli_runner.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

using testing::Outcome;
using testing::Quote;
using testing::Slurp;

Outcome Shadecheck(const TempFolder& scratch, const std::string& args) {
  return testing::RunShadecheck(scratch.root(), args);
}

TEST(Cli, VersionNamesEveryPartThatJudgesACase) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "--version");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, ::testing::StartsWith("shadecheck "));
  EXPECT_THAT(o.out, HasSubstr("\nglslang "));
  EXPECT_THAT(o.out, HasSubstr("\nSPIRV-Tools v"));
  EXPECT_THAT(o.out, HasSubstr(" Mesa "));
  EXPECT_THAT(o.out, HasSubstr("\nrenderer llvmpipe"));
  EXPECT_THAT(o.out, Not(HasSubstr("glslang glslang")));  // each version string once
}

TEST(Cli, AMisspeltSubcommandIsNamed) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "rnu --filter 'ambient/*'");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("error: unknown subcommand 'rnu' (the subcommands: run, "));
  EXPECT_THAT(o.err, Not(HasSubstr("grade-worker")));  // started by grade, not for users
  const Outcome none = Shadecheck(scratch, "");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, HasSubstr("error: a subcommand is required"));
}

TEST(Cli, HelpEndsWithTheExitCodes) {
  const TempFolder scratch;
  for (const std::string help : {"--help", "run --help", "grade --help"}) {
    const Outcome o = Shadecheck(scratch, help);
    EXPECT_EQ(o.exit_code, 0) << help;
    const std::size_t codes = o.out.rfind("Exit codes: 0 ");
    ASSERT_NE(codes, std::string::npos) << help << ":\n" << o.out;
    EXPECT_THAT(o.out.substr(codes), HasSubstr(", 2 bad input or usage")) << help;
    EXPECT_EQ(o.out.find('\n', codes), o.out.size() - 1) << help << ": not the last line";
  }
}

TEST(Cli, PassingRunPrintsOneLinePerCaseAndExitsZero) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "report";
  const Outcome o =
      Shadecheck(scratch, "run --filter 'ambient/basic' --report-dir " + Quote(report.string()));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("PASS  ambient/basic  over 0"));
  EXPECT_THAT(o.out, HasSubstr("\n1 passed, 0 failed\n"));
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  ASSERT_EQ(json["cases"].size(), 1u);
  EXPECT_EQ(json["cases"][0]["id"], "ambient/basic");
  EXPECT_EQ(json["cases"][0]["status"], "pass");
  EXPECT_THAT(json["environment"]["gl_version"].get<std::string>(), HasSubstr("Mesa"));
}

// Piped (as in CI logs) a run prints its case lines, the recap of what did not pass, the totals
// and where the reports are: no progress line, no terminal control characters.
TEST(Cli, APipedRunEndsWithTheRecapAndTheReportsWithoutAProgressLine) {
  const TempFolder scratch;
  std::string frag = Slurp(kProject / "shaders" / "directional.frag");
  const std::string clamped = "max(0.0, dot(Normal, LightDirection))";
  frag.replace(frag.find(clamped), clamped.size(), "dot(Normal, LightDirection)");
  scratch.Write("unclamped/directional.frag", frag);
  const fs::path report = scratch.root() / "report";
  const Outcome o =
      Shadecheck(scratch, "run --filter 'directional/backlit' --filter 'ambient/basic' --shaders " +
                              Quote((scratch.root() / "unclamped").string()) +
                              " --shaders shaders --report-dir " + Quote(report.string()));
  ASSERT_EQ(o.exit_code, 1) << o.out << o.err;
  EXPECT_EQ(o.out.find('\r'), std::string::npos);
  EXPECT_EQ(o.out.find('\x1b'), std::string::npos);
  const std::size_t recap =
      o.out.find("The following cases did not pass:\n  FAIL  directional/backlit  outside by ");
  ASSERT_NE(recap, std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("ambient/basic", recap), std::string::npos) << "a pass in the recap";
  EXPECT_THAT(o.out.substr(recap),
              HasSubstr("\n1 passed, 1 failed\nreport: " + (report / "report.json").string() +
                        "\nhtml report: " + (report / "report.html").string() + "\n"));
}

// On a terminal (a pseudo-terminal from script(1)) the progress line is drawn and erased in
// place, and the case lines stay.
TEST(Cli, OnATerminalARunDrawsItsProgressLineInPlace) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "report";
  const Outcome o = testing::RunShadecheckOnATerminal(
      "run --filter 'ambient/basic*' --report-dir " + Quote(report.string()));
  ASSERT_EQ(o.exit_code, 0) << o.out;
  const std::string& out = o.out;
  EXPECT_THAT(out,
              HasSubstr("\r\x1b[K[..............................] 0/1  0 passed, 0 failed  0:0"));
  EXPECT_THAT(out, HasSubstr("\r\x1b[KPASS  ambient/basic  over 0"));
  EXPECT_THAT(out, HasSubstr("\r\x1b[K[##############################] 1/1  1 passed, 0 failed  "));
  EXPECT_THAT(out, HasSubstr("\r\x1b[K1 passed, 0 failed"));
}

// On a terminal grade shows a bar while its workers run, then each failure with its feedback.
TEST(Cli, OnATerminalGradeShowsEachFailureAndItsFeedbackAfterTheBar) {
  const TempFolder scratch;
  std::string frag = Slurp(kProject / "shaders" / "directional.frag");
  const std::string clamped = "max(0.0, dot(Normal, LightDirection))";
  frag.replace(frag.find(clamped), clamped.size(), "dot(Normal, LightDirection)");
  const fs::path submission = scratch.Write("unclamped/directional.frag", frag).parent_path();
  const Outcome o = testing::RunShadecheckOnATerminal(
      "grade " + Quote(submission.string()) + " --filter 'directional/back*' --report-dir " +
      Quote((scratch.root() / "r").string()));
  EXPECT_EQ(o.exit_code, 1) << o.out;
  const std::size_t bar = o.out.find("] 2/2  1 passed, 1 failed  ");
  ASSERT_NE(bar, std::string::npos) << o.out;
  const std::string after = o.out.substr(bar);
  EXPECT_THAT(after, HasSubstr("\r\x1b[KFAIL    " + submission.string() +
                               "  directional/backlit  outside by "));
  EXPECT_THAT(after, HasSubstr("\n        explained: directional.frag:27: max(0.0, dot(Normal, "
                               "LightDirection)) behaves as dot(Normal, LightDirection) "));
  EXPECT_EQ(after.find("PASS"), std::string::npos) << "only the failures after the bar";
}

TEST(Cli, FailingShaderExitsOneAndWritesImages) {
  const TempFolder scratch;
  for (const auto& entry : fs::directory_iterator(kProject / "shaders")) {
    if (entry.is_regular_file())
      fs::copy_file(entry.path(), scratch.root() / entry.path().filename());
  }
  std::string frag = Slurp(kProject / "shaders" / "directional.frag");
  const std::string clamped = "max(0.0, dot(Normal, LightDirection))";
  frag.replace(frag.find(clamped), clamped.size(), "dot(Normal, LightDirection)");
  scratch.Write("directional.frag", frag);
  const fs::path report = scratch.root() / "report";
  const Outcome o = Shadecheck(scratch, "run --filter 'directional/backlit' --shaders " +
                                            Quote(scratch.root().string()) + " --report-dir " +
                                            Quote(report.string()));
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_THAT(o.out, HasSubstr("FAIL  directional/backlit  outside by "));
  EXPECT_THAT(o.out, HasSubstr("\n0 passed, 1 failed\n"));
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  EXPECT_EQ(json["cases"][0]["status"], "fail");
  for (const char* kind : {"expected", "actual", "heatmap"}) {
    EXPECT_TRUE(fs::exists(report / json["cases"][0]["images"][kind].get<std::string>())) << kind;
  }
}

TEST(Cli, CompileErrorIsReportedWithFileAndLine) {
  const TempFolder scratch;
  for (const auto& entry : fs::directory_iterator(kProject / "shaders")) {
    if (entry.is_regular_file())
      fs::copy_file(entry.path(), scratch.root() / entry.path().filename());
  }
  scratch.Write("ambient.frag",
                "#version 330 core\nout vec4 FragColor;\nvoid main() {\n"
                "  FragColor = vec4(1.0) +;\n}\n");
  const Outcome o = Shadecheck(scratch, "run --filter 'ambient/basic' --shaders " +
                                            Quote(scratch.root().string()) + " --report-dir " +
                                            Quote((scratch.root() / "r").string()));
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_THAT(o.out, HasSubstr("ERROR ambient/basic"));
  EXPECT_THAT(o.out, HasSubstr((scratch.root() / "ambient.frag").string() + ":4: error: "));
  EXPECT_THAT(o.out, HasSubstr("\n0 passed, 0 failed, 1 errors\n"));
}

TEST(Cli, UnknownKeyInACaseFileExitsTwoAndRunsNothing) {
  const TempFolder scratch;
  scratch.Write("cases/ambient/good.toml", "shader = \"ambient\"\n");
  scratch.Write("cases/ambient/x.toml", "shader = \"ambient\"\n[quad]\ncolour = \"red\"\n");
  const fs::path report = scratch.root() / "report";
  const Outcome o =
      Shadecheck(scratch, "run --cases " + Quote((scratch.root() / "cases").string()) +
                              " --report-dir " + Quote(report.string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, (scratch.root() / "cases/ambient/x.toml").string() +
                       ":3:1: unknown key 'colour' in [quad]\n");
  EXPECT_EQ(o.out, "");
  EXPECT_FALSE(fs::exists(report));
}

// Input built to crash the parser (toml++ recursing once per dotted part) or to slip past the
// loader is refused with its place, as any bad input: never a crash, never silence.
TEST(Cli, HostileCaseFilesExitTwoWithTheirPlace) {
  const TempFolder scratch;
  const fs::path cases = scratch.root() / "cases";
  std::string deep = "a";
  for (int i = 1; i < 40000; ++i) deep += ".a";
  const struct {
    std::string name;
    std::string text;  // empty: a symbolic link loop
    std::string said;
  } files[] = {
      {"deep.toml", "shader = \"ambient\"\n" + deep + " = 1\n",
       ":2:129: a dotted key of more than 64 parts"},
      {"huge.toml", "shader = \"ambient\"\n[quad]\nsize = [1e300, 1e300]\n",
       ":3:9: quad.size[0] must be at most 1e+19 in magnitude"},
      {"far.toml",
       "shader = \"ambient\"\n[camera]\nprojection = \"orthographic\"\nnear = 1e308\nfar = "
       "1.5e308\n",
       ":4:8: camera.near must be at most 1e+19 in magnitude"},
      {"loop.toml", "", ": a symbolic link loop"},
  };
  for (const auto& file : files) {
    fs::remove_all(cases);
    scratch.Write("cases/good.toml", "shader = \"ambient\"\n");
    if (file.text.empty()) {
      fs::create_symlink(file.name, cases / file.name);
    } else {
      scratch.Write("cases/" + file.name, file.text);
    }
    const std::string report = " --report-dir " + Quote((scratch.root() / "r").string());
    for (const std::string& command : {"run" + report, std::string("list")}) {
      const Outcome o = Shadecheck(scratch, command + " --cases " + Quote(cases.string()));
      EXPECT_EQ(o.exit_code, 2) << command << " " << file.name << ": " << o.err;
      EXPECT_THAT(o.err, HasSubstr((cases / file.name).string() + file.said)) << command;
    }
  }
}

TEST(Cli, ABindingOfAUniformTheShaderDoesNotDeclareExitsTwoAtItsLine) {
  // The stand-in: a constant of the shader bound as a uniform it does not have.
  const TempFolder scratch;
  const fs::path example = kProject / "examples" / "tutorial-phong";
  for (const auto& entry : fs::recursive_directory_iterator(example)) {
    if (!entry.is_regular_file()) continue;
    std::string text = Slurp(entry.path());
    if (entry.path().filename() == "tutorial_phong.toml") {
      text = testing::Replaced(text, "objectColor = [1.0, 0.5, 0.31]",
                               "objectColor = [1.0, 0.5, 0.31]\nspecularStrength = \"material.strength\"");
    }
    scratch.Write("suite/" + fs::relative(entry.path(), example).string(), text);
  }
  const Outcome o = Shadecheck(scratch, "run --suite " + Quote((scratch.root() / "suite").string()));
  EXPECT_EQ(o.exit_code, 2) << o.out;
  EXPECT_THAT(o.err, HasSubstr("suite/shaders/tutorial_phong.toml:19:1: [uniforms] binds "
                               "'specularStrength', which tutorial_phong.vs and tutorial_phong.fs "
                               "do not declare"));
  EXPECT_THAT(o.out, Not(HasSubstr("PASS")));
}

TEST(Cli, UnknownShaderExitsTwo) {
  const TempFolder scratch;
  scratch.Write("cases/x.toml", "shader = \"phong_typo\"\n");
  const Outcome o =
      Shadecheck(scratch, "run --cases " + Quote((scratch.root() / "cases").string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr((scratch.root() / "cases/x.toml").string() + ":1:"));
  EXPECT_THAT(o.err, HasSubstr("phong_typo"));
}

TEST(Cli, UnknownUniformExitsTwo) {
  const TempFolder scratch;
  scratch.Write("cases/x.toml", "shader = \"ambient\"\n[uniforms]\nAmbiant = [1, 1, 1, 1]\n");
  const Outcome o =
      Shadecheck(scratch, "run --cases " + Quote((scratch.root() / "cases").string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr((scratch.root() / "cases/x.toml").string() +
                               ":3:1: unknown uniform 'Ambiant'"));
}

TEST(Cli, FilterMatchingNothingExitsTwo) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "run --filter 'nothing/*'");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "error: no case matches --filter 'nothing/*'\n");
}

TEST(Cli, UsageErrorExitsTwo) {
  const TempFolder scratch;
  EXPECT_EQ(Shadecheck(scratch, "run --no-such-flag").exit_code, 2);
  EXPECT_EQ(Shadecheck(scratch, "").exit_code, 2);
  EXPECT_EQ(Shadecheck(scratch, "--help").exit_code, 0);
}

TEST(Cli, MissingShaderFolderExitsTwo) {
  const TempFolder scratch;
  const Outcome o =
      Shadecheck(scratch, "run --shaders " + Quote((scratch.root() / "nope").string()));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("no such shader folder"));
  EXPECT_THAT(o.out, Not(HasSubstr("PASS")));
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

// Selection as in ctest and gtest: --filter repeated selects any, --exclude removes; list shows
// exactly what run then runs.
// An empty value is no value: refused in one line, never read as the option left out (an empty
// --filter once ran every case).
TEST(Cli, EmptyValueOfAnyTextOptionIsBadInput) {
  const TempFolder scratch;
  const std::string one = " --filter ambient/basic";
  const std::string lecture = Quote((kProject / "shaders").string());
  for (const std::string& args : std::vector<std::string>{
           "run --filter ''", "run --exclude ''" + one, "run --cases ''" + one,
           "run --baseline ''" + one, "run --report-dir ''" + one, "run --shaders ''" + one,
           "run --suite ''" + one, "list --filter ''", "grade " + lecture + " --filter ''",
           "grade " + lecture + " --report-dir ''" + one, "grade ''" + one}) {
    const Outcome o = testing::RunShadecheckIn(scratch.root(), scratch.root(), args);
    EXPECT_EQ(o.exit_code, 2) << args;
    EXPECT_THAT(o.err, HasSubstr(": the value is empty; give one, or leave the option out\n"))
        << args;
    EXPECT_FALSE(fs::exists(scratch.root() / "shadecheck-report")) << args;
  }
}

TEST(Cli, ListAndRunSelectTheSameCasesWithRepeatedFiltersAndExcludes) {
  const TempFolder scratch;
  const std::string selection =
      "--filter 'ambient/*' --filter 'spot/[bc]*' --exclude '*/gradient*' --exclude 'spot/coarse'";
  const Outcome ids = Shadecheck(scratch, "list --ids " + selection);
  ASSERT_EQ(ids.exit_code, 0) << ids.err;
  std::vector<std::string> listed;
  std::istringstream lines(ids.out);
  for (std::string line; std::getline(lines, line);) listed.push_back(line);
  ASSERT_GT(listed.size(), 3u);
  bool spot = false;
  for (const std::string& id : listed) {
    EXPECT_TRUE(id.starts_with("ambient/") || id.starts_with("spot/b") || id.starts_with("spot/c"))
        << id;
    EXPECT_EQ(id.find("/gradient"), std::string::npos) << id;
    EXPECT_NE(id, "spot/coarse");
    spot = spot || id.starts_with("spot/");
  }
  EXPECT_TRUE(spot) << "the second --filter selected nothing";

  const fs::path report = scratch.root() / "r";
  const Outcome run =
      Shadecheck(scratch, "run " + selection + " --report-dir " + Quote(report.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  std::vector<std::string> ran;
  for (const auto& reported : json["cases"]) ran.push_back(reported["id"]);
  EXPECT_EQ(ran, listed);
}

TEST(Cli, ListJsonDescribesEveryCaseOfTheMarkdownListing) {
  const TempFolder scratch;
  const Outcome json = Shadecheck(scratch, "list --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json cases = nlohmann::json::parse(json.out);
  const Outcome markdown = Shadecheck(scratch, "list");
  ASSERT_EQ(markdown.exit_code, 0);
  EXPECT_THAT(markdown.out, HasSubstr("\n" + std::to_string(cases.size()) + " cases.\n"));
  int xfail = 0;
  for (const auto& c : cases) {
    const std::string id = c["id"];
    EXPECT_EQ(id.substr(0, id.find('/')), c["shader"].get<std::string>());
    EXPECT_TRUE(fs::exists(kProject / c["path"].get<std::string>())) << c["path"];
    const std::string expect = c["expect"];
    ASSERT_TRUE(expect == "pass" || expect == "xfail") << id << ": " << expect;
    EXPECT_EQ(c.contains("reason"), expect == "xfail") << id;
    xfail += expect == "xfail";
    EXPECT_THAT(markdown.out,
                HasSubstr("| `" + id + "` | " + (expect == "xfail" ? "xfail: " : "pass")));
  }
  EXPECT_GT(xfail, 0);
}

TEST(Cli, ListIdsAndJsonExcludeEachOtherAndAnEmptySelectionExitsTwo) {
  const TempFolder scratch;
  EXPECT_EQ(Shadecheck(scratch, "list --ids --json").exit_code, 2);
  const Outcome none = Shadecheck(scratch, "list --ids --filter 'ambient/*' --exclude 'ambient/*'");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.err, "error: --exclude 'ambient/*' leaves no case of --filter 'ambient/*'\n");
  EXPECT_EQ(none.out, "");
}

// A --filter takes one glob, so that grade's submission folders after it stay submissions.
TEST(Cli, GradeSubmissionsAfterAFilterAreNotTakenAsGlobs) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "r";
  const Outcome o = Shadecheck(scratch, "grade --report-dir " + Quote(report.string()) +
                                            " --filter 'ambient/basic' shaders");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  ASSERT_EQ(json["cases"].size(), 1u);
  EXPECT_EQ(json["cases"][0]["id"], "ambient/basic");
  EXPECT_EQ(json["cases"][0]["submission"], "shaders");
}

// grade --platform writes the platform's results file with the gradebook's score, one test per
// case, and the rubric's visibility.
TEST(Cli, GradePlatformFileHasTheGradebookScore) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "r";
  const fs::path results = scratch.root() / "results" / "results.json";
  const Outcome o = Shadecheck(scratch, "grade --report-dir " + Quote(report.string()) +
                                            " --filter 'ambient/*' --platform gradescope "
                                            "--platform-file " + Quote(results.string()) +
                                            " shaders");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  const auto json = nlohmann::json::parse(Slurp(results));
  const auto grades = nlohmann::json::parse(Slurp(report / "report.json"))["grades"];
  EXPECT_EQ(json["score"], grades[0]["score"]);
  const auto cases = nlohmann::json::parse(Slurp(report / "report.json"))["cases"];
  ASSERT_EQ(json["tests"].size(), cases.size());
  EXPECT_EQ(json["tests"][0]["name"], cases[0]["id"]);
  EXPECT_EQ(json["tests"][0]["status"], "passed");
  EXPECT_EQ(json["tests"][0]["visibility"], "visible");
}

// The rubric's [names], [visibility] and [images] reach the platform's file through grade: a
// wrong ambient shader fails both cases; the named one shows only its expected image, the hidden
// one neither its name nor any image.
TEST(Cli, GradePlatformFileShowsWhatTheRubricLetsStudentsSee) {
  const TempFolder scratch;
  for (const std::string name : {"basic", "gradient_alpha"}) {
    scratch.Write("cases/ambient/" + name + ".toml",
                  Slurp(kProject / "cases" / "ambient" / (name + ".toml")));
  }
  scratch.Write("cases/rubric.toml",
                "[points]\n\"ambient/*\" = 2\n[visibility]\n\"ambient/gradient_alpha\" = "
                "\"hidden\"\n[names]\n\"ambient/basic\" = 'Ambient \"basic\" ✓'\n"
                "[images]\n\"ambient/*\" = [\"expected\"]\n");
  scratch.Write("sub/ambient.vert", Slurp(kProject / "shaders" / "ambient.vert"));
  std::string frag = Slurp(kProject / "shaders" / "ambient.frag");
  frag.insert(frag.rfind('}'), "    FragColor.rgb *= 0.8;\n");
  scratch.Write("sub/ambient.frag", frag);
  const fs::path results = scratch.root() / "results.json";
  const Outcome o = Shadecheck(scratch, "grade --cases " + Quote((scratch.root() / "cases").string()) +
                                            " --report-dir " + Quote((scratch.root() / "r").string()) +
                                            " --platform prairielearn --platform-file " +
                                            Quote(results.string()) + " " +
                                            Quote((scratch.root() / "sub").string()));
  EXPECT_EQ(o.exit_code, 1) << o.err;
  const std::string text = Slurp(results);
  const auto json = nlohmann::json::parse(text);
  ASSERT_EQ(json["tests"].size(), 2u) << text.substr(0, 2000);
  EXPECT_EQ(json["tests"][0]["name"], "Ambient \"basic\" ✓");
  ASSERT_EQ(json["tests"][0]["images"].size(), 1u);
  EXPECT_EQ(json["tests"][0]["images"][0]["label"], "expected");
  EXPECT_EQ(json["tests"][1]["name"], "hidden case");
  EXPECT_FALSE(json["tests"][1].contains("images"));
  EXPECT_THAT(text, Not(HasSubstr("gradient_alpha")));
}

// A grade that stops before grading (here: two submissions for one platform job, then a case
// folder that does not load) still leaves a valid results file scoring 0 with the error in it.
TEST(Cli, GradePlatformFileIsWrittenWhenGradingStops) {
  const TempFolder scratch;
  const fs::path results = scratch.root() / "results.json";
  const Outcome two = Shadecheck(scratch, "grade --platform prairielearn --platform-file " +
                                              Quote(results.string()) + " shaders shaders/fixed");
  EXPECT_EQ(two.exit_code, 2) << two.err;
  auto json = nlohmann::json::parse(Slurp(results));
  EXPECT_EQ(json["gradable"], false);
  EXPECT_EQ(json["score"], 0.0);
  EXPECT_THAT(json["message"].get<std::string>(),
              HasSubstr("--platform grades one submission, not 2"));
  scratch.Write("bad/x.toml", "shader = \"nosuch\"\n");
  const Outcome bad = Shadecheck(scratch, "grade --platform gradescope --platform-file " +
                                              Quote(results.string()) + " --cases " +
                                              Quote((scratch.root() / "bad").string()) +
                                              " shaders");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  json = nlohmann::json::parse(Slurp(results));
  EXPECT_EQ(json["score"], 0.0);
  EXPECT_THAT(json["output"].get<std::string>(), HasSubstr("x.toml:1:10: unknown shader"));
}

// Every whole case file docs/cases.md shows (a toml block opening with `# cases/PATH.toml`) loads
// as it is written there, so that a user who copies one gets a case, not an error.
TEST(Cli, TheCaseFilesOfTheCaseDocLoad) {
  const TempFolder scratch;
  const std::string doc = Slurp(kProject / "docs" / "cases.md");
  int loaded = 0;
  for (std::size_t at = doc.find("```toml\n# cases/"); at != std::string::npos;
       at = doc.find("```toml\n# cases/", at + 1)) {
    const std::size_t begin = at + std::string("```toml\n").size();
    const std::size_t end = doc.find("```", begin);
    const std::string text = doc.substr(begin, end - begin);
    const std::string path = text.substr(2, text.find(".toml") + 5 - 2);  // after "# "
    const fs::path cases = scratch.root() / ("doc" + std::to_string(loaded));
    scratch.Write(
        fs::relative(cases / path.substr(std::string("cases/").size()), scratch.root()).string(),
        text);
    const Outcome o = Shadecheck(scratch, "list --ids --cases " + Quote(cases.string()));
    EXPECT_EQ(o.exit_code, 0) << path << ":\n" << o.err;
    const std::string id =
        path.substr(std::string("cases/").size(), path.size() - std::string("cases/").size() - 5);
    EXPECT_THAT(o.out, HasSubstr(id)) << path;
    ++loaded;
  }
  EXPECT_GE(loaded, 3) << "the doc's case files were not found: the test proves nothing";
}

TEST(Cli, SuiteDocIsTheOutputOfList) {
  // docs/suite.md is generated: regenerate it with `build/shadecheck list > docs/suite.md`.
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "list");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, Slurp(kProject / "docs" / "suite.md"))
      << "docs/suite.md is stale: run build/shadecheck list > docs/suite.md";
}

// A suite of one's own is listed in its own terms: its folders, no word of the lecture's defects
// or its corrected shaders, and its golden cases marked as such.
TEST(Cli, ListOfASuiteOfOnesOwnDescribesThatSuiteOnly) {
  const TempFolder scratch;
  const std::string suite = (kProject / "examples" / "golden-toon").string();
  const Outcome o = Shadecheck(scratch, "list --suite " + Quote(suite));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("`golden-toon`: shader files and their binding files (`NAME.toml`) "
                               "under `" + suite + "/shaders`, case files under `" + suite +
                               "/cases`.\n"));
  EXPECT_THAT(o.out, HasSubstr("| `toon/cap` | pass (golden: as recorded) | "));
  EXPECT_THAT(o.out, Not(HasSubstr("lecture")));
  EXPECT_THAT(o.out, Not(HasSubstr("shaders/fixed")));
  EXPECT_THAT(o.out, Not(HasSubstr("docs/suite.md")));
}

TEST(Cli, MutatePrintsTheScoreAndTheEquivalents) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "mutate --shader ambient --min-score 0.95");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("ambient: "));
  EXPECT_THAT(o.out, HasSubstr(" killed, "));
  EXPECT_THAT(o.out, HasSubstr(": score "));
}

TEST(Cli, MutatePerCasePrintsHowManyMutantsEachCaseFails) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "mutate --shader ambient --per-case");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, ::testing::StartsWith("ambient: mutants each case fails, of "));
  EXPECT_THAT(o.out, ::testing::ContainsRegex("\n +[1-9][0-9]*  ambient/basic\n"));
  EXPECT_THAT(o.out, ::testing::Not(HasSubstr("tests nothing")));
}

// The working folder ShadecheckInWork runs in, empty before it.
fs::path WorkOf(const TempFolder& scratch) { return scratch.root() / "work"; }

// `shadecheck ARGS` run in WorkOf(scratch), its stderr kept in `scratch`.
Outcome ShadecheckInWork(const TempFolder& scratch, const std::string& args) {
  fs::create_directories(WorkOf(scratch));
  return testing::RunShadecheckIn(WorkOf(scratch), scratch.root(), args);
}

TEST(Cli, MutateWritesNoFileWithoutAReportDir) {
  const TempFolder scratch;
  const Outcome o = ShadecheckInWork(scratch, "mutate --shader ambient");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::is_empty(WorkOf(scratch)));
  EXPECT_THAT(o.out, Not(HasSubstr("report: ")));
}

TEST(Cli, MutateReportDirWritesMutationJsonWithWhatItPrinted) {
  const TempFolder scratch;
  const Outcome o = ShadecheckInWork(scratch, "mutate --shader ambient --report-dir out/mutation");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, ::testing::EndsWith("\nreport: out/mutation/mutation.json\n"));
  const auto json =
      nlohmann::json::parse(Slurp(WorkOf(scratch) / "out" / "mutation" / "mutation.json"));
  EXPECT_EQ(json["schema_version"], 1);
  EXPECT_EQ(json["environment"]["backend"], "osmesa");
  ASSERT_EQ(json["shaders"].size(), 1u);
  const auto& ambient = json["shaders"][0];
  EXPECT_EQ(ambient["shader"], "ambient");
  // The counts are the summary line's, and every mutant is listed.
  const std::string summary =
      "ambient: " + std::to_string(ambient["counts"]["killed"].get<int>()) + " killed, " +
      std::to_string(ambient["counts"]["survived"].get<int>()) + " survived, ";
  EXPECT_THAT(o.out, ::testing::StartsWith(summary));
  int counted = 0;
  for (const auto& [status, count] : ambient["counts"].items()) counted += count.get<int>();
  EXPECT_EQ(ambient["mutants"].size(), static_cast<std::size_t>(counted));
  EXPECT_EQ(ambient["mutants"][0]["file"], "ambient.vert");  // the vertex stage's first
}

TEST(Cli, MutateReportDirThatCannotBeMadeExitsTwoBeforeTheCheckRuns) {
  const TempFolder scratch;
  fs::create_directories(WorkOf(scratch));
  std::ofstream(WorkOf(scratch) / "blocker") << "a file, not a folder";
  const Outcome o = ShadecheckInWork(scratch, "mutate --shader ambient --report-dir blocker/out");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("blocker/out"));
  EXPECT_EQ(o.out, "");
}

TEST(Cli, MutateHintsAtTheCaseAMutantEquivalentOnTheseCasesOnlyNeeds) {
  // The tutorial's cases with every camera at the origin looking down -z: dropping view changes
  // no image of theirs.
  const TempFolder scratch;
  const Outcome o = Shadecheck(
      scratch, "mutate --suite " + Quote((kProject / "examples" / "tutorial-phong").string()) +
                   " --cases " +
                   Quote((kProject / "tests" / "mutate" / "identity_view_cases").string()));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, ::testing::ContainsRegex(" [1-9][0-9]* equivalent on these cases only, "));
  EXPECT_THAT(o.out, HasSubstr("\n  equivalent on these cases only  tutorial_phong.vs:18:30  "
                               "drop-term  line 18: projection * view \u2192 projection\n"
                               "    add a case where view is not the identity (every case has "
                               "that): tutorial_phong/front with the camera turned ([camera] "
                               "target) tells this mutant from the shader\n"));
}

TEST(Cli, MutateUnknownShaderExitsTwo) {
  const TempFolder scratch;
  EXPECT_EQ(Shadecheck(scratch, "mutate --shader no_such_shader").exit_code, 2);
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

TEST(Cli, ExplainShowsTheBandsBesideTheShadersOutput) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "explain directional/head_on --pixel 32,32");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("coverage: covered"));
  EXPECT_THAT(o.out, HasSubstr("interpolated varyings (value, band):"));
  EXPECT_THAT(o.out, HasSubstr("  Shininess = float(32)"));
  EXPECT_THAT(o.out, HasSubstr("inside, margin"));
  EXPECT_THAT(o.out, HasSubstr("\nof which the arithmetic alone (the varyings without "
                               "interpolation and position error): r ["));
}

TEST(Cli, ExplainOfAnUndefinedPixelSaysSo) {
  const TempFolder scratch;
  const Outcome o =
      Shadecheck(scratch, "explain directional/hard/normalize_all_zero --pixel 32,32");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("pixel flags: undefined"));
}

TEST(Cli, ExplainRejectsABadPixelAndAnUnknownCase) {
  const TempFolder scratch;
  EXPECT_EQ(Shadecheck(scratch, "explain directional/head_on --pixel 32").exit_code, 2);
  EXPECT_EQ(Shadecheck(scratch, "explain directional/head_on --pixel 500,5").exit_code, 2);
  EXPECT_EQ(Shadecheck(scratch, "explain no/such_case --pixel 1,1").exit_code, 2);
}

TEST(Cli, RendererAndFrontendAreRecordedInTheReport) {
  const TempFolder scratch;
  const fs::path report = scratch.root() / "report";
  const Outcome o = Shadecheck(scratch,
                               "run --renderer egl --frontend both --filter 'ambient/*' "
                               "--report-dir " +
                                   Quote(report.string()));
  if (o.exit_code == 2 && o.err.find("render:") != std::string::npos) {
    GTEST_SKIP() << "EGL cannot create a context here: " << o.err;
  }
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_THAT(o.out, Not(HasSubstr("DISAGREE")));
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  EXPECT_EQ(json["environment"]["backend"], "egl");
  EXPECT_EQ(json["environment"]["frontend"], "spirv+glsl");
  EXPECT_EQ(json["summary"]["disagree"], 0);
}

TEST(Cli, UnknownRendererIsAUsageError) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "run --renderer vulkan");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--renderer"));
}

TEST(Cli, UnknownFrontendIsAUsageError) {
  const TempFolder scratch;
  const Outcome o = Shadecheck(scratch, "run --frontend hlsl");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--frontend"));
}

}  // namespace
}  // namespace shadecheck
