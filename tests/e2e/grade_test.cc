// `shadecheck grade` as a grader runs it, through real glslang and OSMesa: hostile submissions
// each get their status (or a clear error) and never stop the rest of the run.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/process.h"
#include "tests/support/report_folders.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using testing::ExpectSameReportFolders;
using ::testing::HasSubstr;
using testing::Outcome;
using testing::Process;
using testing::Quote;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
/// The directional cases the hostile tests run: two, so each test takes about a second.
constexpr std::string_view kDirectionalFilter = "directional/b*";
/// Short enough for ctest, long enough for a case on a loaded machine (ctest -j2 beside other
/// builds made 2 s time out lecture cases).
constexpr std::string_view kShortTimeout = "5";
/// Terms in a sum that glslang's recursive passes overflow the stack on.
constexpr int kStackBreakingTerms = 30000;
/// Floats of a local array Mesa allocates about 8 bytes each for when it loads the program:
/// twice the workers' 4 GiB address-space limit (with no limit it maps 8 GiB and goes on).
constexpr std::string_view kHugeArrayFloats = "1000000000";

std::string Lecture(const std::string& file) { return Slurp(kProject / "shaders" / file); }

// `text` with `from` replaced by `to` (which must be there).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

const std::string kFragColor = "    FragColor = vec4(rgb, Color.a);";

// The lecture's directional.frag with its last statement replaced by `body`.
std::string DirectionalWith(const std::string& body) {
  return Replace(Lecture("directional.frag"), kFragColor, body);
}

std::string EndlessLoop() {
  return DirectionalWith(
      "    float s = 0.0;\n"
      "    for (int i = 0; i < int(Strength * 1000.0) + 2000000000; i++) s = s * 0.5 + "
      "sin(s + float(i));\n"
      "    FragColor = vec4(rgb + s, Color.a);");
}

std::string StackBreaker() {
  std::string sum = "Strength";
  for (int i = 0; i < kStackBreakingTerms; ++i) sum += " + Strength";
  return DirectionalWith("    float t = " + sum + ";\n    FragColor = vec4(rgb + t, Color.a);");
}

std::string HugeArray() {
  const std::string n(kHugeArrayFloats);
  return DirectionalWith("    float big[" + n + "];\n" +
                         "    for (int i = 0; i < int(Strength) + 3; i++) big[i * 7919 % " + n +
                         "] = float(i);\n" + "    FragColor = vec4(rgb + big[int(Shininess) % " +
                         n + "] * 0.0, Color.a);");
}

std::string BinaryGarbage(std::size_t size) {
  std::mt19937 random(7);  // fixed seed: the same bytes every run
  std::string bytes(size, '\0');
  for (char& c : bytes) c = static_cast<char>(random() & 0xff);
  return bytes;
}

// A submission folder `name` under `scratch` holding `files`.
fs::path Submission(const TempFolder& scratch, const std::string& name,
                    const std::map<std::string, std::string>& files) {
  const fs::path folder = scratch.root() / name;
  fs::create_directories(folder);
  for (const auto& [file, text] : files) scratch.Write(name + "/" + file, text);
  return folder;
}

// A submission holding every lecture shader file.
fs::path LectureCopy(const TempFolder& scratch, const std::string& name) {
  const fs::path folder = scratch.root() / name;
  fs::create_directories(folder);
  for (const auto& entry : fs::directory_iterator(kProject / "shaders")) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".vert" || ext == ".frag")
      fs::copy_file(entry.path(), folder / entry.path().filename());
  }
  return folder;
}

struct Graded {
  Outcome outcome;
  nlohmann::json report;
  std::string gradebook;
};

Graded Grade(const TempFolder& scratch, const std::vector<fs::path>& submissions,
             const std::string& options) {
  std::string args = "grade";
  for (const fs::path& s : submissions) args += " " + Quote(s.string());
  const fs::path report = scratch.root() / "report";
  args += " --report-dir " + Quote(report.string()) + " " + options;
  Graded graded;
  graded.outcome = testing::RunShadecheck(scratch.root(), args);
  const std::string json = Slurp(report / "report.json");
  if (!json.empty()) graded.report = nlohmann::json::parse(json);
  graded.gradebook = Slurp(report / "gradebook.csv");
  return graded;
}

