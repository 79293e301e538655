// report.html opened in real headless Chromium: every image loads, every case has its row.
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::Slurp;

// Debian's package; scripts/setup installs it.
constexpr const char* kChromium = "/usr/bin/chromium";

// Appended to a copy of the report: once the page has loaded, writes one line per <img> into the
// DOM ("LOADED src" when its bytes decoded, "BROKEN src" otherwise) for --dump-dom to show.
constexpr std::string_view kProbe = R"(<script>
window.addEventListener('load', () => {
  const probe = document.createElement('pre');
  probe.id = 'image-probe';
  probe.textContent = Array.from(document.images, img =>
      (img.complete && img.naturalWidth > 0 ? 'LOADED ' : 'BROKEN ') + img.getAttribute('src'))
      .join('\n');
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

TEST(ReportHtml, EveryImageLoadsAndEveryCaseHasARowInChromium) {
  ASSERT_TRUE(fs::exists(kChromium))
      << kChromium << " is missing: the HTML report test needs Debian's chromium package "
      << "(scripts/setup installs it: apt-get install chromium)";
  const TempFolder scratch;
  const fs::path report = scratch.root() / "report with space";
  // The lecture's defects fail as expected (xfail) and so come with images; the ambient cases pass.
  const testing::Outcome run = testing::RunShadecheck(
      scratch.root(), "run --filter '[ad]*' --report-dir " + Quote(report.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(Slurp(report / "report.json"));
  std::set<std::string> images;
  for (const auto& c : json["cases"]) {
    if (!c.contains("images")) continue;
    for (const auto& [kind, path] : c["images"].items()) images.insert(path.get<std::string>());
  }
  ASSERT_GE(images.size(), 6u) << "the run should have failing cases with images";

  std::string page = Slurp(report / "report.html");
  page.insert(page.rfind("</body>"), kProbe);
  scratch.Write("report with space/probe.html", page);
  fs::create_directories(scratch.root() / "profile");
  const std::string dom =
      DumpDom(report / "probe.html", scratch.root() / "profile", scratch.root() / "chromium.log");
  const std::string open = "<pre id=\"image-probe\">";
  const std::size_t begin = dom.find(open);
  ASSERT_NE(begin, std::string::npos)
      << "Chromium did not run the page: " << Slurp(scratch.root() / "chromium.log");
  const std::string probe =
      dom.substr(begin + open.size(), dom.find("</pre>", begin) - begin - open.size());
  for (const std::string& image : images) {
    EXPECT_THAT(probe, ::testing::HasSubstr("LOADED " + image)) << image;
  }
  EXPECT_EQ(Count(probe, "LOADED "), static_cast<int>(images.size())) << probe;
  EXPECT_EQ(Count(probe, "BROKEN "), 0) << probe;
  EXPECT_EQ(Count(dom, "<tr class=\"case "), static_cast<int>(json["cases"].size()));
  for (const auto& c : json["cases"]) {
    EXPECT_THAT(dom, ::testing::HasSubstr("data-case=\"" + c["id"].get<std::string>() + "\""));
  }
}

}  // namespace
}  // namespace shadecheck
