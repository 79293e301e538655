#include "harness/cli/explain_command.h"

#include <cstdio>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/runner/runner.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

std::string Number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

std::string BandText(double lo, double hi) { return "[" + Number(lo) + ", " + Number(hi) + "]"; }

std::string BandText(const reference::Interval& band) {
  if (band.undefined()) return "undefined";
  std::string text = BandText(band.lo(), band.hi());
  if (band.may_be_nan()) text += " or NaN";
  return text;
}

std::string ValueText(const Value& value) {
  std::string text = std::string(TypeName(value.type)) + "(";
  for (int i = 0; i < ComponentCount(value.type); ++i) {
    if (i > 0) text += ", ";
    text += Number(value.v[static_cast<std::size_t>(i)]);
  }
  return text + ")";
}

std::string_view CoverageText(reference::Coverage coverage) {
  switch (coverage) {
    case reference::Coverage::kEmpty:
      return "empty (the clear colour)";
    case reference::Coverage::kCovered:
      return "covered";
    case reference::Coverage::kUncertain:
      return "uncertain (near a silhouette, a flat-colour edge or a depth tie): excluded";
  }
  return "?";
}

std::string_view InterpolationText(reference::Interpolation mode) {
  switch (mode) {
    case reference::Interpolation::kSmooth:
      return "smooth";
    case reference::Interpolation::kFlat:
      return "flat";
    case reference::Interpolation::kNoPerspective:
      return "noperspective";
  }
  return "?";
}

}  // namespace

void AddExplainCommand(CLI::App& app, ExplainArgs& args) {
  CLI::App* explain = app.add_subcommand(
      "explain", "Show the reference's values and bands at one pixel beside the shader's output");
  explain->add_option("case", args.case_id, "Case id, as reports print it")->required();
  explain->add_option("--pixel", args.pixel, "X,Y with row 0 at the bottom")->required();
  AddSuiteOptions(*explain, args.suite);
  explain->add_option("--renderer", args.renderer, kRendererHelp)
      ->check(CLI::IsMember(RendererNames()));
  explain->add_option("--shaders", args.shaders,
                      "Shader source folder(s), first wins (default: the suite's shaders/)");
}