Graded GradeDirectional(const TempFolder& scratch, const std::vector<fs::path>& submissions,
                        const std::string& options = "") {
  return Grade(scratch, submissions,
               "--filter '" + std::string(kDirectionalFilter) + "' " + options);
}

// The report's entry for (submission, case id); null if there is none.
nlohmann::json CaseOf(const Graded& graded, const fs::path& submission, const std::string& id) {
  for (const nlohmann::json& c : graded.report["cases"]) {
    if (c["submission"] == submission.string() && c["id"] == id) return c;
  }
  ADD_FAILURE() << "no case " << id << " of " << submission;
  return nullptr;
}

std::string StatusOf(const Graded& graded, const fs::path& submission, const std::string& id) {
  const nlohmann::json c = CaseOf(graded, submission, id);
  return c.is_null() ? "" : c["status"].get<std::string>();
}

std::string MessageOf(const Graded& graded, const fs::path& submission, const std::string& id) {
  const nlohmann::json c = CaseOf(graded, submission, id);
  return c.is_null() || !c.contains("message") ? "" : c["message"].get<std::string>();
}

// A submission of the lecture's vertex shaders and, for each of its fragment shaders, one that
// writes `color` whatever the inputs.
fs::path ConstantColour(const TempFolder& scratch, const std::string& name,
                        const std::string& color) {
  const fs::path folder = LectureCopy(scratch, name);
  for (const auto& entry : fs::directory_iterator(kProject / "shaders")) {
    if (entry.path().extension() != ".frag") continue;
    scratch.Write(name + "/" + entry.path().filename().string(),
                  "#version 330 core\nout vec4 FragColor;\nvoid main() { FragColor = " + color +
                      "; }\n");
  }
  return folder;
}

TEST(Grade, AConstantColourScoresNothingOnAnyShader) {
  // Output the shader does not control earns nothing: no case passes a shader that ignores its
  // inputs, no case whose every pixel is undefined carries points, and the lecture-defect cases
  // (xfail under run) are judged by the accepted formulas, which a constant colour matches none of.
  const TempFolder scratch;
  const fs::path magenta = ConstantColour(scratch, "magenta", "vec4(1.0, 0.0, 1.0, 1.0)");
  const fs::path grey = ConstantColour(scratch, "grey", "vec4(0.5)");
  const Graded g = Grade(scratch, {magenta, grey}, "--no-feedback");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  ASSERT_TRUE(g.report.contains("cases")) << g.outcome.err;
  std::size_t cases = 0;
  for (const nlohmann::json& c : g.report["cases"]) {
    if (!c.contains("points")) continue;  // informational (points = 0): in no score
    ++cases;
    EXPECT_NE(c["status"], "pass") << c["submission"] << " " << c["id"];
  }
  EXPECT_GT(cases, 600u);
  ASSERT_EQ(g.report["grades"].size(), 2u);
  for (const nlohmann::json& grade : g.report["grades"]) {
    EXPECT_EQ(grade["score"], 0) << grade["submission"];
    EXPECT_EQ(grade["possible"], 100) << grade["submission"];
  }
}

TEST(Grade, LectureCopyPassesAndExitsZero) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = GradeDirectional(scratch, {good});
  EXPECT_EQ(g.outcome.exit_code, 0) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
  EXPECT_THAT(g.outcome.out, HasSubstr("\n2 passed, 0 failed\n"));
  EXPECT_THAT(g.gradebook, HasSubstr(good.string() + ",10,10,2,0,0,0,0,0,0\r\n"));
  EXPECT_EQ(g.report["grades"][0]["score"], 10);
}

TEST(Grade, SyntaxErrorIsErrorAtTheSubmissionsLine) {
  const TempFolder scratch;
  const fs::path bad = Submission(
      scratch, "syntax",
      {{"directional.frag",
        Replace(Lecture("directional.frag"), "float diffuse = max", "float diffuse = max(")}});
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = GradeDirectional(scratch, {bad, good});
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, bad, "directional/backlit"), "error");
  EXPECT_THAT(MessageOf(g, bad, "directional/backlit"),
              HasSubstr((bad / "directional.frag").string() + ":27: error: "));
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
}

