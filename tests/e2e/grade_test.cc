// `shadecheck grade` as a grader runs it, through real glslang and OSMesa: hostile submissions
// each get their status (or a clear error) and never stop the rest of the run.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>
#include <map>
#include <regex>
#include <sstream>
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
using ::testing::Not;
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

// A loop that does not end within any timeout, entered where `condition` holds (a GLSL bool
// expression). llvmpipe stops a shader's loops after 65535 iterations per invocation (measured:
// two billion iterations, nested or eight loops in a row, draw a 64 x 64 case in 0.8 s), so each
// iteration does 32 sines: about 25 s a case.
std::string EndlessLoopWhere(const std::string& condition) {
  std::string body;
  for (int k = 0; k < 32; ++k)
    body += " s = sin(s * " + std::to_string(1.0 + k / 64.0) + " + float(i));";
  const std::string loop =
      "for (int i = 0; i < int(Strength * 1000.0) + 2000000000; i++) {" + body + " }";
  return DirectionalWith("    float s = 0.0;\n    if (" + condition + ") { " + loop +
                         " }\n    FragColor = vec4(rgb + s, Color.a);");
}

std::string EndlessLoop() { return EndlessLoopWhere("true"); }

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
             const std::string& options, const std::string& env = "") {
  std::string args = "grade";
  for (const fs::path& s : submissions) args += " " + Quote(s.string());
  const fs::path report = scratch.root() / "report";
  args += " --report-dir " + Quote(report.string()) + " " + options;
  Graded graded;
  graded.outcome = testing::RunShadecheck(scratch.root(), args, env);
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
    scratch.Write(
        name + "/" + entry.path().filename().string(),
        "#version 330 core\nout vec4 FragColor;\nvoid main() { FragColor = " + color + "; }\n");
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
  EXPECT_THAT(g.gradebook, HasSubstr(good.string() + ",10,10,2,0,0,0,0,0,0,\r\n"));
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
  // Run in a fresh worker, it times out on its own account.
  EXPECT_EQ(StatusOf(g, loop, "directional/backlit"), "timeout");
  EXPECT_THAT(MessageOf(g, loop, "directional/backlit"), HasSubstr("did not finish within 5 s"));
  EXPECT_EQ(StatusOf(g, good, "directional/back_facing"), "pass");
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
}

// A shader that loops only in back_facing's scene (shininess 1; backlit's is 4), as one slow on
// a single large case would: that case alone is charged, and the shader's next case passes.
TEST(Grade, ASceneTheShaderIsSlowOnTimesOutAloneAndItsOtherCasesPass) {
  const TempFolder scratch;
  const fs::path slow =
      Submission(scratch, "slow", {{"directional.frag", EndlessLoopWhere("Shininess < 2.0")}});
  const Graded g = GradeDirectional(scratch, {slow}, "--timeout " + std::string(kShortTimeout));
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, slow, "directional/back_facing"), "timeout");
  EXPECT_THAT(MessageOf(g, slow, "directional/back_facing"),
              HasSubstr("did not finish within 5 s"));
  EXPECT_EQ(StatusOf(g, slow, "directional/backlit"), "pass");
  EXPECT_THAT(g.gradebook, HasSubstr(slow.string() + ",5,10,1,0,0,0,1,0,0,\r\n"));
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
                        ":13: error: shaders/directional.toml:17:1: uniform 'Shininess' (int)"));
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
  EXPECT_THAT(g.gradebook, HasSubstr(nowhere.string() + ",0,10,0,0,0,0,0,0,2,\r\n"));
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

TEST(Grade, ScoresAreRoundedWhereSharesSumToBinaryNoise) {
  const TempFolder scratch;
  const fs::path cases = scratch.root() / "cases";
  fs::create_directories(cases / "directional");
  std::string rubric = "[points]\n";
  for (const std::string name : {"back_facing", "backlit", "head_on"}) {
    fs::copy_file(kProject / "cases" / "directional" / (name + ".toml"),
                  cases / "directional" / (name + ".toml"));
    rubric += "\"directional/" + name + "\" = 0.1\n";  // 0.1 + 0.1 + 0.1 is 0.30000000000000004
  }
  scratch.Write("cases/rubric.toml", rubric);
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = Grade(scratch, {good}, "--cases " + Quote(cases.string()));
  EXPECT_EQ(g.outcome.exit_code, 0) << g.outcome.err;
  EXPECT_EQ(g.report["grades"][0]["score"].get<double>(), 0.3);
  EXPECT_EQ(g.report["grades"][0]["possible"].get<double>(), 0.3);
  EXPECT_THAT(Slurp(scratch.root() / "report" / "report.json"),
              HasSubstr("\"score\": 0.3,\n      \"possible\": 0.3,"));
  EXPECT_THAT(g.gradebook, HasSubstr(good.string() + ",0.3,0.3,3,0,0,0,0,0,0,\r\n"));
  EXPECT_THAT(g.outcome.out, HasSubstr("score " + good.string() + ": 0.3 / 0.3  ("));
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
  // The row's counts and its feedback column (empty where nothing failed).
  const auto expect_row = [&](const fs::path& s, const std::string& row,
                              const std::string& feedback = "") {
    EXPECT_THAT(g.gradebook, HasSubstr("\n" + s.string() + "," + row + "," + feedback + "\r\n"))
        << s;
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
              HasSubstr("explained: directional.frag:27: max(0.0, dot(Normal, LightDirection)) "
                        "behaves as dot(Normal, LightDirection) "));
  expect_statuses(reversed, {"fail", "fail", "pass"});
  EXPECT_THAT(MessageOf(g, reversed, "directional/head_on"),
              HasSubstr("explained: directional.frag:27: dot(Normal, LightDirection) behaves as "
                        "-dot(Normal, LightDirection) "));
  expect_row(reversed, "4,10,1,0,2,0,0,0,0",
             "\"directional: directional.frag:27: dot(Normal, LightDirection) behaves as "
             "-dot(Normal, LightDirection) (LightDirection: [model.light] direction) (2 of 2 "
             "failing cases)\"");
  expect_statuses(no_specular, {"fail", "fail", "pass"});
  EXPECT_THAT(MessageOf(g, no_specular, "directional/head_on"),
              HasSubstr("directional.frag:37: Color.rgb * scatteredLight + reflectedLight behaves "
                        "as Color.rgb * scatteredLight"));
  expect_statuses(no_attenuation, {"pass", "pass", "fail"});
  EXPECT_THAT(MessageOf(g, no_attenuation, "point/near"),
              HasSubstr("explained: point.frag:47: 1.0 / (ConstantAttenuation + "
                        "LinearAttenuation * lightDistance + QuadraticAttenuation * lightDistance "
                        "* lightDistance) behaves as 1.0 (ConstantAttenuation: [model.attenuation] "
                        "constant; LinearAttenuation: [model.attenuation] linear; "
                        "QuadraticAttenuation: [model.attenuation] quadratic) at every pixel"));
  expect_row(no_attenuation, "6,10,2,0,1,0,0,0,0",
             "point: point.frag:47: 1.0 / (ConstantAttenuation + LinearAttenuation * "
             "lightDistance + QuadraticAttenuation * lightDistance * lightDistance) behaves as 1.0 "
             "(ConstantAttenuation: [model.attenuation] constant; LinearAttenuation: "
             "[model.attenuation] linear; QuadraticAttenuation: [model.attenuation] quadratic) (1 "
             "of 1 failing cases)");  // no comma: not quoted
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

// The journal lines (header included) to wait for before killing the grade run: past the 104
// missing cases journaled at its start, and about halfway through the 156 that run.
constexpr int kLinesBeforeKill = 180;
// How long a run may take to reach them before the test gives up (a hang, not a timing check).
constexpr auto kGiveUpAfter = std::chrono::seconds(120);
// Every directional case: 52 per submission (docs/suite.md), 260 pairs for the small class.
constexpr std::string_view kResumeFilter = "directional/*";
constexpr int kSmallClassPairs = 260;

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
  ASSERT_EQ(total, kSmallClassPairs);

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

TEST(Grade, SameFolderSpelledDifferentlyIsGivenTwice) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  fs::create_directory_symlink("good", scratch.root() / "link");
  for (const fs::path& again :
       {fs::path(good.string() + "/"), scratch.root() / "." / "good", scratch.root() / "link"}) {
    const Graded g = GradeDirectional(scratch, {good, again});
    EXPECT_EQ(g.outcome.exit_code, 2);
    EXPECT_EQ(g.outcome.err,
              "error: " + again.string() + ": submission given twice (as " + good.string() + ")\n");
  }
}

