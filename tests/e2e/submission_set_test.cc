// The grade a class gets, as a grader relies on it: every submission of tests/submissions/ graded
// in one run beside a copy of the lecture's shaders, each judged as tests/submissions/expected.toml
// says; the corrected shaders of shaders/fixed/ earn full points, alone or together; a rubric
// that grades initialisers fails a changed one, naming it.
#include <fnmatch.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "harness/mutate/mutator.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Quote;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
const fs::path kSubmissions = kProject / "tests" / "submissions";
constexpr double kPointsPerShader = 10.0;             // cases/rubric.toml
constexpr off_t kHugeShaderBytes = off_t{100} << 20;  // past the 16 MiB a shader file may have

struct Graded {
  testing::Outcome outcome;
  nlohmann::json report;
};

Graded Grade(const TempFolder& scratch, const std::vector<fs::path>& submissions,
             const std::string& options = "") {
  std::string args = "grade -j 2";
  for (const fs::path& s : submissions) args += " " + Quote(s.string());
  const fs::path report = scratch.root() / "report";
  args += " --report-dir " + Quote(report.string()) + " " + options;
  Graded graded;
  graded.outcome = testing::RunShadecheck(scratch.root(), args);
  const std::string json = Slurp(report / "report.json");
  if (!json.empty()) graded.report = nlohmann::json::parse(json);
  return graded;
}

// The report's cases of `submission`.
std::vector<nlohmann::json> CasesOf(const Graded& graded, const fs::path& submission) {
  std::vector<nlohmann::json> cases;
  for (const nlohmann::json& c : graded.report["cases"]) {
    if (c["submission"] == submission.string()) cases.push_back(c);
  }
  return cases;
}

double ScoreOf(const Graded& graded, const fs::path& submission) {
  for (const nlohmann::json& g : graded.report["grades"]) {
    if (g["submission"] == submission.string()) return g["score"].get<double>();
  }
  ADD_FAILURE() << "no grade for " << submission;
  return -1.0;
}

// Fails the test for each case of `shader` that `submission` did not pass, and if it had none.
void ExpectShaderPasses(const Graded& graded, const fs::path& submission,
                        const std::string& shader) {
  int cases = 0;
  for (const nlohmann::json& c : CasesOf(graded, submission)) {
    if (c["shader"] != shader) continue;
    ++cases;
    EXPECT_EQ(c["status"], "pass")
        << submission << " " << c["id"] << ": " << c.value("message", "");
  }
  EXPECT_GT(cases, 0) << submission << " has no case of " << shader;
}

// A folder `name` under `scratch` with copies of `files` (paths in the project).
fs::path CopyOf(const TempFolder& scratch, const std::string& name,
                const std::vector<fs::path>& files) {
  const fs::path folder = scratch.root() / name;
  fs::create_directories(folder);
  for (const fs::path& file : files) fs::copy_file(kProject / file, folder / file.filename());
  return folder;
}

fs::path LectureCopy(const TempFolder& scratch) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kProject / "shaders")) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".vert" || ext == ".frag") files.push_back(fs::relative(entry.path(), kProject));
  }
  return CopyOf(scratch, "lecture", files);
}

// What git cannot hold, made in `folder` (a copy of the set's entry, or where it would be).
void Make(const std::string& what, const fs::path& folder) {
  if (what == "fifo") {
    fs::create_directories(folder);
    ASSERT_EQ(::mkfifo((folder / "directional.frag").c_str(), 0644), 0);
  } else if (what == "huge") {
    fs::create_directories(folder);
    std::ofstream(folder / "directional.frag").put('\n');
    ASSERT_EQ(::truncate((folder / "directional.frag").c_str(), kHugeShaderBytes), 0);  // sparse
  } else if (what == "loop") {
    fs::create_directory_symlink(folder.filename(), folder);
  } else if (what == "file") {
    std::ofstream(folder) << "PK";
  } else {
    FAIL() << "unknown make = \"" << what << "\"";
  }
}

bool Matches(const std::string& glob, const std::string& text) {
  return ::fnmatch(glob.c_str(), text.c_str(), 0) == 0;
}

std::vector<std::string> Strings(const toml::table& entry, std::string_view key) {
  std::vector<std::string> out;
  if (const toml::array* items = entry[key].as_array()) {
    for (const toml::node& item : *items) out.push_back(*item.value<std::string>());
  }
  return out;
}

