// report.html opened in real headless Chromium: every image loads (on its checkerboard), every
// case has its row, every status its count, and an --inline-images page needs no images/ folder.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "harness/report/report_writer.h"
#include "tests/support/cli_runner.h"
#include "tests/support/sample_report.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::Slurp;

// Debian's package; scripts/setup installs it.
constexpr const char* kChromium = "/usr/bin/chromium";

// Appended to a copy of the report: once the page has loaded, writes one line per <img> into the
// DOM ("LOADED src" when its bytes decoded, "BROKEN src" otherwise; a data: URI as "data:" and
// its scheme, then " on checkerboard" when a conic gradient is drawn behind it) for --dump-dom.
constexpr std::string_view kProbe = R"(<script>
window.addEventListener('load', () => {
  const probe = document.createElement('pre');
  probe.id = 'image-probe';
  probe.textContent = Array.from(document.images, img => {
    const src = img.getAttribute('src');
    return (img.complete && img.naturalWidth > 0 ? 'LOADED ' : 'BROKEN ') +
        (src.startsWith('data:') ? src.substring(0, src.indexOf(',')) : src) +
        (getComputedStyle(img).backgroundImage.includes('conic-gradient') ? ' on checkerboard'
                                                                          : '');
  }).join('\n');
  document.body.appendChild(probe);
});
</script>
)";

// Chromium's DOM of `page` after load; stderr goes to `log`.
std::string DumpDom(const fs::path& page, const fs::path& profile, const fs::path& log) {
  const std::string command =
      std::string(kChromium) +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --virtual-time-budget=10000 --user-data-dir=" +
      Quote(profile.string()) + " --dump-dom " + Quote("file://" + fs::absolute(page).string()) +
      " 2>" + Quote(log.string());
  std::string dom;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return dom;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) dom.append(buffer, n);
  pclose(pipe);
  return dom;
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// What Chromium made of `page` (a report.html) with kProbe added: the DOM, and the probe's lines.
struct Rendered {
  std::string dom;
  std::string probe;
};

// Loads a copy of `page` with the probe, beside it, in Chromium; `scratch` holds its profile.
Rendered Render(const fs::path& page, const TempFolder& scratch) {
  std::string html = Slurp(page);
  html.insert(html.rfind("</body>"), kProbe);
  const fs::path probed = page.parent_path() / "probe.html";
  std::ofstream(probed, std::ios::binary) << html;
  fs::create_directories(scratch.root() / "profile");
  Rendered rendered;
  rendered.dom = DumpDom(probed, scratch.root() / "profile", scratch.root() / "chromium.log");
  const std::string open = "<pre id=\"image-probe\">";
  const std::size_t begin = rendered.dom.find(open);
  EXPECT_NE(begin, std::string::npos)
      << "Chromium did not run the page: " << Slurp(scratch.root() / "chromium.log");
  if (begin == std::string::npos) return rendered;
  // One line per image, each ending with a newline.
  rendered.probe = rendered.dom.substr(begin + open.size(),
                                       rendered.dom.find("</pre>", begin) - begin - open.size()) +
                   "\n";
  return rendered;
}

// The image paths report.json names.
std::set<std::string> ImagesOf(const nlohmann::json& report) {
  std::set<std::string> images;
  for (const auto& c : report["cases"]) {
    if (!c.contains("images")) continue;
    for (const auto& [kind, path] : c["images"].items()) images.insert(path.get<std::string>());
  }
  return images;
}

void ExpectChromium() {
  ASSERT_TRUE(fs::exists(kChromium))
      << kChromium << " is missing: the HTML report test needs Debian's chromium package "
      << "(scripts/setup installs it: apt-get install chromium)";
}

