// `shadecheck grade` as a grader runs it, through real glslang and OSMesa: hostile submissions
// each get their status (or a clear error) and never stop the rest of the run.
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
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
using ::testing::HasSubstr;
using testing::Outcome;
using testing::Quote;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
/// The directional cases the hostile tests run: two, so each test takes about a second.
constexpr std::string_view kDirectionalFilter = "directional/b*";
/// Short enough for ctest, long enough for a loaded machine to compile a shader.
constexpr std::string_view kShortTimeout = "2";
/// Terms in a sum that glslang's recursive passes overflow the stack on.
constexpr int kStackBreakingTerms = 30000;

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
    if (ext == ".vert" || ext == ".frag") fs::copy_file(entry.path(), folder / entry.path().filename());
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
      {{"directional.frag", Replace(Lecture("directional.frag"), "float diffuse = max",
                                    "float diffuse = max(")}});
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
  const Graded g = GradeDirectional(scratch, {loop, good},
                                    "--timeout " + std::string(kShortTimeout));
  EXPECT_EQ(g.outcome.exit_code, 1) << g.outcome.err;
  EXPECT_EQ(StatusOf(g, loop, "directional/back_facing"), "timeout");
  EXPECT_THAT(MessageOf(g, loop, "directional/back_facing"), HasSubstr("did not finish within 2 s"));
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
  EXPECT_EQ(StatusOf(g, crash, "directional/backlit"), "crash");
  EXPECT_THAT(MessageOf(g, crash, "directional/backlit"), HasSubstr("died of SIGSEGV"));
  // Each case runs in a fresh worker after a crash, and crashes again on its own.
  EXPECT_EQ(StatusOf(g, crash, "directional/back_facing"), "crash");
  EXPECT_EQ(StatusOf(g, good, "directional/backlit"), "pass");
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
  std::string frag = Replace(Lecture("directional.frag"), "uniform float Shininess;",
                             "uniform int Shininess;");
  frag = Replace(frag, "pow(specular, Shininess)", "pow(specular, float(Shininess))");
  const fs::path typed = Submission(scratch, "typed", {{"directional.frag", frag}});
  const Graded g = GradeDirectional(scratch, {typed});
  EXPECT_EQ(StatusOf(g, typed, "directional/backlit"), "error");
  EXPECT_THAT(MessageOf(g, typed, "directional/backlit"),
              HasSubstr((typed / "directional.frag").string() +
                        ":13: error: shaders/directional.toml:18:1: uniform 'Shininess' (int)"));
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
  EXPECT_THAT(g.outcome.err, HasSubstr("error: " + nowhere.string() + ": no such submission folder"));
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

}  // namespace
}  // namespace shadecheck
