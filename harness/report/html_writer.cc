#include "harness/report/html_writer.h"

#include <cmath>
#include <map>
#include <set>
#include <string_view>
#include <vector>

#include "harness/report/markup.h"
#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

constexpr int kThumbnailPixels = 192;  // images are drawn this wide, scaled without smoothing

constexpr std::string_view kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }
td.number { text-align: right; font-variant-numeric: tabular-nums; }
tr.status-pass td.status { color: #176f2c; }
tr.status-fail td.status, tr.status-error td.status { color: #b00020; font-weight: bold; }
tr.status-xfail td.status, tr.status-skip td.status { color: #8a6d00; }
.detail { border-top: 1px solid #ccc; padding-top: 0.5em; margin-top: 1em; }
figure { display: inline-block; margin: 0 1em 0.5em 0; }
figure img { image-rendering: pixelated; border: 1px solid #888; }
figcaption { font-size: 90%; text-align: center; }
.message { white-space: pre-wrap; font-family: monospace; }
)";

std::string Esc(std::string_view text) { return EscapeMarkup(text); }

std::string Number(double x, int digits = 6) {
  return std::isfinite(x) ? ReadableNumber(x, digits) : (std::isnan(x) ? "NaN" : "∞");
}

std::string Cell(std::string_view text, bool number = false) {
  return std::string(number ? "<td class=\"number\">" : "<td>") + Esc(text) + "</td>";
}

std::string_view ChannelLetter(int channel) {
  constexpr std::string_view kNames[] = {"r", "g", "b", "a"};
  return channel >= 0 && channel < 4 ? kNames[channel] : "-";
}

// The anchor of a case's details: unique within the page.
std::string Anchor(std::size_t index) { return "case-" + std::to_string(index); }

bool HasDetails(const ReportCase& reported) {
  const CaseStatus status = reported.result.status;
  return status == CaseStatus::kFail || status == CaseStatus::kXfail ||
         status == CaseStatus::kError;
}

std::string Row(const ReportCase& reported, std::size_t index) {
  const CaseResult& r = reported.result;
  const std::string status(StatusName(r.status));
  std::string row = "<tr class=\"case status-" + status + "\" data-case=\"" + Esc(r.id) + "\">";
  row += HasDetails(reported) ? "<td><a href=\"#" + Anchor(index) + "\">" + Esc(r.id) + "</a></td>"
                              : Cell(r.id);
  // Under grade, which accepted formula a pass matched (docs/grading.md#accepted-formulas).
  const std::string matched =
      r.matched.empty() ? "" : " <span class=\"matched\">(" + Esc(r.matched) + ")</span>";
  row += "<td class=\"status\">" + status + matched + "</td>";
  if (r.comparison) {
    const CompareResult& c = *r.comparison;
    row += Cell(Number(c.max_abs_error, 3), true) + Cell(std::to_string(c.over_tolerance), true) +
           Cell(std::to_string(c.compared), true) + Cell(Number(c.fraction_over, 3), true) +
           Cell(c.worst.x >= 0 ? Number(c.worst.margin, 3) : "", true);
  } else {
    row += "<td colspan=\"5\">" + Esc(r.message) + "</td>";
  }
  return row + "</tr>\n";
}

std::string Figure(std::string_view path, std::string_view caption) {
  if (path.empty()) return "";
  return "<figure><img src=\"" + Esc(path) + "\" alt=\"" + Esc(caption) + "\" width=\"" +
         std::to_string(kThumbnailPixels) + "\"><figcaption>" + Esc(caption) +
         "</figcaption></figure>";
}

std::string Details(const ReportCase& reported, std::size_t index) {
  const CaseResult& r = reported.result;
  std::string html = "<div class=\"detail\" id=\"" + Anchor(index) + "\" data-case=\"" + Esc(r.id) +
                     "\">\n<h3>" + Esc(r.id) + " — " + std::string(StatusName(r.status)) +
                     "</h3>\n";
  html += "<p>" + Esc(r.path) + (r.description.empty() ? "" : ": " + Esc(r.description)) + "</p>\n";
  if (!r.message.empty()) html += "<p class=\"message\">" + Esc(r.message) + "</p>\n";
  html += Figure(reported.images.expected, "expected") + Figure(reported.images.actual, "actual") +
          Figure(reported.images.heatmap, "heat-map") + "\n";
  if (r.comparison) {
    const CompareResult& c = *r.comparison;
    html += "<table class=\"metrics\">\n";
    html += "<tr><th>max error</th><td>" + Esc(Number(c.max_abs_error)) + "</td></tr>\n";
    if (c.max_x >= 0) {
      html += "<tr><th>at pixel</th><td>(" + std::to_string(c.max_x) + ", " +
              std::to_string(c.max_y) + ") " + std::string(ChannelLetter(c.max_channel)) +
              "</td></tr>\n";
    }
    const WorstPixel& w = c.worst;
    if (w.x >= 0) {
      html += "<tr><th>worst pixel</th><td>(" + std::to_string(w.x) + ", " + std::to_string(w.y) +
              ") " + std::string(ChannelLetter(w.channel)) + "</td></tr>\n";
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

}  // namespace

std::string HtmlReport(const Report& report) {
  const StatusCounts counts = CountStatuses(report);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>shadecheck report</title>\n<style>" +
      std::string(kStyle) + "</style>\n</head>\n<body>\n<h1>shadecheck report</h1>\n";
  html += "<p class=\"summary\">" + std::to_string(counts.passed) + " passed, " +
          std::to_string(counts.failed) + " failed, " + std::to_string(counts.xfail) + " xfail, " +
          std::to_string(counts.errors) + " errors, " + std::to_string(counts.skipped) +
          " skipped</p>\n";
  const Environment& env = report.environment;
  html += "<p>" + Esc(env.backend) + ": " + Esc(env.renderer) + ", " + Esc(env.gl_version) +
          "; glslang " + Esc(env.glslang_version) + "; SPIRV-Tools " +
          Esc(env.spirv_tools_version) + "</p>\n";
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
    html += "<section class=\"submission\" data-submission=\"" + Esc(submission) + "\">\n<h2>" +
            (submission.empty() ? std::string("Cases") : Esc(submission)) + "</h2>\n";
    std::set<std::string> notes;  // once each, though every case of the shader carries them
    for (std::size_t i : by_submission[submission]) {
      notes.insert(report.cases[i].result.notes.begin(), report.cases[i].result.notes.end());
    }
    for (const std::string& note : notes) html += "<p class=\"note\">note: " + Esc(note) + "</p>\n";
    html +=
        "<table class=\"cases\">\n<tr><th>case</th><th>status</th><th>max error</th>"
        "<th>pixels outside</th><th>compared</th><th>fraction outside</th>"
        "<th>worst margin</th></tr>\n";
    for (std::size_t i : by_submission[submission]) html += Row(report.cases[i], i);
    html += "</table>\n";
    for (std::size_t i : by_submission[submission]) {
      if (HasDetails(report.cases[i])) html += Details(report.cases[i], i);
    }
    html += "</section>\n";
  }
  return html + "</body>\n</html>\n";
}

}  // namespace shadecheck