TEST(Grade, TimeoutThatIsNotAPositiveFiniteNumberIsBadInput) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  for (const std::string timeout : {"nan", "inf", "-1", "0", "1e9"}) {
    const Graded g = GradeDirectional(scratch, {good}, "--timeout " + timeout);
    EXPECT_EQ(g.outcome.exit_code, 2) << timeout;
    EXPECT_THAT(g.outcome.err, HasSubstr("--timeout: '" + timeout +
                                         "' is not a number of seconds above 0 and at most 3600"));
    EXPECT_TRUE(g.report.is_null()) << timeout;
  }
}

// More workers than the machine runs at once would only wait for a CPU, their cases timing out.
TEST(Grade, JobsBeyondWhatTheMachineRunsAreCappedSayingSo) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = GradeDirectional(scratch, {good}, "-j 100000");
  EXPECT_EQ(g.outcome.exit_code, 0) << g.outcome.err;
  EXPECT_THAT(g.outcome.err, ::testing::ContainsRegex(
                                 "-j 100000 capped at [0-9]+: this machine runs [0-9]+ at once\n"));
}

TEST(Grade, JobsThatAreNotAPositiveWholeNumberAreBadInputSayingTheRange) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  for (const std::string jobs : {"0", "-3", "1.5", "99999999999"}) {
    const Graded g = GradeDirectional(scratch, {good}, "-j " + jobs);
    EXPECT_EQ(g.outcome.exit_code, 2) << jobs;
    EXPECT_THAT(g.outcome.err,
                HasSubstr(": '" + jobs + "' is not a number of jobs; give 1 or more\n"));
    EXPECT_TRUE(g.report.is_null()) << jobs;
  }
}

// A folder named to forge another student's score line prints as one line, escaped.
TEST(Grade, SubmissionNamedLikeAScoreLinePrintsEscapedOnItsOwnLine) {
  const TempFolder scratch;
  const fs::path forged = LectureCopy(scratch, "bob\nscore alice: 10 / 10");
  const Graded g = GradeDirectional(scratch, {forged, scratch.root() / "gone\nscore x: 1 / 1"});
  std::istringstream lines(g.outcome.out + g.outcome.err);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_FALSE(line.starts_with("score alice") || line.starts_with("score x")) << line;
  }
  EXPECT_THAT(g.outcome.out, HasSubstr("bob\\nscore alice: 10 / 10: 10 / 10"));
  EXPECT_THAT(g.outcome.err, HasSubstr("gone\\nscore x: 1 / 1: no such submission folder"));
}

// The working folder deleted under grade: absolute paths are all it needs; a relative one is
// bad input in one line, never an abort.
TEST(Grade, DeletedWorkingFolderGradesAbsolutePathsAndRefusesRelativeOnes) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  const fs::path gone = scratch.root() / "gone";
  const fs::path report = scratch.root() / "report";
  const std::string in_deleted_folder = "sh -c 'rmdir \"$PWD\" && exec \"$0\" \"$@\"'";
  fs::create_directories(gone);
  const Outcome absolute =
      testing::RunShadecheckIn(gone, scratch.root(),
                               "grade " + Quote(good.string()) + " --report-dir " +
                                   Quote(report.string()) + " --filter directional/backlit",
                               in_deleted_folder);
  EXPECT_EQ(absolute.exit_code, 0) << absolute.err;
  EXPECT_TRUE(fs::exists(report / "report.json"));
  fs::create_directories(gone);
  const Outcome relative = testing::RunShadecheckIn(
      gone, scratch.root(), "grade good --filter directional/backlit", in_deleted_folder);
  EXPECT_EQ(relative.exit_code, 2) << relative.err;
  EXPECT_THAT(relative.err, ::testing::MatchesRegex("error: [^\n]*working folder[^\n]*\n"));
}

/// The one case the hostile-file tests grade.
constexpr std::string_view kOneCase = "--filter directional/backlit";

TEST(Grade, SymlinkLoopFolderIsErrorAndTheRestIsGraded) {
  const TempFolder scratch;
  const fs::path loop = scratch.root() / "loop";
  fs::create_directory_symlink("loop", loop);
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = Grade(scratch, {loop, good}, std::string(kOneCase));
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  const std::string why =
      loop.string() + ": cannot open the submission folder: Too many levels of symbolic links";
  EXPECT_THAT(g.outcome.err, HasSubstr("error: " + why + "; its cases are graded error\n"));
  EXPECT_EQ(StatusOf(g, loop, "directional/backlit"), "error");
  EXPECT_EQ(MessageOf(g, loop, "directional/backlit"), why);
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
}

TEST(Grade, RegularFileGivenAsFolderIsError) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("alice.zip", "PK");
  const Graded g = Grade(scratch, {file}, std::string(kOneCase));
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, file, "directional/backlit"), "error");
  EXPECT_EQ(MessageOf(g, file, "directional/backlit"),
            file.string() + ": a regular file, not a submission folder");
}