TEST(ReportHtml, EveryImageLoadsAndEveryCaseHasARowInChromium) {
  ExpectChromium();
  const TempFolder scratch;
  const fs::path report = scratch.root() / "report with space";
  // The lecture's defects fail as expected (xfail) and so come with images; the ambient cases pass.
  const testing::Outcome run = testing::RunShadecheck(
      scratch.root(), "run --filter '[ad]*' --report-dir " + Quote(report.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  const std::set<std::string> images = ImagesOf(json);
  ASSERT_GE(images.size(), 6u) << "the run should have failing cases with images";

  const Rendered page = Render(report / "report.html", scratch);
  for (const std::string& image : images) {
    EXPECT_THAT(page.probe, ::testing::HasSubstr("LOADED " + image + " on checkerboard\n"))
        << image;
  }
  EXPECT_EQ(Count(page.probe, "LOADED "), static_cast<int>(images.size())) << page.probe;
  EXPECT_EQ(Count(page.probe, "BROKEN "), 0) << page.probe;
  EXPECT_EQ(Count(page.dom, "<tr class=\"case "), static_cast<int>(json["cases"].size()));
  for (const auto& c : json["cases"]) {
    EXPECT_THAT(page.dom, ::testing::HasSubstr("data-case=\"" + c["id"].get<std::string>() + "\""));
  }
}

// Images with a translucent half, as the SampleCase paths name them.
void WriteSampleImages(const Report& report, const fs::path& dir) {
  constexpr int kSize = 8;
  std::vector<float> rgba;
  for (int i = 0; i < kSize * kSize; ++i)
    rgba.insert(rgba.end(), {0.8f, 0.3f, 0.1f, i % 2 ? 1.0f : 0.25f});
  for (const ReportCase& reported : report.cases) {
    for (const std::string* path :
         {&reported.images.expected, &reported.images.actual, &reported.images.heatmap}) {
      if (path->empty()) continue;
      fs::create_directories((dir / *path).parent_path());
      ASSERT_TRUE(WritePng(dir / *path, kSize, kSize, rgba)) << *path;
    }
  }
}

TEST(ReportHtml, ACaseOfEveryStatusHasItsCountRowAndDetailsInChromium) {
  ExpectChromium();
  const TempFolder scratch;
  const fs::path dir = scratch.root() / "report";
  const Report report = testing::EveryStatusReport();
  WriteSampleImages(report, dir);
  ASSERT_TRUE(WriteReportFiles(report, dir));
  const auto json = nlohmann::json::parse(Slurp(dir / "report.json"));
  const std::set<std::string> images = ImagesOf(json);
  ASSERT_EQ(images.size(), 6u);

  const Rendered page = Render(dir / "report.html", scratch);
  EXPECT_EQ(Count(page.probe, "LOADED "), static_cast<int>(images.size())) << page.probe;
  EXPECT_EQ(Count(page.probe, " on checkerboard"), static_cast<int>(images.size())) << page.probe;
  EXPECT_EQ(Count(page.dom, "<tr class=\"case "), static_cast<int>(report.cases.size()));
  std::set<std::string> statuses;
  for (const ReportCase& reported : report.cases)
    statuses.insert(std::string(StatusName(reported.result.status)));
  for (const StatusRow& row : kStatuses) {
    const std::string status(row.spelling);
    EXPECT_TRUE(statuses.contains(status)) << "the report lacks a case of " << status;
    EXPECT_THAT(page.dom, ::testing::HasSubstr(">1 " + std::string(row.count_name) + "</span>"))
        << row.count_name;
    EXPECT_THAT(page.dom, ::testing::HasSubstr("<tr class=\"case status-" + status + " "))
        << status;
  }
  // A section for every case but the pass and the skip, in the rows' order; the pass comes last.
  EXPECT_EQ(Count(page.dom, "<div class=\"detail\""), static_cast<int>(report.cases.size()) - 2);
  const std::size_t first_row = page.dom.find("<tr class=\"case ");
  EXPECT_EQ(page.dom.find("<tr class=\"case status-pass "), page.dom.rfind("<tr class=\"case "));
  EXPECT_EQ(page.dom.find("<tr class=\"case status-fail "), first_row);  // the run's 2nd case
  EXPECT_GT(page.dom.find("data-case=\"ambient/basic\""),
            page.dom.find("data-case=\"status/missing\""));
}

TEST(ReportHtml, AnInlineImagesPageShowsItsImagesWithoutItsFolderInChromium) {
  ExpectChromium();
  const TempFolder scratch;
  const fs::path report = scratch.root() / "report";
  const testing::Outcome run = testing::RunShadecheck(
      scratch.root(),
      "run --filter 'directional/defects/directional_ungated*' --inline-images --report-dir " +
          Quote(report.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::set<std::string> images =
      ImagesOf(nlohmann::json::parse(Slurp(report / "report.json")));
  ASSERT_GE(images.size(), 3u) << "the expected failures should come with images";

  // The page alone in a folder of its own: no images/ beside it.
  const fs::path alone = scratch.root() / "alone";
  fs::create_directories(alone);
  fs::copy_file(report / "report.html", alone / "report.html");
  const Rendered page = Render(alone / "report.html", scratch);
  EXPECT_EQ(Count(page.probe, "LOADED data:image/png;base64 on checkerboard"),
            static_cast<int>(images.size()))
      << page.probe;
  EXPECT_EQ(Count(page.probe, "BROKEN "), 0) << page.probe;
  EXPECT_THAT(page.dom, ::testing::HasSubstr("Self-contained"));

  // The same run's page without --inline-images, alone, cannot show them: the check above can fail.
  const testing::Outcome linked = testing::RunShadecheck(
      scratch.root(), "run --filter 'directional/defects/directional_ungated*' --report-dir " +
                          Quote(report.string()));
  ASSERT_EQ(linked.exit_code, 0) << linked.err;
  fs::copy_file(report / "report.html", alone / "report.html",
                fs::copy_options::overwrite_existing);
  const Rendered broken = Render(alone / "report.html", scratch);
  EXPECT_EQ(Count(broken.probe, "BROKEN images/"), static_cast<int>(images.size())) << broken.probe;
}

}  // namespace
}  // namespace shadecheck
