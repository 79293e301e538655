#include "harness/report/junit_writer.h"

#include <cmath>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "harness/report/markup.h"

namespace shadecheck {
namespace {

constexpr std::string_view kRunSuiteName = "shadecheck";  // the testsuite of a `run`
// Every <testcase>'s time in seconds: reports hold no timings, so that identical runs give
// identical files; strict schemas ask for the attribute (docs/report.md#junitxml).
constexpr std::string_view kCaseTime = "0";

std::string XmlAttribute(std::string_view name, std::string_view value) {
  return " " + std::string(name) + "=\"" + EscapeMarkup(value) + "\"";
}

// The one-line summary of a failing comparison, for <failure message="...">.
std::string FailureSummary(const CaseResult& result) {
  std::string summary;
  if (result.comparison) {
    const CompareResult& c = *result.comparison;
    summary = std::to_string(c.over_tolerance) + " of " + std::to_string(c.compared) +
              " pixels outside their band; max error " +
              (std::isfinite(c.max_abs_error) ? ReadableNumber(c.max_abs_error) : "inf");
    if (c.max_x >= 0) {
      summary += " at (" + std::to_string(c.max_x) + ", " + std::to_string(c.max_y) + ")";
    }
  }
  const std::string message = ReportedMessage(result);
  if (!message.empty()) summary += summary.empty() ? message : "; " + message;
  return summary;
}

// The body of a <failure>: the worst pixel and where the images are.
std::string FailureDetails(const ReportCase& reported) {
  std::ostringstream text;
  text << reported.result.path << "\n";
  if (reported.result.comparison) {
    const WorstPixel& w = reported.result.comparison->worst;
    if (w.x >= 0) {
      text << "worst pixel (" << w.x << ", " << w.y << ") channel "
           << "rgba"[w.channel % 4] << ": actual " << ReadableNumber(w.actual, 9) << ", expected "
           << ReadableNumber(w.expected, 9) << ", band [" << ReadableNumber(w.lo, 9) << ", "
           << ReadableNumber(w.hi, 9) << "], margin " << ReadableNumber(w.margin) << "\n";
    }
  }
  for (const auto& [kind, path] : {std::pair{"expected", &reported.images.expected},
                                   std::pair{"actual", &reported.images.actual},
                                   std::pair{"heatmap", &reported.images.heatmap}}) {
    if (!path->empty()) text << kind << ": " << *path << "\n";
  }
  return text.str();
}

std::string TestCase(const ReportCase& reported) {
  const CaseResult& result = reported.result;
  std::string xml = "    <testcase" + XmlAttribute("name", result.id) +
                    XmlAttribute("classname", result.shader) + XmlAttribute("time", kCaseTime);
  const std::string message = ReportedMessage(result);
  switch (result.status) {
    case CaseStatus::kPass:  // a golden pass says what it is: "same as before", not "correct"
      if (result.golden) {
        return xml + ">\n      <system-out>" + EscapeMarkup(message) +
               "</system-out>\n    </testcase>\n";
      }
      return xml + "/>\n";
    case CaseStatus::kSkip:
      return xml + ">\n      <skipped" + XmlAttribute("message", message) + "/>\n    </testcase>\n";
    case CaseStatus::kXfail:
      return xml + ">\n      <skipped" + XmlAttribute("type", "xfail") +
             XmlAttribute("message", "expected failure: " + message) + "/>\n    </testcase>\n";
    case CaseStatus::kFail:
    case CaseStatus::kDisagree:  // the two compile paths' verdicts differ: a failure to look at
      return xml + ">\n      <failure" + XmlAttribute("type", "fail") +
             XmlAttribute("message", FailureSummary(result)) + ">" +
             EscapeMarkup(FailureDetails(reported)) + "</failure>\n    </testcase>\n";
    case CaseStatus::kError:
    case CaseStatus::kTimeout:  // grade's: the case could not be judged, as an error
    case CaseStatus::kCrash:
    case CaseStatus::kMissing:
      return xml + ">\n      <error" + XmlAttribute("type", StatusName(result.status)) +
             XmlAttribute("message", message) + ">" + EscapeMarkup(message) +
             "</error>\n    </testcase>\n";
  }
  return xml + "/>\n";
}

struct Counts {
  int tests = 0;
  int failures = 0;
  int errors = 0;
  int skipped = 0;

  void Add(CaseStatus status) {
    ++tests;
    failures += status == CaseStatus::kFail || status == CaseStatus::kDisagree;
    errors += status == CaseStatus::kError || status == CaseStatus::kTimeout ||
              status == CaseStatus::kCrash || status == CaseStatus::kMissing;
    skipped += status == CaseStatus::kSkip || status == CaseStatus::kXfail;
  }
  // <testsuites> takes no `skipped` (the JUnit schemas give it only to <testsuite>).
  std::string SuitesAttributes() const {
    return XmlAttribute("tests", std::to_string(tests)) +
           XmlAttribute("failures", std::to_string(failures)) +
           XmlAttribute("errors", std::to_string(errors));
  }
  std::string SuiteAttributes() const {
    return SuitesAttributes() + XmlAttribute("skipped", std::to_string(skipped));
  }
};

}  // namespace

std::string JunitXml(const Report& report) {
  // Submissions in order of their first case.
  std::vector<std::string> submissions;
  std::map<std::string, std::vector<const ReportCase*>> by_submission;
  Counts total;
  for (const ReportCase& reported : report.cases) {
    auto [it, inserted] = by_submission.try_emplace(reported.result.submission);
    if (inserted) submissions.push_back(reported.result.submission);
    it->second.push_back(&reported);
    total.Add(reported.result.status);
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" +
                    XmlAttribute("name", kRunSuiteName) + total.SuitesAttributes() + ">\n";
  const Environment& env = report.environment;
  for (const std::string& submission : submissions) {
    Counts counts;
    for (const ReportCase* reported : by_submission[submission])
      counts.Add(reported->result.status);
    xml += "  <testsuite" + XmlAttribute("name", submission.empty() ? kRunSuiteName : submission) +
           counts.SuiteAttributes() + ">\n    <properties>\n";
    for (const auto& [name, value] :
         {std::pair{"backend", &env.backend}, std::pair{"frontend", &env.frontend},
          std::pair{"renderer", &env.renderer}, std::pair{"gl_version", &env.gl_version},
          std::pair{"glslang_version", &env.glslang_version},
          std::pair{"spirv_tools_version", &env.spirv_tools_version}}) {
      xml +=
          "      <property" + XmlAttribute("name", name) + XmlAttribute("value", *value) + "/>\n";
    }
    xml += "    </properties>\n";
    for (const ReportCase* reported : by_submission[submission]) xml += TestCase(*reported);
    xml += "  </testsuite>\n";
  }
  xml += "</testsuites>\n";
  return xml;
}

}  // namespace shadecheck