TEST(Grade, EndlessLoopTimesOutAndTheRunGoesOn) {
  const TempFolder scratch;
  const fs::path loop = Submission(scratch, "loop", {{"directional.frag", EndlessLoop()}});
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g =
      GradeDirectional(scratch, {loop, good}, "--timeout " + std::string(kShortTimeout));
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, loop, "directional/back_facing"), "timeout");
  EXPECT_THAT(MessageOf(g, loop, "directional/back_facing"),
              HasSubstr("did not finish within 5 s"));
  EXPECT_EQ(StatusOf(g, loop, "directional/backlit"), "timeout");
  EXPECT_EQ(StatusOf(g, good, "directional/back_facing"), "pass");
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
}

TEST(Grade, ToolchainCrashIsCrashNamingTheSignal) {
  const TempFolder scratch;
  const fs::path crash = Submission(scratch, "crash", {{"directional.frag", StackBreaker()}});
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = GradeDirectional(scratch, {crash, good});
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, crash, "directional/back_facing"), "crash");
  EXPECT_THAT(MessageOf(g, crash, "directional/back_facing"), HasSubstr("died of SIGSEGV"));
  EXPECT_EQ(StatusOf(g, crash, "directional/backlit"), "crash");
  EXPECT_EQ(MessageOf(g, crash, "directional/backlit"),
            "not run: directional/back_facing of the same shader crashed");
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
}

TEST(Grade, AllocationBeyondTheAddressSpaceLimitIsCrashSayingSo) {
  const TempFolder scratch;
  const fs::path hog = LectureCopy(scratch, "hog");
  scratch.Write("hog/directional.frag", HugeArray());
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = Grade(scratch, {hog, good}, "--filter '*/back_facing'");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, hog, "directional/back_facing"), "crash");
  EXPECT_THAT(MessageOf(g, hog, "directional/back_facing"),
              HasSubstr("(it said: error: out of memory: an allocation failed under the worker's "
                        "address-space limit of 4 GiB)"));
  // Its other shaders go on in a fresh worker, and the next submission is graded as ever.
  EXPECT_EQ(StatusOf(g, hog, "point/back_facing"), "pass");
  EXPECT_EQ(StatusOf(g, good, "directional/back_facing"), "pass");
  EXPECT_EQ(g.report["grades"].size(), 2u);
}

TEST(Grade, NanOutputFails) {
  const TempFolder scratch;
  const fs::path nan = Submission(
      scratch, "nan",
      {{"directional.frag",
        DirectionalWith("    FragColor = vec4(rgb * (0.0 / (Strength - Strength)), Color.a);")}});
  const Graded g = GradeDirectional(scratch, {nan});
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  const nlohmann::json c = CaseOf(g, nan, "directional/backlit");
  EXPECT_EQ(c["status"], "fail");
  EXPECT_GT(c["metrics"]["non_finite"].get<int>(), 0);
}

TEST(Grade, CasesOfShadersWithoutFilesAreMissing) {
  const TempFolder scratch;
  const fs::path partial = Submission(scratch, "partial", {{"point.frag", Lecture("point.frag")}});
  const Graded g = Grade(scratch, {partial}, "--filter '*/back_facing'");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, partial, "point/back_facing"), "pass");  // point.vert: the lecture's
  EXPECT_EQ(StatusOf(g, partial, "directional/back_facing"), "missing");
  EXPECT_THAT(MessageOf(g, partial, "directional/back_facing"),
              HasSubstr("neither directional.vert nor directional.frag"));
}

TEST(Grade, EmptyFileIsError) {
  const TempFolder scratch;
  const fs::path empty = Submission(scratch, "empty", {{"directional.frag", ""}});
  const Graded g = GradeDirectional(scratch, {empty});
  EXPECT_EQ(StatusOf(g, empty, "directional/backlit"), "error");
  EXPECT_THAT(MessageOf(g, empty, "directional/backlit"),
              HasSubstr((empty / "directional.frag").string() + ": error: "));
}

TEST(Grade, BinaryGarbageIsErrorAtLineOne) {
  const TempFolder scratch;
  const fs::path garbage =
      Submission(scratch, "garbage", {{"directional.frag", BinaryGarbage(4096)}});
  const Graded g = GradeDirectional(scratch, {garbage});
  EXPECT_EQ(StatusOf(g, garbage, "directional/backlit"), "error");
  EXPECT_THAT(MessageOf(g, garbage, "directional/backlit"),
              HasSubstr((garbage / "directional.frag").string() + ":1: error: "));
}

