#include "harness/report/html_writer.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/report/report_json.h"
#include "tests/support/sample_report.h"

namespace shadecheck {
namespace {

using testing::EveryStatusReport;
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
  EXPECT_THAT(html,
              HasSubstr("<tr class=\"case status-fail bad\" data-case=\"directional/backlit\">"));
}

TEST(HtmlReportTest, SummaryCountsEveryStatus) {
  const std::string html = HtmlReport(EveryStatusReport());
  const std::size_t begin = html.find("<p class=\"summary\">");
  ASSERT_NE(begin, std::string::npos);
  const std::string summary = html.substr(begin, html.find("</p>", begin) - begin);
  for (const StatusRow& row : kStatuses) {
    EXPECT_THAT(summary, HasSubstr("status-" + std::string(row.spelling)));
    EXPECT_THAT(summary, HasSubstr(">1 " + std::string(row.count_name) + "</span>")) << row.count_name;
  }
  EXPECT_THAT(HtmlReport(SampleReport()),
              HasSubstr("<span class=\"count status-crash bad zero\">0 crashes</span>"));
}

TEST(HtmlReportTest, EveryStatusHasAColourClass) {
  const std::string html = HtmlReport(EveryStatusReport());
  EXPECT_THAT(html, HasSubstr("class=\"case status-pass good\""));
  EXPECT_THAT(html, HasSubstr("class=\"case status-skip expected\""));
  EXPECT_THAT(html, HasSubstr("class=\"case status-xfail expected\""));
  for (const char* bad : {"fail", "disagree", "error", "timeout", "crash", "missing"}) {
    EXPECT_THAT(html, HasSubstr("class=\"case status-" + std::string(bad) + " bad\"")) << bad;
  }
}

TEST(HtmlReportTest, DetailsForEveryStatusButPassAndSkip) {
  const std::string html = HtmlReport(EveryStatusReport());
  EXPECT_EQ(Count(html, "<div class=\"detail\""), 7);
  for (const char* id : {"status/disagree", "status/timeout", "status/crash", "status/missing"}) {
    EXPECT_THAT(html, HasSubstr("data-case=\"" + std::string(id) + "\">\n<h3>")) << id;
  }
  EXPECT_THAT(html, Not(HasSubstr("data-case=\"ambient/basic\">\n<h3>")));
  EXPECT_THAT(html, Not(HasSubstr("data-case=\"fog/far\">\n<h3>")));
}

TEST(HtmlReportTest, CasesThatDidNotPassComeFirstInRunOrder) {
  Report report = SampleReport();
  report.cases = {SampleCase("a/pass", CaseStatus::kPass), SampleCase("b/fail", CaseStatus::kFail),
                  SampleCase("c/pass", CaseStatus::kPass), SampleCase("d/skip", CaseStatus::kSkip),
                  SampleCase("e/error", CaseStatus::kError)};
  const std::string html = HtmlReport(report);
  std::vector<std::size_t> rows;
  for (const char* id : {"b/fail", "d/skip", "e/error", "a/pass", "c/pass"}) {
    rows.push_back(html.find("data-case=\"" + std::string(id) + "\"><td>"));
    ASSERT_NE(rows.back(), std::string::npos) << id;
  }
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  EXPECT_LT(html.find("id=\"case-1\""), html.find("id=\"case-4\""));
}

TEST(HtmlReportTest, VersionsPrintedOnceEach) {
  const std::string html = HtmlReport(SampleReport());
  EXPECT_EQ(Count(html, "glslang"), 1);
  EXPECT_EQ(Count(html, "SPIRV-Tools"), 1);
  EXPECT_THAT(html, HasSubstr("; glslang 12.0.0; SPIRV-Tools v2023.1</p>"));
}

TEST(HtmlReportTest, ImagesOnACheckerboard) {
  const std::string html = HtmlReport(SampleReport());
  EXPECT_THAT(html, HasSubstr("figure img {"));
  EXPECT_THAT(html, HasSubstr("repeating-conic-gradient("));
}

TEST(HtmlReportTest, InlineImagesAreDataUrisOfTheirBytes) {
  const Report report = SampleReport();
  ImageBytes images;
  for (const ReportCase& reported : report.cases) {
    for (const std::string* path :
         {&reported.images.expected, &reported.images.actual, &reported.images.heatmap}) {
      if (!path->empty()) images[*path] = "PNG of " + *path;
    }
  }
  const std::string html = InlineHtmlReport(report, images);
  EXPECT_EQ(Count(html, "<img src=\"data:image/png;base64,"), 6);
  // "PNG of images/directional.heatmap.png" in Base64.
  EXPECT_THAT(html, HasSubstr("<img src=\"data:image/png;base64,"
                              "UE5HIG9mIGltYWdlcy9kaXJlY3Rpb25hbC5oZWF0bWFwLnBuZw==\""));
  EXPECT_THAT(html, Not(HasSubstr("src=\"images/")));
  EXPECT_THAT(html, HasSubstr("Self-contained"));
  EXPECT_THAT(HtmlReport(report), Not(HasSubstr("elf-contained")));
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

// grade's feedback shows apart from the verdict's message, naming its edits.
TEST(HtmlReportTest, FeedbackApartFromTheMessageWithItsEdits) {
  Report report = SampleReport();
  report.cases = {SampleCase("point/basic", CaseStatus::kFail)};
  CaseResult& r = report.cases[0].result;
  r.grade.feedback = {
      .sentence = "explained: point.frag:40: a behaves as b at every pixel of the shader's 9 cases",
      .edits = {"point.frag:40:5: a → b", "point.frag:41:5: <c> → d"}};
  r.message = "3 pixels outside";
  const std::string html = HtmlReport(report);
  EXPECT_THAT(html, HasSubstr("<p class=\"message\">3 pixels outside</p>"));
  EXPECT_THAT(html, HasSubstr("<p class=\"feedback\"><b>feedback:</b> explained: point.frag:40: a "
                              "behaves as b at every pixel of the shader&#39;s 9 cases <code "
                              "class=\"edit\">point.frag:40:5: a → b</code> <code "
                              "class=\"edit\">point.frag:41:5: &lt;c&gt; → d</code></p>"));
  // Feedback without a message leaves no empty message behind.
  r.message.clear();
  EXPECT_THAT(HtmlReport(report), Not(HasSubstr("<p class=\"message\">")));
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
