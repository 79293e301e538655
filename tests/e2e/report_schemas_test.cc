// The reports of real `run`, `grade` and `merge` invocations against their published schemas:
// report.json against docs/report.schema.json (python3-jsonschema), junit.xml against the JUnit
// XSD in tests/report/junit.xsd (xmllint). Each schema must also reject a broken report.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/broken_shaders.h"
#include "tests/support/cli_runner.h"
#include "tests/support/suite_folder.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Outcome;
using testing::Quote;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
const fs::path kJsonSchema = kProject / "docs" / "report.schema.json";
const fs::path kJunitXsd = kProject / "tests" / "report" / "junit.xsd";
// Debian's interpreter and xmllint: python3-jsonschema and libxml2-utils (scripts/setup).
constexpr const char* kPython = "/usr/bin/python3";
constexpr const char* kXmllint = "/usr/bin/xmllint";
const std::string kFilter = " --filter 'directional/b*'";  // back_facing and backlit

// What `command` printed (stdout and stderr) and its exit code.
Outcome Shell(const std::string& command) {
  Outcome outcome;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return outcome;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) outcome.out.append(buffer, n);
  const int status = pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

Outcome ValidateJson(const fs::path& report_json) {
  return Shell(std::string(kPython) + " -m jsonschema -i " + Quote(report_json.string()) + " " +
               Quote(kJsonSchema.string()));
}

Outcome ValidateJunit(const fs::path& junit_xml) {
  return Shell(std::string(kXmllint) + " --noout --schema " + Quote(kJunitXsd.string()) + " " +
               Quote(junit_xml.string()));
}

// Both files of the report folder `dir` pass their schema.
void ExpectValidReports(const fs::path& dir) {
  ASSERT_TRUE(fs::exists(dir / "report.json")) << dir;
  const Outcome json = ValidateJson(dir / "report.json");
  EXPECT_EQ(json.exit_code, 0) << dir << ":\n" << json.out;
  const Outcome junit = ValidateJunit(dir / "junit.xml");
  EXPECT_EQ(junit.exit_code, 0) << dir << ":\n" << junit.out;
  EXPECT_THAT(junit.out, HasSubstr(" validates")) << junit.out;
}

class ReportSchemas : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(Shell(std::string(kPython) + " -c 'import jsonschema'").exit_code, 0)
        << kPython << " cannot import jsonschema: install python3-jsonschema (scripts/setup)";
    ASSERT_TRUE(fs::exists(kXmllint)) << kXmllint << " is missing: install libxml2-utils";
  }

  Outcome Shadecheck(const std::string& args) const {
    return testing::RunShadecheck(scratch_.root(), args);
  }
  fs::path Folder(const std::string& name) const { return scratch_.root() / name; }
  std::string ReportDir(const std::string& name) const {
    return " --report-dir " + Quote(Folder(name).string());
  }
  std::set<std::string> Statuses(const std::string& name) const {
    std::set<std::string> statuses;
    const auto json = nlohmann::json::parse(Slurp(Folder(name) / "report.json"));
    for (const auto& c : json["cases"]) statuses.insert(c["status"].get<std::string>());
    return statuses;
  }

  TempFolder scratch_;
};

TEST_F(ReportSchemas, RunReportsOfEveryRunStatusMatch) {
  ASSERT_EQ(Shadecheck("run" + kFilter + ReportDir("pass")).exit_code, 0);
  ASSERT_EQ(Shadecheck("run --filter 'directional/defects/directional_ungated*' --all-images" +
                       ReportDir("xfail"))
                .exit_code,
            0);
  const fs::path garbled = Folder("garbled");
  fs::create_directories(garbled);
  scratch_.Write("garbled/directional.frag", "#version 330 core\nthis is not GLSL;\n");
  ASSERT_EQ(
      Shadecheck("run" + kFilter + " --shaders " + Quote(garbled.string()) + ReportDir("error"))
          .exit_code,
      1);
  EXPECT_EQ(Statuses("pass"), std::set<std::string>{"pass"});
  EXPECT_EQ(Statuses("xfail"), std::set<std::string>{"xfail"});
  EXPECT_EQ(Statuses("error"), std::set<std::string>{"error"});
  for (const char* dir : {"pass", "xfail", "error"}) ExpectValidReports(Folder(dir));
}

TEST_F(ReportSchemas, ShardsWithBaselineAndProfileAndTheirMergeMatch) {
  ASSERT_EQ(Shadecheck("run" + kFilter + ReportDir("good")).exit_code, 0);
  const std::string baseline = " --baseline " + Quote((Folder("good") / "report.json").string());
  const std::string broken = " --shaders " + Quote(testing::BrokenShaders(scratch_).string());
  for (const std::string index : {"0", "1"}) {
    ASSERT_LT(Shadecheck("run" + kFilter + broken + baseline + " --profile --shard " + index +
                         "/2" + ReportDir("s" + index))
                  .exit_code,
              2);
  }
  const Outcome merged = Shadecheck("merge " + Quote(Folder("s0").string()) + " " +
                                    Quote(Folder("s1").string()) + baseline + ReportDir("merged"));
  ASSERT_EQ(merged.exit_code, 1) << merged.err;  // the broken shader fails backlit
  EXPECT_THAT(Statuses("merged"), ::testing::Contains("fail"));
  for (const char* dir : {"s0", "s1", "merged"}) ExpectValidReports(Folder(dir));
}