TEST(Grade, TenMegabyteFileIsGradedLikeAnyOther) {
  const TempFolder scratch;
  std::string padding;
  const std::string line = "    // " + std::string(72, '.') + "\n";
  while (padding.size() < (std::size_t{10} << 20)) padding += line;
  const fs::path big = Submission(
      scratch, "big",
      {{"directional.frag",
        Replace(Lecture("directional.frag"), "void main() {", "void main() {\n" + padding)}});
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = GradeDirectional(scratch, {big, good});
  EXPECT_EQ(StatusOf(g, big, "directional/backlit"), "pass");
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
}

TEST(Grade, UniformOfWrongTypeIsErrorAtTheSubmissionsDeclaration) {
  const TempFolder scratch;
  std::string frag =
      Replace(Lecture("directional.frag"), "uniform float Shininess;", "uniform int Shininess;");
  frag = Replace(frag, "pow(specular, Shininess)", "pow(specular, float(Shininess))");
  const fs::path typed = Submission(scratch, "typed", {{"directional.frag", frag}});
  const Graded g = GradeDirectional(scratch, {typed});
  EXPECT_EQ(StatusOf(g, typed, "directional/backlit"), "error");
  EXPECT_THAT(MessageOf(g, typed, "directional/backlit"),
              HasSubstr((typed / "directional.frag").string() +
                        ":13: error: shaders/directional.toml:18:1: uniform 'Shininess' (int)"));
}

TEST(Grade, RequiredUniformMissingIsErrorNamingIt) {
  const TempFolder scratch;
  const fs::path fixed_light = Submission(
      scratch, "fixed_light",
      {{"directional.frag", Replace(Lecture("directional.frag"), "uniform vec3 LightDirection;",
                                    "const vec3 LightDirection = vec3(0.0, 0.0, 1.0);")}});
  const Graded g = GradeDirectional(scratch, {fixed_light});
  EXPECT_EQ(StatusOf(g, fixed_light, "directional/backlit"), "error");
  EXPECT_THAT(MessageOf(g, fixed_light, "directional/backlit"),
              HasSubstr((fixed_light / "directional.frag").string() +
                        ": error: no uniform 'LightDirection' (vec3), which the lecture's "
                        "directional shader has"));
}

TEST(Grade, PathWithSpacesIsGradedAndReportedAsGiven) {
  const TempFolder scratch;
  const fs::path spaced = LectureCopy(scratch, "with  space, and comma");
  const Graded g = GradeDirectional(scratch, {spaced});
  EXPECT_EQ(g.outcome.exit_code, 0) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, spaced, "directional/backlit"), "pass");
  EXPECT_THAT(g.gradebook, HasSubstr("\"" + spaced.string() + "\",10,10,"));
}

TEST(Grade, MissingFolderIsReportedAndTheRestIsGraded) {
  const TempFolder scratch;
  const fs::path nowhere = scratch.root() / "nowhere";
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = GradeDirectional(scratch, {nowhere, good});
  EXPECT_EQ(g.outcome.exit_code, 1);
  EXPECT_THAT(g.outcome.err,
              HasSubstr("error: " + nowhere.string() + ": no such submission folder"));
  EXPECT_EQ(StatusOf(g, nowhere, "directional/backlit"), "missing");
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
  EXPECT_THAT(g.gradebook, HasSubstr(nowhere.string() + ",0,10,0,0,0,0,0,0,2\r\n"));
}

TEST(Grade, BadRubricIsAnErrorAtItsLine) {
  const TempFolder scratch;
  const fs::path cases = scratch.root() / "cases";
  fs::create_directories(cases / "directional");
  fs::copy_file(kProject / "cases" / "directional" / "backlit.toml",
                cases / "directional" / "backlit.toml");
  scratch.Write("cases/rubric.toml", "[points]\n\"directional/*\" = 4\n\"spot/*\" = 1\n");
  const Graded g =
      Grade(scratch, {LectureCopy(scratch, "good")}, "--cases " + Quote(cases.string()));
  EXPECT_EQ(g.outcome.exit_code, 2);
  EXPECT_THAT(g.outcome.err,
              HasSubstr((cases / "rubric.toml").string() + ":3:1: 'spot/*' matches no case"));
}