TEST(Grade, ShaderLinkLeadingOutsideTheFolderIsErrorAndNothingOutsideIsRead) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");  // its directional.frag would pass
  const fs::path sneaky = Submission(scratch, "sneaky", {});
  fs::create_symlink("../good/directional.frag", sneaky / "directional.frag");
  const Graded g = Grade(scratch, {sneaky}, std::string(kOneCase));
  EXPECT_EQ(StatusOf(g, sneaky, "directional/backlit"), "error");
  EXPECT_EQ(MessageOf(g, sneaky, "directional/backlit"),
            (sneaky / "directional.frag").string() +
                ": error: the shader file is a symbolic link leading outside its folder " +
                sneaky.string() + " (to " + fs::canonical(good / "directional.frag").string() +
                ")");
}

TEST(Grade, DanglingShaderLinkIsErrorNotTheLecturesFile) {
  const TempFolder scratch;
  const fs::path broken = Submission(scratch, "broken", {});
  fs::create_symlink("nowhere.frag", broken / "directional.frag");
  const Graded g = Grade(scratch, {broken}, std::string(kOneCase));
  EXPECT_EQ(StatusOf(g, broken, "directional/backlit"), "error");
  EXPECT_EQ(MessageOf(g, broken, "directional/backlit"),
            (broken / "directional.frag").string() +
                ": error: cannot read the shader file: No such file or directory");
}

TEST(Grade, FifoShaderIsErrorWithoutWaiting) {
  const TempFolder scratch;
  const fs::path piped = Submission(scratch, "piped", {});
  ASSERT_EQ(::mkfifo((piped / "directional.frag").c_str(), 0644), 0);
  const Graded g = Grade(scratch, {piped}, std::string(kOneCase) + " --timeout 5");
  EXPECT_EQ(StatusOf(g, piped, "directional/backlit"), "error");  // not a timeout
  EXPECT_EQ(MessageOf(g, piped, "directional/backlit"),
            (piped / "directional.frag").string() +
                ": error: the shader file is a FIFO (named pipe), not a regular file");
}

TEST(Grade, FolderAsShaderFileIsError) {
  const TempFolder scratch;
  const fs::path odd = Submission(scratch, "odd", {});
  fs::create_directories(odd / "directional.frag");
  const Graded g = Grade(scratch, {odd}, std::string(kOneCase));
  EXPECT_EQ(StatusOf(g, odd, "directional/backlit"), "error");
  EXPECT_EQ(MessageOf(g, odd, "directional/backlit"),
            (odd / "directional.frag").string() +
                ": error: the shader file is a folder, not a regular file");
}

TEST(Grade, HundredMegabyteShaderIsRefusedUnread) {
  const TempFolder scratch;
  const fs::path huge = Submission(scratch, "huge", {{"directional.frag", ""}});
  ASSERT_EQ(::truncate((huge / "directional.frag").c_str(), off_t{100} << 20), 0);  // sparse
  const Graded g = Grade(scratch, {huge}, std::string(kOneCase));
  EXPECT_EQ(StatusOf(g, huge, "directional/backlit"), "error");
  EXPECT_EQ(MessageOf(g, huge, "directional/backlit"),
            (huge / "directional.frag").string() +
                ": error: the shader file is 104857600 bytes, over the limit of 16777216");
}

TEST(Grade, LineDirectiveCannotPutTheErrorOnTheLecturesFile) {
  const TempFolder scratch;
  const std::string frag =
      Replace(Lecture("directional.frag"), "float diffuse = max",
              "\n#extension GL_GOOGLE_cpp_style_line_directive : enable\n#line 12 "
              "\"shaders/ambient.vert\"\nfloat diffuse = max(");
  const fs::path blame = Submission(scratch, "blame", {{"directional.frag", frag}});
  const Graded g = Grade(scratch, {blame}, std::string(kOneCase));
  EXPECT_EQ(StatusOf(g, blame, "directional/backlit"), "error");
  // Line 27 of the lecture's file, moved down by the three lines inserted before it.
  EXPECT_THAT(MessageOf(g, blame, "directional/backlit"),
              ::testing::StartsWith((blame / "directional.frag").string() + ":30: error: "));
  EXPECT_THAT(MessageOf(g, blame, "directional/backlit"),
              ::testing::Not(HasSubstr("ambient.vert")));
}

// `text` with each of its LF line ends made `line_end`.
std::string WithLineEnds(const std::string& text, const std::string& line_end) {
  std::string out;
  for (const char c : text) out += c == '\n' ? line_end : std::string(1, c);
  return out;
}

TEST(Grade, ByteOrderMarkAndCarriageReturnsAreGradedAsThePlainFile) {
  const TempFolder scratch;
  const std::string frag = Lecture("directional.frag");
  const std::map<std::string, std::string> variants = {
      {"bom", "\xEF\xBB\xBF" + frag},
      {"old_mac", WithLineEnds(frag, "\r")},
      {"windows", "\xEF\xBB\xBF" + WithLineEnds(frag, "\r\n")}};
  std::vector<fs::path> submissions;
  for (const auto& [name, text] : variants) {
    submissions.push_back(Submission(scratch, name, {{"directional.frag", text}}));
  }
  const Graded g = GradeDirectional(scratch, submissions);
  for (const fs::path& submission : submissions) {
    for (const std::string id : {"directional/backlit", "directional/back_facing"}) {
      EXPECT_EQ(StatusOf(g, submission, id), "pass")
          << submission << " " << id << ": " << MessageOf(g, submission, id);
    }
  }
}

TEST(Grade, ErrorInAFileOfCarriageReturnsNamesItsPhysicalLine) {
  const TempFolder scratch;
  const std::string frag =
      Replace(Lecture("directional.frag"), "float diffuse = max",
              "\n#extension GL_GOOGLE_cpp_style_line_directive : enable\n#line 12 "
              "\"shaders/ambient.vert\"\nfloat diffuse = max(");
  const std::map<std::string, std::string> variants = {{"unix", frag},
                                                       {"old_mac", WithLineEnds(frag, "\r")},
                                                       {"windows", WithLineEnds(frag, "\r\n")}};
  std::vector<fs::path> submissions;
  for (const auto& [name, text] : variants) {
    submissions.push_back(Submission(scratch, name, {{"directional.frag", text}}));
  }
  const Graded g = Grade(scratch, submissions, std::string(kOneCase));
  for (const fs::path& submission : submissions) {
    EXPECT_EQ(StatusOf(g, submission, "directional/backlit"), "error") << submission;
    // Line 27 of the lecture's file, moved down by the three lines inserted before it.
    EXPECT_EQ(MessageOf(g, submission, "directional/backlit"),
              (submission / "directional.frag").string() +
                  ":30: error: '' :  syntax error, unexpected SEMICOLON, expecting RIGHT_PAREN or "
                  "COMMA")
        << submission;
  }
}