TEST_F(ReportSchemas, GradeShardsAndTheirMergeMatch) {
  // The lecture passes, the broken copy fails, a folder that does not exist is missing.
  const std::string submissions = " " + Quote((kProject / "shaders").string()) + " " +
                                  Quote(testing::BrokenShaders(scratch_).string()) + " " +
                                  Quote(Folder("nosuch").string());
  for (const std::string index : {"0", "1"}) {
    ASSERT_EQ(Shadecheck("grade" + submissions + kFilter + " --shard " + index + "/2" +
                         ReportDir("g" + index))
                  .exit_code,
              1);
  }
  ASSERT_EQ(Shadecheck("merge " + Quote(Folder("g0").string()) + " " +
                       Quote(Folder("g1").string()) + ReportDir("graded"))
                .exit_code,
            1);
  EXPECT_EQ(Statuses("graded"), (std::set<std::string>{"pass", "fail", "missing"}));
  for (const char* dir : {"g0", "g1", "graded"}) ExpectValidReports(Folder(dir));
}

TEST_F(ReportSchemas, GoldenReportsMatch) {
  const fs::path suite = testing::GoldenSuite(scratch_, "golden-suite");
  const std::string with_suite = " --suite " + Quote(suite.string());
  ASSERT_EQ(Shadecheck("run --record" + with_suite + ReportDir("recorded")).exit_code, 0);
  scratch_.Write("golden-suite/shaders/toon.frag", testing::UnclampedDirectionalFragment());
  ASSERT_EQ(Shadecheck("run" + with_suite + ReportDir("changed")).exit_code, 1);
  EXPECT_EQ(Statuses("recorded"), std::set<std::string>{"pass"});
  EXPECT_EQ(Statuses("changed"), (std::set<std::string>{"pass", "fail"}));
  for (const char* dir : {"recorded", "changed"}) ExpectValidReports(Folder(dir));
}

TEST_F(ReportSchemas, JsonSchemaRejectsABrokenReport) {
  ASSERT_EQ(Shadecheck("run --filter 'directional/back_facing'" + ReportDir("run")).exit_code, 0);
  const auto good = nlohmann::ordered_json::parse(Slurp(Folder("run") / "report.json"));
  const auto broken = [&](const std::string& name, auto change) {
    nlohmann::ordered_json json = good;
    change(json);
    return ValidateJson(scratch_.Write(name + ".json", json.dump()));
  };
  EXPECT_EQ(ValidateJson(Folder("run") / "report.json").exit_code, 0);
  const Outcome status = broken("status", [](auto& j) { j["cases"][0]["status"] = "flaky"; });
  EXPECT_NE(status.exit_code, 0);
  EXPECT_THAT(status.out, HasSubstr("'flaky' is not one of"));
  const Outcome key = broken("key", [](auto& j) { j["summary"]["flaky"] = 0; });
  EXPECT_NE(key.exit_code, 0);
  EXPECT_THAT(key.out, HasSubstr("'flaky' was unexpected"));
  const Outcome absent = broken("absent", [](auto& j) { j["cases"][0].erase("metrics"); });
  EXPECT_NE(absent.exit_code, 0);
  EXPECT_THAT(absent.out, HasSubstr("'metrics' is a required property"));
}

TEST_F(ReportSchemas, JunitXsdRejectsSkippedOnTestsuitesAndATestcaseWithoutTime) {
  ASSERT_EQ(Shadecheck("run --filter 'directional/back_facing'" + ReportDir("run")).exit_code, 0);
  const std::string xml = Slurp(Folder("run") / "junit.xml");
  EXPECT_EQ(ValidateJunit(Folder("run") / "junit.xml").exit_code, 0);
  const auto broken = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string text = xml;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return ValidateJunit(scratch_.Write(name + ".xml", text));
  };
  const Outcome skipped = broken("skipped", "<testsuites ", "<testsuites skipped=\"0\" ");
  EXPECT_NE(skipped.exit_code, 0);
  EXPECT_THAT(skipped.out,
              HasSubstr("attribute 'skipped': The attribute 'skipped' is not allowed"));
  const Outcome time = broken("time", " time=\"0\"", "");
  EXPECT_NE(time.exit_code, 0);
  EXPECT_THAT(time.out, HasSubstr("The attribute 'time' is required but missing"));
}

}  // namespace
}  // namespace shadecheck