// A class of 30: lecture copies, the corrected shaders, mutants, partial and hostile submissions,
// graded on a case folder of three cases (two directional, one point) with its own rubric.
TEST(Grade, ClassOfThirtyGetsEveryStatusScoreAndGradebookRow) {
  const TempFolder scratch;
  const fs::path cases = scratch.root() / "cases";
  for (const std::string c : {"directional/backlit", "directional/head_on", "point/near"}) {
    fs::create_directories((cases / c).parent_path());
    fs::copy_file(kProject / "cases" / (c + ".toml"), cases / (c + ".toml"));
  }
  scratch.Write("cases/rubric.toml", "[points]\n\"directional/*\" = 6\n\"point/*\" = 4\n");

  std::vector<fs::path> lecture;
  for (int i = 1; i <= 13; ++i)
    lecture.push_back(LectureCopy(scratch, "student" + std::to_string(i)));
  const fs::path fixed = LectureCopy(scratch, "fixed");
  for (const auto& entry : fs::directory_iterator(kProject / "shaders" / "fixed")) {
    fs::copy_file(entry.path(), fixed / entry.path().filename(),
                  fs::copy_options::overwrite_existing);
  }
  const auto mutant = [&](const std::string& name, const std::string& file, const std::string& from,
                          const std::string& to) {
    const fs::path folder = LectureCopy(scratch, name);
    scratch.Write(name + "/" + file, Replace(Lecture(file), from, to));
    return folder;
  };
  const std::string clamped = "max(0.0, dot(Normal, LightDirection))";
  const fs::path unclamped =
      mutant("unclamped", "directional.frag", clamped, "dot(Normal, LightDirection)");
  const fs::path reversed =
      mutant("reversed", "directional.frag", clamped, "max(0.0, dot(Normal, -LightDirection))");
  const fs::path no_specular =
      mutant("no_specular", "directional.frag", "LightColor * specular * Strength", "vec3(0.0)");
  const std::string point = Lecture("point.frag");
  const std::size_t from = point.find("    float attenuation = 1.0 /");
  const std::size_t to =
      point.find("lightDistance);", from) + std::string("lightDistance);").size();
  const fs::path no_attenuation = LectureCopy(scratch, "no_attenuation");
  scratch.Write("no_attenuation/point.frag",
                point.substr(0, from) + "    float attenuation = 1.0;" + point.substr(to));
  const fs::path only_directional = Submission(scratch, "only_directional",
                                               {{"directional.frag", Lecture("directional.frag")},
                                                {"directional.vert", Lecture("directional.vert")}});
  const fs::path only_point =
      Submission(scratch, "only_point", {{"point.vert", Lecture("point.vert")}});
  std::string typed_frag =
      Replace(Lecture("directional.frag"), "uniform float Shininess;", "uniform int Shininess;");
  typed_frag = Replace(typed_frag, "pow(specular, Shininess)", "pow(specular, float(Shininess))");
  const std::map<std::string, std::string> kHostile = {
      {"syntax",
       Replace(Lecture("directional.frag"), "float diffuse = max", "float diffuse = max(")},
      {"loop", EndlessLoop()},
      {"crash", StackBreaker()},
      {"nan",
       DirectionalWith("    FragColor = vec4(rgb * (0.0 / (Strength - Strength)), Color.a);")},
      {"empty", ""},
      {"garbage", BinaryGarbage(4096)},
      {"typed", typed_frag},
  };
  std::map<std::string, fs::path> hostile;
  for (const auto& [name, text] : kHostile) {
    hostile[name] = LectureCopy(scratch, name);
    scratch.Write(name + "/directional.frag", text);
  }
  std::string padding;
  while (padding.size() < (std::size_t{10} << 20))
    padding += "    // " + std::string(72, '.') + "\n";
  const fs::path big = LectureCopy(scratch, "big");
  scratch.Write("big/directional.frag",
                Replace(Lecture("directional.frag"), "void main() {", "void main() {\n" + padding));
  const fs::path spaced = LectureCopy(scratch, "with space");
  const fs::path nowhere = scratch.root() / "nowhere";

  std::vector<fs::path> all = lecture;
  for (const fs::path& p : {fixed, unclamped, reversed, no_specular, no_attenuation,
                            only_directional, only_point, big, spaced, nowhere}) {
    all.push_back(p);
  }
  for (const auto& [name, folder] : hostile) all.push_back(folder);
  ASSERT_EQ(all.size(), 30u);

  const Graded g =
      Grade(scratch, all,
            "--cases " + Quote(cases.string()) + " -j 2 --timeout " + std::string(kShortTimeout));
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  ASSERT_EQ(g.report["cases"].size(), 90u);
  ASSERT_EQ(g.report["grades"].size(), 30u);

  const std::vector<std::string> kIds = {"directional/backlit", "directional/head_on",
                                         "point/near"};
  const auto expect_statuses = [&](const fs::path& s, const std::vector<std::string>& statuses) {
    for (std::size_t i = 0; i < kIds.size(); ++i) {
      EXPECT_EQ(StatusOf(g, s, kIds[i]), statuses[i]) << s << " " << kIds[i];
    }
  };
  const auto expect_row = [&](const fs::path& s, const std::string& row) {
    EXPECT_THAT(g.gradebook, HasSubstr("\n" + s.string() + "," + row + "\r\n")) << s;
  };
  for (const fs::path& s : lecture) {
    expect_statuses(s, {"pass", "pass", "pass"});
    expect_row(s, "10,10,3,0,0,0,0,0,0");
  }
  expect_statuses(spaced, {"pass", "pass", "pass"});
  expect_statuses(big, {"pass", "pass", "pass"});
  // The corrected shader gates its specular (defect 4): it passes by the fixed formula.
  EXPECT_EQ(StatusOf(g, fixed, "directional/backlit"), "pass");
  EXPECT_THAT(MessageOf(g, fixed, "directional/backlit"),
              HasSubstr("matches the lecture's formula corrected (gate_specular"));
  expect_statuses(unclamped, {"fail", "pass", "pass"});
  EXPECT_THAT(MessageOf(g, unclamped, "directional/backlit"),
              HasSubstr("the reference without max(0, N·L) on the diffuse term matches"));
  expect_statuses(reversed, {"fail", "fail", "pass"});
  EXPECT_THAT(MessageOf(g, reversed, "directional/head_on"),
              HasSubstr("the reference with the light vector reversed matches"));
  expect_row(reversed, "4,10,1,0,2,0,0,0,0");
  expect_statuses(no_specular, {"fail", "fail", "pass"});
  EXPECT_THAT(MessageOf(g, no_specular, "directional/head_on"),
              HasSubstr("the reference without the specular term matches"));
  expect_statuses(no_attenuation, {"pass", "pass", "fail"});
  EXPECT_THAT(MessageOf(g, no_attenuation, "point/near"),
              HasSubstr("the reference without attenuation matches"));
  expect_row(no_attenuation, "6,10,2,0,1,0,0,0,0");
  expect_statuses(only_directional, {"pass", "pass", "missing"});
  expect_row(only_directional, "6,10,2,0,0,0,0,0,1");
  expect_statuses(only_point, {"missing", "missing", "pass"});
  expect_row(only_point, "4,10,1,0,0,0,0,0,2");
  expect_statuses(nowhere, {"missing", "missing", "missing"});
  expect_row(nowhere, "0,10,0,0,0,0,0,0,3");
  expect_statuses(hostile["syntax"], {"error", "error", "pass"});
  expect_statuses(hostile["loop"], {"timeout", "timeout", "pass"});
  expect_row(hostile["loop"], "4,10,1,0,0,0,2,0,0");
  expect_statuses(hostile["crash"], {"crash", "crash", "pass"});
  expect_row(hostile["crash"], "4,10,1,0,0,0,0,2,0");
  expect_statuses(hostile["nan"], {"fail", "fail", "pass"});
  expect_statuses(hostile["empty"], {"error", "error", "pass"});
  expect_statuses(hostile["garbage"], {"error", "error", "pass"});
  expect_statuses(hostile["typed"], {"error", "error", "pass"});
  EXPECT_THAT(g.outcome.out, HasSubstr("score " + nowhere.string() + ": 0 / 10"));
}