// Uniforms and a vertex input the lecture's directional shader does not have, which the binding
// does not set and whose GL defaults (0; the current attribute (0, 0, 0, 1)) leave the output the
// lecture's.
TEST(Grade, UniformsAndInputsBeyondTheLecturesKeepGlsDefaults) {
  const TempFolder scratch;
  std::string frag = Replace(Lecture("directional.frag"), "out vec4 FragColor;",
                             "out vec4 FragColor;\n"
                             "uniform int Mode;\n"
                             "uniform vec3 Tint;\n"
                             "uniform vec3 Unused;\n"
                             "uniform mat4 Bones[4];");
  frag = Replace(frag, kFragColor,
                 "    if (Mode != 0) rgb = vec3(1.0, 0.0, 1.0);\n"
                 "    rgb += Tint + (Bones[1] * vec4(1.0)).xyz;\n" +
                     kFragColor);
  std::string vert = Replace(Lecture("directional.vert"), "in vec4 VertexPosition;",
                             "in vec4 VertexPosition;\nin vec4 VertexTangent;");
  vert = Replace(vert, "gl_Position = MVPMatrix * VertexPosition;",
                 "gl_Position = MVPMatrix * (VertexPosition + VertexTangent - vec4(0.0, 0.0, 0.0, "
                 "1.0));");
  const fs::path uniforms = Submission(scratch, "uniforms", {{"directional.frag", frag}});
  const fs::path input = Submission(scratch, "input", {{"directional.vert", vert}});
  const Graded g = GradeDirectional(scratch, {uniforms, input});
  for (const fs::path& submission : {uniforms, input}) {
    for (const std::string id : {"directional/backlit", "directional/back_facing"}) {
      EXPECT_EQ(StatusOf(g, submission, id), "pass")
          << submission << " " << id << ": " << MessageOf(g, submission, id);
    }
  }
}

// Built-in inputs are GL's, not attributes: a shader reading them is graded on its output, through
// glslang's SPIR-V path and Mesa's GLSL front end (#version 150) alike.
TEST(Grade, VertexShaderReadingBuiltInInputsIsGradedOnItsOutput) {
  const TempFolder scratch;
  const std::string vert =
      Replace(Lecture("ambient.vert"), "Color = VertexColor;",
              "Color = VertexColor;\n    if (gl_VertexID < 0 || gl_InstanceID < 0) Color = "
              "vec4(1.0);");
  const fs::path spirv = Submission(scratch, "spirv", {{"ambient.vert", vert}});
  const fs::path glsl = Submission(
      scratch, "glsl", {{"ambient.vert", Replace(vert, "#version 330 core", "#version 150 core")}});
  const Graded g = Grade(scratch, {spirv, glsl}, "--filter 'ambient/b*'");
  EXPECT_EQ(g.outcome.exit_code, 0) << g.outcome.err;
  for (const fs::path& submission : {spirv, glsl}) {
    EXPECT_EQ(StatusOf(g, submission, "ambient/basic"), "pass")
        << submission << ": " << MessageOf(g, submission, "ambient/basic");
  }
}

// A uniform of the lecture's that the binding sets, retyped: the binding's value does not fit,
// and the error names the submission's declaration first.
TEST(Grade, LecturesUniformRetypedIsStillAnErrorAtItsDeclaration) {
  const TempFolder scratch;
  std::string frag =
      Replace(Lecture("directional.frag"), "uniform vec3 Ambient;", "uniform vec4 Ambient;");
  frag = Replace(frag, "vec3 scatteredLight = Ambient +", "vec3 scatteredLight = Ambient.rgb +");
  const fs::path typed = Submission(scratch, "typed", {{"directional.frag", frag}});
  const Graded g = Grade(scratch, {typed}, std::string(kOneCase));
  EXPECT_EQ(StatusOf(g, typed, "directional/backlit"), "error");
  EXPECT_EQ(MessageOf(g, typed, "directional/backlit"),
            (typed / "directional.frag").string() +
                ":5: error: shaders/directional.toml:15:1: uniform 'Ambient' (vec4) is bound to "
                "'ambient.rgb', which is a vec3");
}

// Sources GL accepts in a 4.5 core context that glslang's SPIR-V path refuses: each case runs
// through Mesa's GLSL front end, and its notes say so and why.
TEST(Grade, SourceTheSpirvPathRefusesRunsThroughMesasGlslFrontEndSayingSo) {
  const TempFolder scratch;
  const std::string version_150 =
      Replace(Lecture("directional.frag"), "#version 330 core", "#version 150 core");
  std::string with_bool = Replace(Lecture("directional.frag"), "out vec4 FragColor;",
                                  "out vec4 FragColor;\nuniform bool Invert;");
  with_bool =
      Replace(with_bool, kFragColor, "    if (Invert) rgb = vec3(1.0) - rgb;\n" + kFragColor);
  const fs::path old = Submission(scratch, "old", {{"directional.frag", version_150}});
  const fs::path flag = Submission(scratch, "flag", {{"directional.frag", with_bool}});
  const Graded g = Grade(scratch, {old, flag}, std::string(kOneCase));
  const std::string tail =
      "), so the case runs through Mesa's GLSL front end (as with --frontend glsl)";
  const std::map<fs::path, std::string> why = {
      {old, "#version: Desktop shaders for OpenGL SPIR-V require version 330 or higher"},
      {flag,
       "SPIR-V validation (OpenGL 4.5) failed: word 64: If OpTypeBool is stored in "
       "conjunction with OpVariable, it can only be used with non-externally visible "
       "shader Storage Classes: Workgroup, CrossWorkgroup, Private, Function, Input, "
       "Output, RayPayloadKHR, IncomingRayPayloadKHR, HitAttributeKHR, CallableDataKHR, "
       "or IncomingCallableDataKHR"}};
  for (const auto& [submission, refusal] : why) {
    EXPECT_EQ(StatusOf(g, submission, "directional/backlit"), "pass")
        << MessageOf(g, submission, "directional/backlit");
    const nlohmann::json c = CaseOf(g, submission, "directional/backlit");
    ASSERT_FALSE(c.is_null());
    EXPECT_EQ(c.value("notes", nlohmann::json::array()),
              nlohmann::json::array({(submission / "directional.frag").string() +
                                     ": glslang's SPIR-V path refuses this (" + refusal + tail}));
  }
}

// What neither front end takes is glslang's error, as before the GLSL front end was tried.
TEST(Grade, SourceNeitherPathTakesIsGlslangsError) {
  const TempFolder scratch;
  const std::string frag = Replace(Lecture("directional.frag"), "#version 330 core\n",
                                   "#version 150 core\nuniform bool Invert = 3;\n");
  const fs::path bad = Submission(scratch, "bad", {{"directional.frag", frag}});
  const Graded g = Grade(scratch, {bad}, std::string(kOneCase));
  EXPECT_EQ(StatusOf(g, bad, "directional/backlit"), "error");
  EXPECT_THAT(MessageOf(g, bad, "directional/backlit"),
              ::testing::StartsWith((bad / "directional.frag").string() +
                                    ": error: #version: "
                                    "Desktop shaders for OpenGL SPIR-V require version 330"));
}

