#include "harness/report/html_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/sample_report.h"

namespace shadecheck {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::SampleCase;
using testing::SampleReport;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(HtmlReportTest, RowPerCase) {
  const std::string html = HtmlReport(SampleReport());
  EXPECT_EQ(Count(html, "<tr class=\"case "), 5);
  EXPECT_THAT(html, HasSubstr("<tr class=\"case status-fail\" data-case=\"directional/backlit\">"));
}

TEST(HtmlReportTest, ImagesOfFailingAndXfailCasesByRelativePath) {
  const std::string html = HtmlReport(SampleReport());
  EXPECT_EQ(Count(html, "<img "), 6);
  EXPECT_THAT(html, HasSubstr("<img src=\"images/directional.heatmap.png\""));
  EXPECT_THAT(html, Not(HasSubstr("http")));
  EXPECT_THAT(html, Not(HasSubstr("<script")));
}

TEST(HtmlReportTest, WorstPixelDetails) {
  const std::string html = HtmlReport(SampleReport());
  EXPECT_THAT(html, HasSubstr("<tr><th>worst pixel</th><td>(1, 7) g</td></tr>"));
  EXPECT_THAT(html, HasSubstr("<tr><th>band</th><td>[0.4999, 0.5001]</td></tr>"));
  EXPECT_THAT(html, HasSubstr("<tr><th>actual</th><td>0.75</td></tr>"));
}

TEST(HtmlReportTest, EscapesText) {
  Report report = SampleReport();
  report.cases = {SampleCase("a/<script>", CaseStatus::kError)};
  const std::string html = HtmlReport(report);
  EXPECT_THAT(html, HasSubstr("data-case=\"a/&lt;script&gt;\""));
  EXPECT_THAT(html, Not(HasSubstr("<script>")));
}

TEST(HtmlReportTest, TablePerSubmission) {
  Report report = SampleReport();
  report.cases = {SampleCase("ambient/basic", CaseStatus::kPass),
                  SampleCase("ambient/basic", CaseStatus::kPass)};
  report.cases[0].result.submission = "zoe";
  report.cases[1].result.submission = "adam";
  const std::string html = HtmlReport(report);
  EXPECT_EQ(Count(html, "<table class=\"cases\">"), 2);
  EXPECT_THAT(html, HasSubstr("<section class=\"submission\" data-submission=\"zoe\">"));
}

}  // namespace
}  // namespace shadecheck