// A small class for the shard and resume tests: a pass, a fail with images and feedback, a compile
// error, a submission lacking the directional files and a folder that does not exist.
std::vector<fs::path> SmallClass(const TempFolder& scratch) {
  const fs::path unclamped = LectureCopy(scratch, "unclamped");
  scratch.Write("unclamped/directional.frag",
                Replace(Lecture("directional.frag"), "max(0.0, dot(Normal, LightDirection))",
                        "dot(Normal, LightDirection)"));
  const fs::path syntax = Submission(
      scratch, "syntax",
      {{"directional.frag",
        Replace(Lecture("directional.frag"), "float diffuse = max", "float diffuse = max(")}});
  const fs::path only_point =
      Submission(scratch, "only_point", {{"point.vert", Lecture("point.vert")}});
  return {LectureCopy(scratch, "good"), unclamped, syntax, only_point, scratch.root() / "nowhere"};
}

// `grade` of `submissions` into `report` with `options`, as the argument list Process takes.
std::vector<std::string> GradeArgs(const std::vector<fs::path>& submissions, const fs::path& report,
                                   const std::vector<std::string>& options) {
  std::vector<std::string> args = {"grade"};
  for (const fs::path& s : submissions) args.push_back(s.string());
  args.insert(args.end(), {"--report-dir", report.string()});
  args.insert(args.end(), options.begin(), options.end());
  return args;
}