TEST(Grade, MissingGlDriverStopsBeforeChargingAnyone) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  const Graded g = Grade(scratch, {good}, std::string(kOneCase), "GALLIUM_DRIVER=nonexistent");
  EXPECT_EQ(g.outcome.exit_code, 2);
  EXPECT_THAT(g.outcome.err,
              HasSubstr("error: this machine cannot grade: the lecture's own shaders (shaders) "
                        "do not pass "));
  EXPECT_THAT(g.outcome.err, HasSubstr("; nobody was graded or charged\n"));
  EXPECT_TRUE(g.report.is_null());
  EXPECT_EQ(g.gradebook, "");
  EXPECT_FALSE(fs::exists(scratch.root() / "report" / "journal.jsonl"));
}

// The journal's header line replaced by `header`.
void RewriteJournalHeader(const fs::path& journal, const std::string& header) {
  std::string text = Slurp(journal);
  text.replace(0, text.find('\n'), header);
  std::ofstream(journal, std::ios::binary) << text;
}

TEST(Grade, ResumeWithAJournalOfAnotherRendererIsRefusedBeforeGrading) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  const Graded first = Grade(scratch, {good}, std::string(kOneCase));
  ASSERT_EQ(first.outcome.exit_code, 0) << first.outcome.err;
  const std::string renderer = first.report["environment"]["renderer"];
  const fs::path journal = scratch.root() / "report" / "journal.jsonl";
  std::string header = Slurp(journal).substr(0, Slurp(journal).find('\n'));
  header = Replace(header, "\"renderer\":\"" + renderer + "\"", "\"renderer\":\"softpipe\"");
  RewriteJournalHeader(journal, header);
  const Graded g = Grade(scratch, {good}, std::string(kOneCase) + " --resume");
  EXPECT_EQ(g.outcome.exit_code, 2);
  EXPECT_EQ(g.outcome.err, journal.string() + ": renderer 'softpipe' in the journal, '" + renderer +
                               "' here; grade again without --resume\n");
}

TEST(Grade, ResumeWithAJournalWithoutEnvironmentIsRefused) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  ASSERT_EQ(Grade(scratch, {good}, std::string(kOneCase)).outcome.exit_code, 0);
  const fs::path journal = scratch.root() / "report" / "journal.jsonl";
  std::string header = Slurp(journal).substr(0, Slurp(journal).find('\n'));
  const nlohmann::json parsed = nlohmann::json::parse(header);
  nlohmann::json emptied = parsed;
  for (auto& [key, value] : emptied["environment"].items()) value = "";
  RewriteJournalHeader(journal, emptied.dump());
  const Graded g = Grade(scratch, {good}, std::string(kOneCase) + " --resume");
  EXPECT_EQ(g.outcome.exit_code, 2);
  EXPECT_EQ(g.outcome.err, journal.string() +
                               ": the journal records no renderer or compiler; grade again "
                               "without --resume\n");
}

// The children of process `pid` (from /proc), and their command lines.
std::map<pid_t, std::string> ChildrenOf(pid_t pid) {
  std::map<pid_t, std::string> children;
  std::error_code error;
  for (const auto& task : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", error)) {
    std::istringstream ids(Slurp(task.path() / "children"));
    pid_t child = 0;
    while (ids >> child) {
      std::string command = Slurp("/proc/" + std::to_string(child) + "/cmdline");
      std::replace(command.begin(), command.end(), '\0', ' ');
      children[child] = command;
    }
  }
  return children;
}

