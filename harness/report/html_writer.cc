#include "harness/report/html_writer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string_view>
#include <vector>

#include "harness/report/base64.h"
#include "harness/report/markup.h"
#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

constexpr int kThumbnailPixels = 192;  // images are drawn this wide, scaled without smoothing
constexpr std::string_view kPngDataUri = "data:image/png;base64,";

constexpr std::string_view kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }
td.number { text-align: right; font-variant-numeric: tabular-nums; }
.good, tr.good td.status { color: #176f2c; }
.bad, tr.bad td.status { color: #b00020; font-weight: bold; }
.expected, tr.expected td.status { color: #8a6d00; }
.summary .zero { color: #777; font-weight: normal; }
.detail { border-top: 1px solid #ccc; padding-top: 0.5em; margin-top: 1em; }
figure { display: inline-block; margin: 0 1em 0.5em 0; }
figure img { image-rendering: pixelated; border: 1px solid #888;
  background: repeating-conic-gradient(#c8c8c8 0 25%, #f4f4f4 0 50%) 0 0 / 16px 16px; }
figcaption { font-size: 90%; text-align: center; }
.message { white-space: pre-wrap; font-family: monospace; }
.feedback { white-space: pre-wrap; }
)";

std::string Esc(std::string_view text) { return EscapeMarkup(text); }

std::string Number(double x, int digits = 6) {
  return std::isfinite(x) ? ReadableNumber(x, digits) : (std::isnan(x) ? "NaN" : "∞");
}

std::string Cell(std::string_view text, bool number = false) {
  return std::string(number ? "<td class=\"number\">" : "<td>") + Esc(text) + "</td>";
}

// The colour class of `status`: good (pass), expected (xfail, skip: what the case files ask
// for) or bad (what makes the run fail).
std::string_view Tone(CaseStatus status) {
  if (Unexpected(status)) return "bad";
  return status == CaseStatus::kPass ? "good" : "expected";
}

// The anchor of a case's details: unique within the page.
std::string Anchor(std::size_t index) { return "case-" + std::to_string(index); }

// Every case but a pass or a skip gets a section with its message, images and metrics.
bool HasDetails(const ReportCase& reported) {
  const CaseStatus status = reported.result.status;
  return status != CaseStatus::kPass && status != CaseStatus::kSkip;
}

// How the page shows images: by their relative path, or inline from `inline_images`.
struct ImageSource {
  const ImageBytes* inline_images = nullptr;

  std::string Of(const std::string& path) const {
    if (inline_images == nullptr) return Esc(path);
    const auto found = inline_images->find(path);
    if (found == inline_images->end()) return Esc(path);
    return std::string(kPngDataUri) + Base64(found->second);
  }
};

std::string Summary(const StatusCounts& counts) {
  std::string html = "<p class=\"summary\">";
  std::string_view separator;
  for (const StatusRow& row : kStatuses) {
    const std::int64_t count = counts.*row.count;
    html += std::string(separator) + "<span class=\"count status-" + std::string(row.spelling) +
            " " + std::string(Tone(row.status)) + (count == 0 ? " zero" : "") + "\">" +
            std::to_string(count) + " " + std::string(row.count_name) + "</span>";
    separator = ", ";
  }
  return html + "</p>\n";
}

std::string Row(const ReportCase& reported, std::size_t index) {
  const CaseResult& r = reported.result;
  const std::string status(StatusName(r.status));
  std::string row = "<tr class=\"case status-" + status + " " + std::string(Tone(r.status)) +
                    "\" data-case=\"" + Esc(r.id) + "\">";
  row += HasDetails(reported) ? "<td><a href=\"#" + Anchor(index) + "\">" + Esc(r.id) + "</a></td>"
                              : Cell(r.id);
  // Under grade, which accepted formula a pass matched (docs/grading.md#accepted-formulas).
  const std::string matched =
      r.grade.matched.empty() ? ""
                              : " <span class=\"matched\">(" + Esc(r.grade.matched) + ")</span>";
  // A golden case says "same as before", not "correct" (docs/cases.md#golden-images).
  const std::string golden =
      r.golden ? " <span class=\"golden\" title=\"" + Esc(ReportedMessage(r)) + "\">(golden)</span>"
               : "";
  row += "<td class=\"status\">" + status + matched + golden + "</td>";
  if (r.comparison) {
    const CompareResult& c = *r.comparison;
    row += Cell(Number(c.max_abs_error, 3), true) + Cell(std::to_string(c.over_tolerance), true) +
           Cell(std::to_string(c.compared), true) + Cell(Number(c.fraction_over, 3), true) +
           Cell(c.worst.x >= 0 ? Number(c.worst.margin, 3) : "", true);
  } else {
    row += "<td colspan=\"5\">" + Esc(ReportedMessage(r)) + "</td>";
  }
  return row + "</tr>\n";
}

std::string Figure(const std::string& path, std::string_view caption, const ImageSource& source) {
  if (path.empty()) return "";
  return "<figure><img src=\"" + source.Of(path) + "\" alt=\"" + Esc(caption) + "\" width=\"" +
         std::to_string(kThumbnailPixels) + "\"><figcaption>" + Esc(caption) +
         "</figcaption></figure>";
}

std::string Details(const ReportCase& reported, std::size_t index, const ImageSource& source) {
  const CaseResult& r = reported.result;
  std::string html = "<div class=\"detail\" id=\"" + Anchor(index) + "\" data-case=\"" + Esc(r.id) +
                     "\">\n<h3>" + Esc(r.id) + " — " + std::string(StatusName(r.status)) +
                     "</h3>\n";
  html += "<p>" + Esc(r.path) + (r.description.empty() ? "" : ": " + Esc(r.description)) + "</p>\n";
  // The reported message without grade's feedback when that ends it, then the feedback apart,
  // with the edits it names.
  const CaseFeedback& feedback = r.grade.feedback;
  std::string verdict = ReportedMessage(r);
  if (!feedback.sentence.empty() && verdict.ends_with(feedback.sentence)) {
    verdict.resize(verdict.size() - feedback.sentence.size());
    if (verdict.ends_with("; ")) verdict.resize(verdict.size() - 2);
  }
  if (!verdict.empty()) html += "<p class=\"message\">" + Esc(verdict) + "</p>\n";
  if (!feedback.sentence.empty()) {
    html += "<p class=\"feedback\"><b>feedback:</b> " + Esc(feedback.sentence);
    for (const std::string& edit : feedback.edits) {
      html += " <code class=\"edit\">" + Esc(edit) + "</code>";
    }
    html += "</p>\n";
  }
  html += Figure(reported.images.expected, "expected", source) +
          Figure(reported.images.actual, "actual", source) +
          Figure(reported.images.heatmap, "heat-map", source) + "\n";
  if (r.comparison) {
    const CompareResult& c = *r.comparison;
    html += "<table class=\"metrics\">\n";
    html += "<tr><th>max error</th><td>" + Esc(Number(c.max_abs_error)) + "</td></tr>\n";
    if (c.max_x >= 0) {
      html += "<tr><th>at pixel</th><td>(" + std::to_string(c.max_x) + ", " +
              std::to_string(c.max_y) + ") " + std::string(ChannelName(c.max_channel)) +
              "</td></tr>\n";
    }
    const WorstPixel& w = c.worst;
    if (w.x >= 0) {
      html += "<tr><th>worst pixel</th><td>(" + std::to_string(w.x) + ", " + std::to_string(w.y) +
              ") " + std::string(ChannelName(w.channel)) + "</td></tr>\n";
      html += "<tr><th>actual</th><td>" + Esc(Number(w.actual, 9)) + "</td></tr>\n";
      html += "<tr><th>expected</th><td>" + Esc(Number(w.expected, 9)) + "</td></tr>\n";
      html += "<tr><th>band</th><td>[" + Esc(Number(w.lo, 9)) + ", " + Esc(Number(w.hi, 9)) +
              "]</td></tr>\n";
      html += "<tr><th>margin</th><td>" + Esc(Number(w.margin)) + "</td></tr>\n";
    }
    html += "<tr><th>pixels outside</th><td>" + std::to_string(c.over_tolerance) + " of " +
            std::to_string(c.compared) + " (" + std::to_string(c.non_finite) +
            " not finite)</td></tr>\n</table>\n";
  }
  return html + "</div>\n";
}

std::string RegressionSection(const Regression& regression) {
  constexpr std::string_view kKinds[] = {"new failure", "fix", "changed status", "changed error"};
  std::string html = "<h2>Against " + Esc(regression.baseline) + "</h2>\n";
  if (regression.changes.empty()) return html + "<p>No changes.</p>\n";
  html +=
      "<table class=\"baseline\"><tr><th>case</th><th>change</th><th>before</th><th>after</th>"
      "</tr>\n";
  for (const Change& change : regression.changes) {
    const auto side = [](std::optional<CaseStatus> status, std::optional<double> error) {
      if (!status) return std::string("absent");
      std::string text(StatusName(*status));
      if (error) text += ", max " + Number(*error, 3);
      return text;
    };
    html += "<tr>" + Cell(StemName(change.submission, change.id)) +
            Cell(kKinds[static_cast<int>(change.kind)]) +
            Cell(side(change.before, change.before_error)) +
            Cell(side(change.after, change.after_error)) + "</tr>\n";
  }
  return html + "</table>\n";
}

std::string Page(const Report& report, const ImageSource& source) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>shadecheck report</title>\n<style>" +
      std::string(kStyle) + "</style>\n</head>\n<body>\n<h1>shadecheck report</h1>\n";
  html += Summary(CountStatuses(report));
  // The version strings name their component themselves ("glslang 12.0.0").
  const Environment& env = report.environment;
  html += "<p>" + Esc(env.backend) + ": " + Esc(env.renderer) + ", " + Esc(env.gl_version) + "; " +
          Esc(env.glslang_version) + "; " + Esc(env.spirv_tools_version) + "</p>\n";
  html += source.inline_images != nullptr
              ? "<p class=\"images\">Self-contained: the images are embedded in this page.</p>\n"
              : "<p class=\"images\">The images are files in images/ beside this page "
                "(<code>--inline-images</code> embeds them).</p>\n";
  if (report.shard) {
    html += "<p>Shard " + std::to_string(report.shard->index) + " of " +
            std::to_string(report.shard->total) + " (counting from 0).</p>\n";
  }
  if (report.regression) html += RegressionSection(*report.regression);

  std::vector<std::string> submissions;
  std::map<std::string, std::vector<std::size_t>> by_submission;
  for (std::size_t i = 0; i < report.cases.size(); ++i) {
    auto [it, inserted] = by_submission.try_emplace(report.cases[i].result.submission);
    if (inserted) submissions.push_back(report.cases[i].result.submission);
    it->second.push_back(i);
  }
  for (const std::string& submission : submissions) {
    std::vector<std::size_t>& cases = by_submission[submission];
    // The cases that did not pass first, each group in the run's order.
    std::stable_partition(cases.begin(), cases.end(), [&report](std::size_t i) {
      return report.cases[i].result.status != CaseStatus::kPass;
    });
    html += "<section class=\"submission\" data-submission=\"" + Esc(submission) + "\">\n<h2>" +
            (submission.empty() ? std::string("Cases") : Esc(submission)) + "</h2>\n";
    std::set<std::string> notes;  // once each, though every case of the shader carries them
    for (std::size_t i : cases) {
      notes.insert(report.cases[i].result.notes.begin(), report.cases[i].result.notes.end());
    }
    for (const std::string& note : notes) html += "<p class=\"note\">note: " + Esc(note) + "</p>\n";
    html +=
        "<table class=\"cases\">\n<tr><th>case</th><th>status</th><th>max error</th>"
        "<th>pixels outside</th><th>compared</th><th>fraction outside</th>"
        "<th>worst margin</th></tr>\n";
    for (std::size_t i : cases) html += Row(report.cases[i], i);
    html += "</table>\n";
    for (std::size_t i : cases) {
      if (HasDetails(report.cases[i])) html += Details(report.cases[i], i, source);
    }
    html += "</section>\n";
  }
  return html + "</body>\n</html>\n";
}

}  // namespace

std::string HtmlReport(const Report& report) { return Page(report, ImageSource{}); }

std::string InlineHtmlReport(const Report& report, const ImageBytes& images) {
  return Page(report, ImageSource{&images});
}

}  // namespace shadecheck