std::string ShellArgs(const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& arg : args) line += " " + Quote(arg);
  return line;
}

// The closing `N passed, N failed, ...` line of grade's output (the one before `report:`).
std::string TotalsLine(const std::string& out) {
  const std::size_t report = out.find("\nreport: ");
  if (report == std::string::npos) return "(no totals line)";
  const std::size_t begin = out.rfind('\n', report - 1);
  return out.substr(begin + 1, report - begin - 1);
}

TEST(Grade, ThreeShardProcessesMergeIntoTheSingleGradeRunsReport) {
  const TempFolder scratch;
  const std::vector<fs::path> submissions = SmallClass(scratch);
  const std::vector<std::string> filter = {"--filter", std::string(kDirectionalFilter)};
  const fs::path whole = scratch.root() / "whole";
  const Outcome single =
      testing::RunShadecheck(scratch.root(), ShellArgs(GradeArgs(submissions, whole, filter)));
  ASSERT_EQ(single.exit_code, 1) << single.err;
  ASSERT_EQ(nlohmann::json::parse(Slurp(whole / "report.json"))["cases"].size(), 10u);

  // The three ways of naming a shard, each in its own process, all at once.
  const fs::path s0 = scratch.root() / "s0", s1 = scratch.root() / "s1", s2 = scratch.root() / "s2";
  std::vector<std::string> shard0 = filter;
  shard0.insert(shard0.end(), {"--shard", "0/3"});
  std::vector<std::string> shard2 = filter;
  shard2.insert(shard2.end(), {"--shard", "3"});
  Process p0(GradeArgs(submissions, s0, shard0), scratch.root() / "o0", scratch.root() / "e0");
  Process p1(GradeArgs(submissions, s1, filter), scratch.root() / "o1", scratch.root() / "e1",
             {"GTEST_SHARD_INDEX=1", "GTEST_TOTAL_SHARDS=3"});
  Process p2(GradeArgs(submissions, s2, shard2), scratch.root() / "o2", scratch.root() / "e2",
             {"JOB_COMPLETION_INDEX=2"});
  EXPECT_EQ(p0.Wait(), 1) << Slurp(scratch.root() / "e0");
  EXPECT_EQ(p1.Wait(), 1) << Slurp(scratch.root() / "e1");
  EXPECT_EQ(p2.Wait(), 1) << Slurp(scratch.root() / "e2");
  const auto shard1 = nlohmann::json::parse(Slurp(s1 / "report.json"));
  EXPECT_EQ(shard1["shard"]["index"], 1);
  EXPECT_EQ(shard1["shard"]["total"], 3);
  EXPECT_EQ(shard1["cases"].size(), 3u);  // pairs 1, 4 and 7 of 10
  EXPECT_THAT(Slurp(scratch.root() / "o1"), HasSubstr(" (shard 1/3)\n"));

  const fs::path merged = scratch.root() / "merged";
  const Outcome o = testing::RunShadecheck(
      scratch.root(), "merge " + Quote((s2 / "report.json").string()) + " " + Quote(s0.string()) +
                          " " + Quote(s1.string()) + " --report-dir " + Quote(merged.string()));
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_THAT(o.out, HasSubstr("merged 3 reports: " + TotalsLine(single.out) + "\n"));
  ExpectSameReportFolders(whole, merged);
}