// Waits for a child of `pid` whose command line has `needle`; its pid, or 0 on giving up.
pid_t WaitForChild(pid_t pid, const std::string& needle) {
  const auto give_up = std::chrono::steady_clock::now() + kGiveUpAfter;
  while (std::chrono::steady_clock::now() < give_up) {
    for (const auto& [child, command] : ChildrenOf(pid)) {
      if (command.find(needle) != std::string::npos) return child;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return 0;
}

TEST(Grade, WorkerKilledFromOutsideIsRetriedAndItsCasePassesSayingSo) {
  const TempFolder scratch;
  const fs::path good = LectureCopy(scratch, "good");
  const fs::path report = scratch.root() / "report";
  Process run(GradeArgs({good}, report, {"--filter", "directional/b*"}), scratch.root() / "out.txt",
              scratch.root() / "err.txt");
  // The worker of the submission, not the machine check's (which runs shaders/).
  const pid_t worker = WaitForChild(run.pid(), "--submission=" + good.string());
  ASSERT_GT(worker, 0);
  ::kill(worker, SIGKILL);  // as the OOM killer or an operator would
  EXPECT_EQ(run.Wait(), 0) << Slurp(scratch.root() / "err.txt");
  const nlohmann::json json = nlohmann::json::parse(Slurp(report / "report.json"));
  int retried = 0;
  for (const nlohmann::json& c : json["cases"]) {
    EXPECT_EQ(c["status"], "pass") << c.dump();
    if (!c.contains("retried")) continue;
    ++retried;
    EXPECT_EQ(c["retried"], true);
    EXPECT_EQ(c["message"],
              "retried in a fresh worker: the first one was killed by SIGKILL, "
              "which the grader did not send");
  }
  EXPECT_EQ(retried, 1);
}

/// Journal lines before the SIGINT: the header, the small class's 100 missing cases, 29 graded.
constexpr int kSigintAfterLines = 130;

TEST(Grade, SigintStopsTheWorkersKeepsTheJournalAndSaysHowToResume) {
  const TempFolder scratch;
  const std::vector<fs::path> submissions = SmallClass(scratch);
  const fs::path report = scratch.root() / "report";
  const std::vector<std::string> options = {"--filter", std::string(kResumeFilter)};
  std::map<pid_t, std::string> workers;
  {
    Process run(GradeArgs(submissions, report, options), scratch.root() / "out.txt",
                scratch.root() / "err.txt");
    // The header and the 100 missing cases come at once; wait for graded ones, with a worker.
    const auto give_up = std::chrono::steady_clock::now() + kGiveUpAfter;
    while ((CountLines(report / "journal.jsonl") < kSigintAfterLines || workers.empty()) &&
           std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      workers = ChildrenOf(run.pid());
    }
    ASSERT_FALSE(workers.empty()) << "no worker running: the test proves nothing";
    run.Signal(SIGINT);
    EXPECT_EQ(run.Wait(), 130);
  }
  EXPECT_THAT(
      Slurp(scratch.root() / "err.txt"),
      ::testing::ContainsRegex("\ninterrupted after [0-9]+ of " + std::to_string(kSmallClassPairs) +
                               " cases; continue with "
                               "the same command and --resume\n$"));
  EXPECT_FALSE(fs::exists(report / "report.json"));
  for (const auto& [pid, command] : workers) {
    EXPECT_NE(Slurp("/proc/" + std::to_string(pid) + "/cmdline"), command) << "still running";
  }
  // Every journaled case is final: nothing the interrupt cut short is charged as a crash.
  const std::string journal = Slurp(report / "journal.jsonl");
  EXPECT_EQ(journal.find("\"crash\""), std::string::npos);
  std::vector<std::string> resume = options;
  resume.push_back("--resume");
  const Outcome resumed =
      testing::RunShadecheck(scratch.root(), ShellArgs(GradeArgs(submissions, report, resume)));
  EXPECT_EQ(resumed.exit_code, 1) << resumed.err;
  EXPECT_EQ(nlohmann::json::parse(Slurp(report / "report.json"))["summary"]["total"],
            kSmallClassPairs);
}

// The 1-based line of the first `needle` in the lecture's `file`.
int LectureLine(const std::string& file, const std::string& needle) {
  const std::string text = Lecture(file);
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// Whether some edit of report.json case `c`'s feedback lies on `file`:`line`.
bool NamesLine(const nlohmann::json& c, const std::string& file, int line) {
  if (!c.contains("feedback") || !c["feedback"].contains("edits")) return false;
  for (const nlohmann::json& edit : c["feedback"]["edits"]) {
    if (edit.get<std::string>().starts_with(file + ":" + std::to_string(line) + ":")) return true;
  }
  return false;
}

// A reversed spot cutoff looks like a reversed light vector in the symmetric scene of most spot
// cases: the feedback names the comparison's line, never a light vector's edit, which another
// spot case refutes; report.json gives the sentence and the edits apart.
TEST(Grade, FeedbackNamesTheReversedCutoffNotTheLightVectorItLooksLike) {
  const TempFolder scratch;
  const std::string frag =
      Replace(Lecture("spot.frag"), "if (spotCos < SpotCosCutoff)", "if (spotCos > SpotCosCutoff)");
  const fs::path reversed = Submission(scratch, "reversed_cutoff", {{"spot.frag", frag}});
  const Graded g = Grade(scratch, {reversed}, "--filter 'spot/*'");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  const int line = LectureLine("spot.frag", "if (spotCos < SpotCosCutoff)");
  int failing = 0;
  for (const nlohmann::json& c : g.report["cases"]) {
    if (c["status"] != "fail") continue;
    ++failing;
    ASSERT_TRUE(c.contains("feedback")) << c["id"];
    EXPECT_TRUE(NamesLine(c, "spot.frag", line)) << c["id"] << c["feedback"];
    for (const nlohmann::json& edit : c["feedback"]["edits"]) {
      EXPECT_THAT(edit.get<std::string>(), Not(HasSubstr("lightDirection"))) << c["id"];
    }
    const std::string sentence = c["feedback"]["sentence"];
    EXPECT_TRUE(sentence.starts_with("explained: spot.frag:" + std::to_string(line) +
                                     ": spotCos < SpotCosCutoff behaves as "))
        << sentence;
    EXPECT_TRUE(c["message"].get<std::string>().ends_with(sentence)) << c["id"];
  }
  EXPECT_GT(failing, 0) << g.report.dump(1);
}

// The sentence names the lecture's file and line, the expression as written and as the output
// behaves, the part of the composition the uniform in it feeds, and how many cases it explains:
// all of the shader's, whatever --filter runs.
TEST(Grade, FeedbackNamesTheLineTheEditAndThePartInTheStudentsTerms) {
  const TempFolder scratch;
  const std::string frag =
      Replace(Lecture("directional.frag"), "float diffuse = max(0.0, dot(Normal, LightDirection));",
              "float diffuse = dot(LightDirection, Normal);");
  const fs::path unclamped = Submission(scratch, "unclamped", {{"directional.frag", frag}});
  const Graded all = Grade(scratch, {unclamped}, "--filter 'directional/*' --no-feedback");
  int cases = 0;
  for (const nlohmann::json& c : all.report["cases"]) cases += c["shader"] == "directional";
  ASSERT_GT(cases, 10);
  const Graded g = Grade(scratch, {unclamped}, "--filter 'directional/backlit'");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  const nlohmann::json c = CaseOf(g, unclamped, "directional/backlit");
  ASSERT_TRUE(c.contains("feedback")) << c;
  const int line = LectureLine("directional.frag", "float diffuse = max(0.0,");
  EXPECT_EQ(c["feedback"]["sentence"],
            "explained: directional.frag:" + std::to_string(line) +
                ": max(0.0, dot(Normal, LightDirection)) behaves as dot(Normal, LightDirection) "
                "(LightDirection: [model.light] direction) at every pixel of the shader's " +
                std::to_string(cases) + " cases");
  ASSERT_EQ(c["feedback"]["edits"].size(), 1u) << c;
  EXPECT_THAT(c["feedback"]["edits"][0].get<std::string>(),
              ::testing::MatchesRegex("directional\\.frag:" + std::to_string(line) +
                                      ":[0-9]+: max\\(0\\.0, dot\\(Normal, LightDirection\\)\\) → "
                                      "dot\\(Normal, LightDirection\\)"));
  EXPECT_THAT(g.gradebook,
              HasSubstr(",\"directional: directional.frag:" + std::to_string(line) +
                        ": max(0.0, dot(Normal, LightDirection)) behaves as dot(Normal, "
                        "LightDirection) (LightDirection: [model.light] direction) (1 of 1 "
                        "failing cases)\"\r\n"));
}

// A reversed cutoff and, beyond x = 300, magenta: the reversed comparison explains every pixel of
// the cases no wider than 300 pixels, but not the wide one; the feedback claims no edit, and says
// so alike on every failing case.
TEST(Grade, FeedbackClaimsNoEditAnotherCaseOfTheShaderRefutes) {
  const TempFolder scratch;
  std::string frag =
      Replace(Lecture("spot.frag"), "if (spotCos < SpotCosCutoff)", "if (spotCos > SpotCosCutoff)");
  frag = Replace(frag, "    FragColor = vec4(rgb, Color.a);",
                 "    FragColor = vec4(rgb, Color.a);\n"
                 "    if (gl_FragCoord.x > 300.0) FragColor = vec4(1.0, 0.0, 1.0, 1.0);");
  const fs::path two = Submission(scratch, "two_mistakes", {{"spot.frag", frag}});
  const Graded g = Grade(scratch, {two}, "--filter 'spot/*'");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  int failing = 0;
  for (const nlohmann::json& c : g.report["cases"]) {
    if (c["status"] != "fail") continue;
    ++failing;
    ASSERT_TRUE(c.contains("feedback")) << c["id"];
    EXPECT_FALSE(c["feedback"].contains("edits")) << c["id"] << c["feedback"];
    EXPECT_THAT(c["feedback"]["sentence"].get<std::string>(),
                ::testing::StartsWith("no single edit of the lecture's spot shader ("))
        << c["id"];
    EXPECT_THAT(c["feedback"]["sentence"].get<std::string>(), HasSubstr(" tried) explains every case"))
        << c["id"];
  }
  EXPECT_GT(failing, 1) << g.report.dump(1);
}

// A suite of one's own gets the same feedback from its own shader's mutants, no vocabulary
// written for it: the blinn-phong example's wrong shader (the view vector left unnormalised) and
// the golden-image example's shader with its highlight's factor dropped, whose cases have no
// formula at all.
TEST(Grade, FeedbackOfASuiteOfOnesOwnGoldenCasesIncluded) {
  const TempFolder scratch;
  const fs::path examples = kProject / "examples";
  const Graded blinn = Grade(scratch, {examples / "blinn-phong" / "wrong"},
                             "--suite " + Quote((examples / "blinn-phong").string()));
  EXPECT_EQ(blinn.outcome.exit_code, 1) << blinn.outcome.err;
  int named = 0;
  for (const nlohmann::json& c : blinn.report["cases"]) {
    if (c["status"] != "fail") continue;
    EXPECT_EQ(c["feedback"]["sentence"],
              "explained: blinn.frag:23: normalize(fs_in.V) behaves as fs_in.V at every pixel of "
              "the shader's 3 cases; so does blinn.frag:24: L + V behaves as L + fs_in.V (no case "
              "of the shader tells them apart)")
        << c["id"];
    ++named;
  }
  EXPECT_EQ(named, 3) << blinn.report.dump(1);
  const std::string toon = Replace(Slurp(examples / "golden-toon" / "shaders" / "toon.frag"),
                                   "LightColor * highlight * 0.5", "LightColor * highlight");
  const fs::path brighter = Submission(scratch, "brighter", {{"toon.frag", toon}});
  const Graded golden = Grade(scratch, {brighter},
                              "--suite " + Quote((examples / "golden-toon").string()));
  EXPECT_EQ(golden.outcome.exit_code, 1) << golden.outcome.err;
  int failing = 0;
  for (const nlohmann::json& c : golden.report["cases"]) {
    if (c["status"] != "fail") continue;
    ++failing;
    EXPECT_TRUE(NamesLine(c, "toon.frag", 21)) << c["id"] << c["feedback"];
  }
  EXPECT_GT(failing, 0) << golden.report.dump(1);
}

// Stage files may have any name: the binding's keys say which stage each is. The blinn-phong
// example with its stages renamed .vs and .fs runs, grades and gets its feedback in those names.
TEST(Grade, StageFilesOfAnyNameRunGradeAndGetFeedback) {
  const TempFolder scratch;
  const fs::path suite = scratch.root() / "course";
  fs::copy(kProject / "examples" / "blinn-phong", suite, fs::copy_options::recursive);
  fs::rename(suite / "shaders" / "blinn.vert", suite / "shaders" / "blinn.vs");
  fs::rename(suite / "shaders" / "blinn.frag", suite / "shaders" / "blinn.fs");
  const fs::path binding = suite / "shaders" / "blinn.toml";
  const std::string renamed = Replace(Replace(Slurp(binding), "\"blinn.vert\"", "\"blinn.vs\""),
                                      "\"blinn.frag\"", "\"blinn.fs\"");
  std::ofstream(binding, std::ios::trunc) << renamed;
  const fs::path wrong = Submission(
      scratch, "wrong",
      {{"blinn.fs", Replace(Slurp(suite / "shaders" / "blinn.fs"), "normalize(fs_in.V)", "fs_in.V")}});
  const Graded g = Grade(scratch, {wrong}, "--suite " + Quote(suite.string()));
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  int failing = 0;
  for (const nlohmann::json& c : g.report["cases"]) {
    if (c["status"] != "fail") continue;
    ++failing;
    EXPECT_THAT(c["feedback"]["sentence"].get<std::string>(),
                ::testing::StartsWith("explained: blinn.fs:23: normalize(fs_in.V) behaves as fs_in.V"))
        << c["id"];
  }
  EXPECT_EQ(failing, 3) << g.report.dump(1);
}

// The feedback is the same whether its cache folder is empty, full from an earlier run, or
// corrupted file by file (cut short, a byte altered, emptied, or a folder in a file's place),
// and a run of two workers gives what one gives: report.json byte for byte.
TEST(Grade, FeedbackIsTheSameWithTheCacheColdWarmOrCorrupt) {
  const TempFolder scratch;
  const std::string frag =
      Replace(Lecture("point.frag"), "float diffuse = max(0.0, dot(Normal, lightDirection));",
              "float diffuse = max(0.0, dot(Normal, -lightDirection));");
  const fs::path a = Submission(scratch, "a", {{"point.frag", frag}});
  const fs::path b = Submission(scratch, "b", {{"point.frag", frag}});
  const std::string options = "--filter 'point/b*' -j 2";
  const Graded cold = Grade(scratch, {a, b}, options);
  EXPECT_EQ(cold.outcome.exit_code, 1) << cold.outcome.err;
  const fs::path cache = scratch.root() / "report" / "feedback-cache";
  ASSERT_TRUE(fs::is_directory(cache));
  const std::string expected = cold.report.dump();
  EXPECT_THAT(expected, HasSubstr("\"edits\""));
  EXPECT_EQ(Grade(scratch, {a, b}, options).report.dump(), expected) << "warm";
  int k = 0;
  for (const auto& entry : fs::directory_iterator(cache)) {
    const fs::path file = entry.path();
    std::string bytes = Slurp(file);
    switch (k++ % 4) {
      case 0:
        bytes.resize(bytes.size() / 2);
        break;
      case 1:
        bytes[bytes.size() - 3] = static_cast<char>(bytes[bytes.size() - 3] ^ 1);
        break;
      case 2:
        bytes.clear();
        break;
      default:
        fs::remove(file);
        fs::create_directory(file);
        continue;
    }
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  }
  EXPECT_EQ(Grade(scratch, {a, b}, options).report.dump(), expected) << "corrupt";
  EXPECT_EQ(Grade(scratch, {a, b}, "--filter 'point/b*' -j 1").report.dump(), expected)
      << "one worker";
}

// `grade --profile` says where the workers' time went: the stage table with the feedback's row,
// whose rows add up to its sum, the feedback's share over exactly the failing cases that got it,
// and the workers started.
TEST(Grade, ProfileSaysWhereTheWorkersTimeWentFeedbackIncluded) {
  const TempFolder scratch;
  const std::string frag =
      Replace(Lecture("directional.frag"), "float diffuse = max(0.0, dot(Normal, LightDirection));",
              "float diffuse = dot(Normal, LightDirection);");
  const fs::path unclamped = Submission(scratch, "unclamped", {{"directional.frag", frag}});
  const fs::path lecture =
      Submission(scratch, "lecture", {{"directional.frag", Lecture("directional.frag")}});
  const Graded g = Grade(scratch, {unclamped, lecture}, "--filter 'directional/*' -j 2 --profile");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  int with_feedback = 0;
  for (const nlohmann::json& c : g.report["cases"]) {
    if (c["status"] == "fail" && c.contains("feedback")) ++with_feedback;
  }
  ASSERT_GT(with_feedback, 0) << g.report.dump(1);
  const std::string& out = g.outcome.out;
  double rows = 0.0;
  for (const std::string stage :
       {"compile", "setup", "render", "readback", "reference", "compare", "report", "feedback"}) {
    std::smatch row;
    ASSERT_TRUE(std::regex_search(out, row, std::regex("\n" + stage + " +([0-9.]+) ")))
        << stage << "\n"
        << out;
    rows += std::stod(row[1]);
    if (stage == "feedback" || stage == "reference") {
      EXPECT_GT(std::stod(row[1]), 0.0) << out;
    }
  }
  std::smatch sum;
  ASSERT_TRUE(std::regex_search(out, sum, std::regex("\nsum +([0-9.]+) ")));
  EXPECT_NEAR(rows, std::stod(sum[1]), 0.8) << out;  // each row rounded to 0.1 ms
  EXPECT_THAT(out, HasSubstr("\nfeedback: " + std::to_string(with_feedback) + " failing cases, "));
  EXPECT_THAT(out, HasSubstr("\nworkers: 2 started, "));
  EXPECT_THAT(out, ::testing::ContainsRegex("largest worker's peak resident memory [0-9.]+ MB"));
}

// Where no edit explains the output, the feedback says where it is wrong, from the formula's
// terms: a diffuse term that goes on falling below the horizon (max(0.1·N·L, N·L), which no
// single edit writes) is wrong only where N·L <= 0; a halved alpha only in alpha. The
// gradebook's feedback column says the same.
TEST(Grade, FeedbackSaysWhereTheOutputIsWrongWhenNothingExplainsIt) {
  const TempFolder scratch;
  const auto edited = [](const std::string& from, const std::string& to) {
    return Replace(Lecture("directional.frag"), from, to);
  };
  const fs::path leaky =
      Submission(scratch, "leaky",
                 {{"directional.frag",
                   edited("float diffuse = max(0.0, dot(Normal, LightDirection));",
                          "float diffuse = max(0.1 * dot(Normal, LightDirection), dot(Normal, "
                          "LightDirection));")}});
  const fs::path half_alpha = Submission(
      scratch, "half_alpha",
      {{"directional.frag",
        edited("FragColor = vec4(rgb, Color.a);", "FragColor = vec4(rgb, Color.a * 0.5);")}});
  const Graded g = Grade(scratch, {leaky, half_alpha}, "--filter 'directional/*' -j 2");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  std::map<std::string, int> said;
  for (const nlohmann::json& c : g.report["cases"]) {
    if (c["status"] != "fail") continue;
    ASSERT_TRUE(c.contains("feedback")) << c["id"];
    EXPECT_FALSE(c["feedback"].contains("edits")) << c["id"] << c["feedback"];
    const std::string sentence = c["feedback"]["sentence"];
    const std::string who = fs::path(c["submission"].get<std::string>()).filename().string();
    if (sentence.ends_with("; the output is wrong only where N·L <= 0 (the side facing away "
                           "from the light)")) {
      ++said[who + " facing away"];
    } else if (sentence.ends_with("; the output is wrong only in alpha")) {
      ++said[who + " alpha"];
    } else {
      ++said[who + " other"];
    }
  }
  EXPECT_GT(said["leaky facing away"], said["leaky other"]) << g.report.dump(1);
  EXPECT_EQ(said["leaky alpha"], 0);
  EXPECT_GT(said["half_alpha alpha"], 0);
  EXPECT_EQ(said["half_alpha other"] + said["half_alpha facing away"], 0) << g.report.dump(1);
  EXPECT_THAT(
      g.gradebook,
      HasSubstr(",\"directional: no single edit explains it, wrong only in alpha (" +
                std::to_string(said["half_alpha alpha"]) + " of " +
                std::to_string(said["half_alpha alpha"]) + " failing cases)\"\r\n"));
  EXPECT_THAT(g.gradebook,
              HasSubstr(",\"directional: no single edit explains it, wrong "
                        "only where N·L <= 0 (the side facing away from the light) ("));
}

// A feedback that does not finish in its time (kFeedbackTimeouts times the timeout, on a CPU)
// costs the case its feedback, never its verdict: the case keeps its failure, judged before the
// feedback began, and the submission's next case runs in a fresh worker. The first search of the
// spot shader draws its hundreds of mutants, far beyond 3 x 0.3 s; judging a case takes a tenth
// of that.
TEST(Grade, AFeedbackCutShortKeepsTheVerdictAndTheNextCaseRuns) {
  const TempFolder scratch;
  const std::string frag =
      Replace(Lecture("spot.frag"), "if (spotCos < SpotCosCutoff)", "if (spotCos > SpotCosCutoff)");
  const fs::path reversed = Submission(scratch, "reversed_cutoff", {{"spot.frag", frag}});
  const Graded g = Grade(scratch, {reversed}, "--filter 'spot/a*' --filter 'spot/b*' --timeout 0.3");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  int cut = 0;
  for (const nlohmann::json& c : g.report["cases"]) {
    EXPECT_EQ(c["status"], "fail") << c["id"] << c.value("message", "");
    if (c.value("message", "").ends_with("no feedback: it did not finish within 0.9 s of CPU time")) {
      ++cut;
      EXPECT_FALSE(c.contains("feedback")) << c;
    }
  }
  EXPECT_GT(cut, 0) << g.report.dump(1);
  EXPECT_GE(g.report["cases"].size(), 2u);
}

// Where no edit explains a case, the sentence says how many edits of the lecture's shader were
// tried and that none explains every case.
TEST(Grade, FeedbackSaysHowManyEditsWereTriedWhenNoneExplainsIt) {
  const TempFolder scratch;
  const fs::path half_alpha = Submission(
      scratch, "half_alpha",
      {{"directional.frag", DirectionalWith("    FragColor = vec4(rgb, Color.a * 0.5);")}});
  const Graded g = Grade(scratch, {half_alpha}, "--filter 'directional/backlit'");
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  const nlohmann::json c = CaseOf(g, half_alpha, "directional/backlit");
  ASSERT_TRUE(c.contains("feedback")) << c;
  EXPECT_THAT(c["feedback"]["sentence"].get<std::string>(),
              ::testing::MatchesRegex("no single edit of the lecture's directional shader "
                                      "\\([0-9]+ tried\\) explains every case; the output "
                                      "is wrong only in alpha"));
}

}  // namespace
}  // namespace shadecheck
