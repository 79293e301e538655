#include "harness/report/junit_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/sample_report.h"

namespace shadecheck {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::SampleCase;
using testing::SampleReport;

TEST(JunitXmlTest, OneSuiteWithCountsForRun) {
  const std::string xml = JunitXml(SampleReport());
  EXPECT_THAT(xml, HasSubstr("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"));
  EXPECT_THAT(xml, HasSubstr("<testsuites name=\"shadecheck\" tests=\"5\" failures=\"1\" "
                             "errors=\"1\">"));
  EXPECT_THAT(xml, HasSubstr("<testsuite name=\"shadecheck\" tests=\"5\" failures=\"1\" "
                             "errors=\"1\" skipped=\"2\">"));
  EXPECT_THAT(xml, HasSubstr("<property name=\"gl_version\" value=\"4.5 (Core Profile) Mesa "
                             "22.3.6\"/>"));
}

TEST(JunitXmlTest, PassIsAnEmptyTestcase) {
  EXPECT_THAT(JunitXml(SampleReport()),
              HasSubstr("<testcase name=\"ambient/basic\" classname=\"ambient\" time=\"0\"/>"));
}

TEST(JunitXmlTest, EveryTestcaseHasATimeOfZero) {
  const std::string xml = JunitXml(testing::EveryStatusReport());
  std::size_t testcases = 0;
  for (std::size_t at = xml.find("<testcase "); at != std::string::npos;
       at = xml.find("<testcase ", at + 1)) {
    ++testcases;
    const std::string tag = xml.substr(at, xml.find('>', at) - at);
    EXPECT_THAT(tag, HasSubstr(" time=\"0\"")) << tag;
  }
  EXPECT_EQ(testcases, testing::EveryStatusReport().cases.size());
}

TEST(JunitXmlTest, TestsuitesHasNoSkippedAttribute) {
  const std::string xml = JunitXml(testing::EveryStatusReport());
  const std::string suites =
      xml.substr(xml.find("<testsuites"), xml.find('>', xml.find("<testsuites")));
  EXPECT_THAT(suites, Not(HasSubstr("skipped=")));
  EXPECT_THAT(xml, Not(HasSubstr(" file=")));
}

TEST(JunitXmlTest, FailHasFailureWithSummaryAndWorstPixel) {
  const std::string xml = JunitXml(SampleReport());
  EXPECT_THAT(xml, HasSubstr("<failure type=\"fail\" message=\"3 of 60 pixels outside their band; "
                             "max error 0.25 at (2, 5)\">"));
  EXPECT_THAT(xml, HasSubstr("worst pixel (1, 7) channel g: actual 0.75, expected 0.5"));
  EXPECT_THAT(xml, HasSubstr("heatmap: images/directional.heatmap.png"));
}

TEST(JunitXmlTest, ErrorSkipAndXfail) {
  const std::string xml = JunitXml(SampleReport());
  EXPECT_THAT(xml, HasSubstr("<error type=\"error\" message=\"shaders/spot.frag:3:7: &#39;x&#39; : "
                             "undeclared identifier\">"));
  EXPECT_THAT(xml, HasSubstr("<skipped message=\"too slow on llvmpipe\"/>"));
  EXPECT_THAT(xml,
              HasSubstr("<skipped type=\"xfail\" message=\"expected failure: the lecture&#39;s "
                        "defect\"/>"));
}

TEST(JunitXmlTest, EscapesMarkupAndBadBytes) {
  Report report = SampleReport();
  report.cases = {SampleCase("a/<b>&\"c\"", CaseStatus::kError)};
  report.cases[0].result.message = "bad \x01 byte \xff";
  const std::string xml = JunitXml(report);
  EXPECT_THAT(xml, HasSubstr("name=\"a/&lt;b&gt;&amp;&quot;c&quot;\""));
  EXPECT_THAT(xml, HasSubstr("message=\"bad \xEF\xBF\xBD byte \xEF\xBF\xBD\""));
  EXPECT_THAT(xml, Not(HasSubstr("\x01")));
}

TEST(JunitXmlTest, OneSuitePerSubmissionInOrderOfFirstCase) {
  Report report = SampleReport();
  report.cases = {SampleCase("ambient/basic", CaseStatus::kPass),
                  SampleCase("ambient/basic", CaseStatus::kFail),
                  SampleCase("spot/cone", CaseStatus::kPass)};
  report.cases[0].result.submission = "students/zoe";
  report.cases[1].result.submission = "students/adam";
  report.cases[2].result.submission = "students/zoe";
  const std::string xml = JunitXml(report);
  const std::size_t zoe = xml.find("<testsuite name=\"students/zoe\" tests=\"2\" failures=\"0\"");
  const std::size_t adam = xml.find("<testsuite name=\"students/adam\" tests=\"1\" failures=\"1\"");
  ASSERT_NE(zoe, std::string::npos) << xml;
  ASSERT_NE(adam, std::string::npos) << xml;
  EXPECT_LT(zoe, adam);
}

}  // namespace
}  // namespace shadecheck