TEST(Grade, BadShardIsBadInput) {
  const TempFolder scratch;
  const Graded g = GradeDirectional(scratch, {LectureCopy(scratch, "good")}, "--shard 2/2");
  EXPECT_EQ(g.outcome.exit_code, 2);
  EXPECT_EQ(g.outcome.err,
            "error: --shard '2/2': the index must be below the total (shards count from 0)\n");
}

// The journal lines (header included) to wait for before killing the grade run: past the 102
// missing cases journaled at its start, and about halfway through the 153 that run.
constexpr int kLinesBeforeKill = 180;
// How long a run may take to reach them before the test gives up (a hang, not a timing check).
constexpr auto kGiveUpAfter = std::chrono::seconds(120);
// Every directional case: 51 per submission, 255 pairs for the small class.
constexpr std::string_view kResumeFilter = "directional/*";

int CountLines(const fs::path& file) {
  const std::string text = Slurp(file);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Grade, ResumeAfterSigkillGivesTheUninterruptedReport) {
  const TempFolder scratch;
  const std::vector<fs::path> submissions = SmallClass(scratch);
  const std::vector<std::string> options = {"--filter", std::string(kResumeFilter)};
  const fs::path whole = scratch.root() / "whole";
  const fs::path cut = scratch.root() / "cut";
  ASSERT_EQ(
      testing::RunShadecheck(scratch.root(), ShellArgs(GradeArgs(submissions, whole, options)))
          .exit_code,
      1);
  const int total = nlohmann::json::parse(Slurp(whole / "report.json"))["summary"]["total"];
  ASSERT_EQ(total, 255);

  {
    Process run(GradeArgs(submissions, cut, options), scratch.root() / "out.txt",
                scratch.root() / "err.txt");
    const auto give_up = std::chrono::steady_clock::now() + kGiveUpAfter;
    while (CountLines(cut / "journal.jsonl") < kLinesBeforeKill &&
           std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    run.Signal(SIGKILL);
    EXPECT_EQ(run.Wait(), 128 + SIGKILL);
  }
  EXPECT_FALSE(fs::exists(cut / "report.json"));
  const int journaled = CountLines(cut / "journal.jsonl") - 1;
  ASSERT_GE(journaled, kLinesBeforeKill - 1);
  ASSERT_LT(journaled, total) << "the run ended before it was killed: the test proves nothing";
  // Images are written as each case finishes: every journaled case's are there already.
  int with_images = 0;
  std::ifstream journal(cut / "journal.jsonl");
  std::string line;
  std::getline(journal, line);  // the header
  while (std::getline(journal, line)) {
    const nlohmann::json c = nlohmann::json::parse(line);
    if (!c.contains("images")) continue;
    ++with_images;
    for (const auto& [kind, path] : c["images"].items()) {
      EXPECT_TRUE(fs::exists(cut / path.get<std::string>())) << path;
    }
  }

  // The kill lands among unclamped's cases (graded after good's 32), whose backlit fails.
  EXPECT_GT(with_images, 0);

  std::vector<std::string> resume = options;
  resume.push_back("--resume");
  const Outcome resumed =
      testing::RunShadecheck(scratch.root(), ShellArgs(GradeArgs(submissions, cut, resume)));
  EXPECT_EQ(resumed.exit_code, 1) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("resuming: " + std::to_string(journaled) + " of " +
                                     std::to_string(total) + " cases from the journal"));
  ExpectSameReportFolders(whole, cut);
}

TEST(Grade, ResumeWithOtherSubmissionsIsBadInput) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  const fs::path other = LectureCopy(scratch, "other");
  ASSERT_EQ(GradeDirectional(scratch, {good}).outcome.exit_code, 0);
  const Graded g = GradeDirectional(scratch, {other}, "--resume");
  EXPECT_EQ(g.outcome.exit_code, 2);
  EXPECT_THAT(g.outcome.err, HasSubstr("journal.jsonl: case '" + good.string() +
                                       "/directional/back_facing' is not part of this run"));
}

TEST(Grade, SubmissionGivenTwiceIsBadInput) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = GradeDirectional(scratch, {good, good});
  EXPECT_EQ(g.outcome.exit_code, 2);
  EXPECT_EQ(g.outcome.err, "error: " + good.string() + ": submission given twice\n");
}

}  // namespace
}  // namespace shadecheck