TEST(SubmissionSet, EachSubmissionGetsWhatItsExpectationSays) {
  const TempFolder scratch;
  const fs::path lecture = LectureCopy(scratch);
  // The set copied as it is (links stay links), then what git cannot hold made beside it.
  const fs::path set = scratch.root() / "set";
  fs::copy(kSubmissions, set, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  const toml::table expected = toml::parse_file((kSubmissions / "expected.toml").string());
  std::vector<fs::path> submissions = {lecture};
  for (const auto& [name, node] : expected) {
    const fs::path submission = set / name.str();
    if (const auto what = (*node.as_table())["make"].value<std::string>()) Make(*what, submission);
    submissions.push_back(submission);
  }
  const Graded graded = Grade(scratch, submissions);
  ASSERT_TRUE(graded.report.contains("grades")) << graded.outcome.err;
  EXPECT_EQ(graded.outcome.exit_code, 1) << graded.outcome.err;

  EXPECT_DOUBLE_EQ(ScoreOf(graded, lecture), 10 * kPointsPerShader);
  for (const nlohmann::json& c : CasesOf(graded, lecture)) {
    EXPECT_EQ(c["status"], "pass") << c["id"] << ": " << c.value("message", "");
    EXPECT_EQ(c["matched"], "as_written") << c["id"];
  }

  for (const auto& [name, node] : expected) {
    const fs::path submission = set / name.str();
    const toml::table& entry = *node.as_table();
    SCOPED_TRACE(std::string(name.str()) + ": " + entry["why"].value_or(""));
    const std::vector<nlohmann::json> cases = CasesOf(graded, submission);
    EXPECT_FALSE(cases.empty());
    for (const std::string& shader : Strings(entry, "pass")) {
      ExpectShaderPasses(graded, submission, shader);
    }
    for (const std::string& id : Strings(entry, "fail")) {
      const auto found = std::find_if(cases.begin(), cases.end(),
                                      [&](const nlohmann::json& c) { return c["id"] == id; });
      ASSERT_NE(found, cases.end()) << id;
      EXPECT_EQ((*found)["status"], "fail") << id;
    }
    const std::string message = entry["message"].value_or("");
    for (const std::string& shaders : Strings(entry, "error")) {
      int errors = 0;
      for (const nlohmann::json& c : cases) {
        if (!Matches(shaders, c["shader"].get<std::string>())) continue;
        ++errors;
        EXPECT_EQ(c["status"], "error") << c["id"];
        EXPECT_THAT(c.value("message", ""), HasSubstr(message)) << c["id"];
      }
      EXPECT_GT(errors, 0) << shaders;
    }
    if (const auto note = entry["note"].value<std::string>()) {
      EXPECT_THAT(graded.outcome.out, HasSubstr("  note: " + (submission / "").string()));
      EXPECT_THAT(graded.outcome.out, HasSubstr(*note));
    }
    if (const auto score = entry["score"].value<double>()) {
      EXPECT_DOUBLE_EQ(ScoreOf(graded, submission), *score);
    }
  }
}

TEST(SubmissionSet, CorrectedShadersEarnFullPointsAloneAndTogether) {
  const TempFolder scratch;
  const fs::path fixed = kProject / "shaders" / "fixed";
  // Each corrected file on its own, the lecture's other stage beside it; fog's two stages only
  // link together (the corrected vertex stage writes other varyings).
  std::vector<fs::path> submissions = {fixed};
  std::map<fs::path, std::string> shader_of;
  for (const std::string_view file : {"directional.frag", "point.frag", "spot.frag", "gouraud.vert",
                                      "phong.vert", "point_vertex.vert"}) {
    const fs::path alone =
        CopyOf(scratch, "alone_" + std::string(file), {fs::path("shaders/fixed") / file});
    submissions.push_back(alone);
    shader_of[alone] = fs::path(file).stem().string();
  }
  const fs::path fog = CopyOf(scratch, "fog", {"shaders/fixed/fog.vert", "shaders/fixed/fog.frag"});
  submissions.push_back(fog);
  shader_of[fog] = "fog";
  const Graded graded = Grade(scratch, submissions);
  ASSERT_TRUE(graded.report.contains("grades")) << graded.outcome.err;

  for (const auto& [submission, shader] : shader_of) {
    ExpectShaderPasses(graded, submission, shader);
    EXPECT_DOUBLE_EQ(ScoreOf(graded, submission), kPointsPerShader) << submission;
  }
  for (const char* shader :
       {"directional", "fog", "gouraud", "phong", "point", "point_vertex", "spot"}) {
    ExpectShaderPasses(graded, fixed, shader);
  }
  EXPECT_DOUBLE_EQ(ScoreOf(graded, fixed), 7 * kPointsPerShader);
  // The defect cases pass by the corrected formula, and say so.
  bool defect_seen = false;
  for (const nlohmann::json& c : CasesOf(graded, fixed)) {
    if (c["id"] != "spot/defects/spot_unnormalised_normal") continue;
    defect_seen = true;
    EXPECT_EQ(c["matched"], "fixed");
    EXPECT_EQ(c["corrections"], nlohmann::json::array({"renormalize_normal"}));
  }
  EXPECT_TRUE(defect_seen);
}

TEST(SubmissionSet, RubricGradingInitialisersFailsAChangedOneNamingTheUniform) {
  const TempFolder scratch;
  // The phong cases with a rubric that grades initialisers.
  const fs::path cases = scratch.root() / "cases";
  fs::create_directories(cases / "phong");
  for (const auto& entry : fs::directory_iterator(kProject / "cases" / "phong")) {
    fs::copy_file(entry.path(), cases / "phong" / entry.path().filename());
  }
  scratch.Write("cases/rubric.toml", "initializers = \"graded\"\n[points]\n\"phong/*\" = 10\n");
  const fs::path lecture = LectureCopy(scratch);
  const fs::path changed = kSubmissions / "diffuse_initialiser";
  const Graded graded = Grade(scratch, {lecture, changed}, "--cases " + Quote(cases.string()));
  ASSERT_TRUE(graded.report.contains("grades")) << graded.outcome.err;
  EXPECT_DOUBLE_EQ(ScoreOf(graded, lecture), 10.0);
  int failed = 0;
  for (const nlohmann::json& c : CasesOf(graded, changed)) {
    if (c["status"] != "fail") continue;
    ++failed;
    EXPECT_THAT(c["message"].get<std::string>(),
                HasSubstr("the shader initialises 'diffuse_albedo' otherwise than the lecture"));
  }
  EXPECT_GT(failed, 0);
  EXPECT_LT(ScoreOf(graded, changed), 10.0);
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

// docs/grading.md's guarantee 3, attacked with the wrong shaders every case with points must
// fail: each lecture fragment stage with main's body replaced by one write of black, white, grey
// or its interpolated vertex colour (the mutator's constant-output operator), one submission per
// colour. Not one case may pass, so each scores 0.
TEST(SubmissionSet, AConstantColourOrTheVertexColourScoresNothing) {
  const TempFolder scratch;
  std::map<std::string, fs::path> submissions;  // what main writes -> the submission writing it
  for (const auto& entry : fs::directory_iterator(kProject / "shaders")) {
    if (entry.path().extension() != ".frag") continue;
    const std::string file = entry.path().filename().string();
    const std::vector<std::string> only{"constant-output"};
    auto mutants = MutateStage(Stage::kFragment, file, Slurp(entry.path()), only);
    ASSERT_TRUE(mutants) << mutants.error().message;
    EXPECT_GE(mutants->size(), 3u) << file << ": black, white and grey at least";
    for (const Mutant& mutant : *mutants) {
      const std::string written = mutant.description.substr(mutant.description.rfind(" = ") + 3);
      const auto [slot, added] = submissions.try_emplace(
          written, scratch.root() / ("writes-" + std::to_string(submissions.size())));
      fs::create_directories(slot->second);
      std::ofstream(slot->second / file) << mutant.text;
    }
  }
  ASSERT_EQ(submissions.size(), 4u) << "black, white, grey and the vertex colour";
  std::vector<fs::path> folders;
  for (const auto& [written, folder] : submissions) folders.push_back(folder);
  const Graded graded = Grade(scratch, folders, "--no-feedback");
  ASSERT_TRUE(graded.report.contains("grades")) << graded.outcome.err;
  for (const auto& [written, folder] : submissions) {
    SCOPED_TRACE("main writes " + written);
    const std::vector<nlohmann::json> cases = CasesOf(graded, folder);
    EXPECT_GE(cases.size(), 100u);
    for (const nlohmann::json& c : cases) {
      // A shader it has no file of, or a case in no score (informational: points = 0).
      if (c["status"] == "missing" || !c.contains("points")) continue;
      EXPECT_EQ(c["status"], "fail") << c["id"] << ": " << c.value("message", "");
    }
    EXPECT_DOUBLE_EQ(ScoreOf(graded, folder), 0.0);
  }
}

}  // namespace
}  // namespace shadecheck