int RunExplainCommand(const ExplainArgs& args) {
  int x = 0, y = 0;
  char comma = 0;
  std::istringstream pixel(args.pixel);
  if (!(pixel >> x >> comma >> y) || comma != ',' || !pixel.eof()) {
    return PrintError(Error{"error: --pixel takes X,Y (two integers), not '" + args.pixel + "'"});
  }
  auto loaded = LoadSuite(WithSuiteVariable(args.suite), args.shaders);
  if (!loaded) return PrintError(loaded.error());
  Suite suite = std::move(*loaded);
  const CaseSpec* spec = nullptr;
  for (const CaseSpec& c : suite.cases) {
    if (c.id == args.case_id) spec = &c;
  }
  if (spec == nullptr) {
    return PrintError(Error{"error: no case has the id '" + args.case_id + "'"});
  }

  auto renderer = CreateRenderer(args.renderer);
  if (!renderer) return PrintError(Labelled(renderer.error()));
  const Compiler compiler;
  Runner runner(compiler, **renderer);
  auto explained = runner.Explain(suite, *spec, x, y);
  if (!explained) return PrintError(Labelled(explained.error()));
  const PixelExplanation& e = *explained;
  std::cout << "case " << spec->id << " (" << spec->path << "), pixel (" << x << ", " << y
            << "), row 0 at the bottom\n"
            << "case verdict: " << StatusName(e.result.status) << "\n"
            << "coverage: " << CoverageText(e.coverage) << "\n";
  std::cout << "effects simulated:";
  for (const std::string& effect : e.result.effects) std::cout << " " << effect;
  std::cout << "\n";
  if (e.trace) {
    const reference::PixelTrace& t = *e.trace;
    std::cout << "fragment of object " << e.object << ", triangle " << t.triangle
              << ", barycentric (" << Number(t.barycentric[0]) << ", " << Number(t.barycentric[1])
              << ", " << Number(t.barycentric[2]) << ")\n\nuniforms the reference read:\n";
    for (const auto& [name, value] : e.uniforms) {
      if (name.starts_with("scene.")) continue;
      std::cout << "  " << name << " = " << ValueText(value) << "\n";
    }
    const auto& binding = suite.bindings.at(spec->shader);
    auto model = reference::MakeModel(*binding.model, e.uniforms);
    std::cout << "\ninterpolated varyings (value, band):\n";
    for (std::size_t k = 0; k < t.varyings.size(); ++k) {
      const std::string_view mode =
          model ? InterpolationText((*model)->varyings()[k]) : std::string_view("?");
      std::cout << "  [" << k << "] " << mode << "  " << Number(t.varyings[k]) << "  "
                << BandText(t.varying_bands[k]) << "\n";
    }
  } else {
    std::cout << "no triangle covers the pixel centre: the clear colour is expected\n";
  }
  std::cout << "\nchannel  reference          band                              shader         "
               "verdict\n";
  bool inside = true;
  for (std::size_t c = 0; c < 4; ++c) {
    const double actual = e.actual[c];
    std::string band = "-";
    std::string verdict = "-";
    if (e.band) {
      const double lo = e.band->lo[c];
      const double hi = e.band->hi[c];
      band = e.band->undefined ? std::string("undefined") : BandText(lo, hi);
      const bool ok = e.band->undefined ||
                      (std::isnan(actual) ? e.band->may_be_nan : lo <= actual && actual <= hi);
      const double margin = std::min(actual - lo, hi - actual);
      verdict = ok ? "inside, margin " + Number(margin) : "OUTSIDE by " + Number(-margin);
      inside = inside && ok;
    }
    std::printf("  %-6s %-18s %-33s %-14s %s\n", std::string(ChannelName(static_cast<int>(c))).c_str(),
                Number(e.expected[static_cast<int>(c)]).c_str(), band.c_str(),
                Number(actual).c_str(), verdict.c_str());
  }
  std::fflush(stdout);
  if (e.band && e.trace) {
    // How much of the band the arithmetic makes (docs/numerics.md#cost-and-tightness).
    const reference::PixelBand& arithmetic = e.trace->arithmetic_band;
    std::cout << "of which the arithmetic alone (the varyings without interpolation and position "
                 "error):";
    if (arithmetic.undefined) {
      std::cout << " undefined";
    } else {
      for (std::size_t c = 0; c < 4; ++c) {
        std::cout << " " << ChannelName(static_cast<int>(c)) << " "
                  << BandText(arithmetic.lo[c], arithmetic.hi[c]);
      }
    }
    std::cout << "\n";
  }
  if (e.band && !e.branches.empty()) {
    // The table shows the hull; the band is the union of the branches' (docs/numerics.md).
    std::cout << "\nthe band is the union of " << e.branches.size()
              << " branch combinations' bands (undecided comparisons in order of appearance), "
                 "all four channels in one of them:\n";
    bool held = false;
    for (const reference::BranchBand& branch : e.branches) {
      std::string name;
      for (int i = 0; i < branch.choices.count; ++i) {
        const bool taken = ((branch.choices.choices >> i) & 1u) != 0;
        name += (i > 0 ? ", " : "") + std::string("comparison ") + std::to_string(i + 1) +
                (taken ? " true" : " false");
      }
      std::cout << "  " << name << ":";
      bool holds = !branch.band.undefined;
      for (std::size_t c = 0; c < 4; ++c) {
        const double actual = e.actual[c];
        const double lo = branch.band.lo[c];
        const double hi = branch.band.hi[c];
        std::cout << " " << ChannelName(static_cast<int>(c)) << " " << BandText(lo, hi);
        holds =
            holds && (std::isnan(actual) ? branch.band.may_be_nan : lo <= actual && actual <= hi);
      }
      std::cout << (branch.band.undefined ? "  undefined" : "")
                << (holds || branch.band.undefined ? "  holds the shader's colour\n"
                                                   : "  does not hold it\n");
      held = held || holds || branch.band.undefined;
    }
    inside = held;
    std::cout << "pixel verdict: " << (held ? "inside the union" : "OUTSIDE every branch") << "\n";
  }
  if (e.band) {
    std::cout << "pixel flags: " << (e.band->ambiguous ? "ambiguous " : "")
              << (e.band->hulled ? "hulled (too many undecided comparisons: their hull) " : "")
              << (e.band->undefined ? "undefined " : "")
              << (!e.band->ambiguous && !e.band->undefined ? "none" : "") << "\n";
  }
  const bool excluded = e.coverage == reference::Coverage::kUncertain;
  return excluded || inside ? kExitPass : kExitFail;
}

}  // namespace shadecheck
