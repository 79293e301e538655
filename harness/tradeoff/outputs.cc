#include "harness/tradeoff/outputs.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "harness/csv/csv_writer.h"
#include "harness/io/atomic_file.h"
#include "harness/tradeoff/plot.h"

namespace shadecheck::tradeoff {
namespace {

namespace fs = std::filesystem;

constexpr double kMillisecondsPerSecond = 1000.0;
// The size the conclusions are drawn at when measured: the one docs/tradeoff.md quotes.
constexpr int kPreferredConclusionSize = 256;

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

std::string SweepCsv(const std::vector<SweepRow>& rows) {
  std::string out = csv::Record(std::vector<std::string>{"shader", "size", "tessellation",
                                                         "triangles", "render_ms", "max_abs",
                                                         "rmse", "psnr_db", "fraction_over"});
  for (const SweepRow& r : rows) {
    out += csv::Record(std::vector<std::string>{
        r.shader, std::to_string(r.size), std::to_string(r.tessellation),
        std::to_string(r.triangles), Format("%.4g", r.render_seconds * kMillisecondsPerSecond),
        Format("%.6g", r.error.max_abs), Format("%.6g", r.error.rmse), Format("%.4g", r.error.psnr),
        Format("%.6g", r.error.fraction_over)});
  }
  return out;
}

std::string SweepTable(const std::vector<SweepRow>& rows) {
  std::string out =
      "| shading | size | tessellation | triangles | render ms | max abs | RMSE | PSNR dB | "
      "off > 1/255 |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SweepRow& r : rows) {
    out += "| " + r.shader + " | " + std::to_string(r.size) + "² | " +
           std::to_string(r.tessellation) + "×" + std::to_string(r.tessellation) + " | " +
           std::to_string(r.triangles) + " | " +
           Format("%.3g", r.render_seconds * kMillisecondsPerSecond) + " | " +
           Format("%.3g", r.error.max_abs) + " | " + Format("%.3g", r.error.rmse) + " | " +
           Format("%.1f", r.error.psnr) + " | " + Format("%.1f%%", r.error.fraction_over * 100) +
           " |\n";
  }
  return out;
}

std::string Conclusions(const std::vector<SweepRow>& rows) {
  const int size = ConclusionSize(rows);
  const auto find = [&rows, size](std::string_view shader, int tessellation) -> const SweepRow* {
    for (const SweepRow& r : rows) {
      if (r.shader == shader && r.size == size && r.tessellation == tessellation) return &r;
    }
    return nullptr;
  };
  std::vector<std::string> others;
  for (const SweepRow& r : rows) {
    if (r.shader != kYardstick &&
        std::find(others.begin(), others.end(), r.shader) == others.end()) {
      others.push_back(r.shader);
    }
  }
  const std::string at = " at " + std::to_string(size) + "²";
  std::string out;
  for (const int t : kYardstickTessellations) {
    const SweepRow* yardstick = find(kYardstick, t);
    if (yardstick == nullptr) continue;
    const std::string mesh = std::to_string(t) + "×" + std::to_string(t);
    out += "- Phong with " + mesh + " quads" + at + ": RMSE " +
           Format("%.3g", yardstick->error.rmse) + " in " +
           Format("%.3g", yardstick->render_seconds * kMillisecondsPerSecond) + " ms.\n";
    for (const std::string& shader : others) {
      const SweepRow* reached = nullptr;
      int largest = 0;
      for (const SweepRow& r : rows) {
        if (r.shader != shader || r.size != size) continue;
        largest = std::max(largest, r.tessellation);
        if (r.error.rmse <= yardstick->error.rmse &&
            (reached == nullptr || r.tessellation < reached->tessellation)) {
          reached = &r;
        }
      }
      if (reached == nullptr) {
        out += "  - " + shader + " does not reach it with up to " + std::to_string(largest) + "×" +
               std::to_string(largest) + " quads.\n";
        continue;
      }
      out += "  - " + shader + " needs " + std::to_string(reached->tessellation) + "×" +
             std::to_string(reached->tessellation) + " quads (RMSE " +
             Format("%.3g", reached->error.rmse) + "), at " +
             Format("%.2f", reached->render_seconds / yardstick->render_seconds) +
             "× Phong's time.\n";
    }
  }
  return out;
}

std::string IdealCsv(const std::vector<IdealRow>& ideals) {
  std::string out = csv::Record(std::vector<std::string>{"formula", "size", "ray_cast_ms"});
  for (const IdealRow& i : ideals) {
    out += csv::Record(std::vector<std::string>{
        i.formula, std::to_string(i.size), Format("%.4g", i.seconds * kMillisecondsPerSecond)});
  }
  return out;
}

std::string IdealTable(const std::vector<IdealRow>& ideals) {
  std::string out = "| ideal reference | size | ray-cast ms |\n|---|---:|---:|\n";
  for (const IdealRow& i : ideals) {
    out += "| " + i.formula + " | " + std::to_string(i.size) + "² | " +
           Format("%.3g", i.seconds * kMillisecondsPerSecond) + " |\n";
  }
  return out;
}

std::string CostCsv(const std::vector<VariantCost>& costs) {
  std::string out = csv::Record(std::vector<std::string>{"variant", "suite_s", "mutate_s", "cases",
                                                         "cases_wrong", "scored", "missed"});
  for (const VariantCost& c : costs) {
    out += csv::Record(std::vector<std::string>{
        c.variant, Format("%.4g", c.suite_seconds), Format("%.4g", c.mutate_seconds),
        std::to_string(c.cases), std::to_string(c.cases_wrong), std::to_string(c.scored),
        std::to_string(c.missed)});
  }
  return out;
}

std::string CostTable(const std::vector<VariantCost>& costs) {
  if (costs.empty()) return "";
  std::string out =
      "| harness looks with | suite s | × | mutation check s | × | cases wrong | mutants "
      "missed |\n|---|---:|---:|---:|---:|---:|---:|\n";
  const VariantCost& first = costs.front();
  for (const VariantCost& c : costs) {
    out += "| " + c.variant + " | " + Format("%.3g", c.suite_seconds) + " | " +
           Format("%.2f", first.suite_seconds > 0 ? c.suite_seconds / first.suite_seconds : 0) +
           " | " + Format("%.3g", c.mutate_seconds) + " | " +
           Format("%.2f", first.mutate_seconds > 0 ? c.mutate_seconds / first.mutate_seconds : 0) +
           " | " + std::to_string(c.cases_wrong) + " of " + std::to_string(c.cases) + " | " +
           std::to_string(c.missed) + " of " + std::to_string(c.scored) + " |\n";
  }
  for (const VariantCost& c : costs) {
    if (c.wrong_cases.empty()) continue;
    out += "\nCases wrong with " + c.variant + ":";
    for (const std::string& id : c.wrong_cases) out += " `" + id + "`";
    out += "\n";
  }
  for (const VariantCost& c : costs) {
    for (const std::string& why : c.unmeasured) {
      out += "\n" + c.variant + ": mutation check not run: " + why + "\n";
    }
  }
  return out;
}

int ConclusionSize(const std::vector<SweepRow>& rows) {
  std::map<int, std::set<int>> tessellations;
  for (const SweepRow& r : rows) tessellations[r.size].insert(r.tessellation);
  if (tessellations.contains(kPreferredConclusionSize)) return kPreferredConclusionSize;
  int best = 0;
  std::size_t most = 0;
  for (const auto& [size, set] : tessellations) {
    if (set.size() > most) {
      most = set.size();
      best = size;
    }
  }
  return best;
}

Result<Plot> WriteOutputs(const fs::path& dir, const SweepResult& sweep,
                          const std::vector<std::string>& shaders,
                          const std::vector<VariantCost>& costs, const RunNotes& notes,
                          const std::optional<fs::path>& gnuplot) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return Fail(dir.string() + ": cannot create: " + error.message());
  const std::vector<SweepRow>& rows = sweep.rows;
  const std::string sweep_table = SweepTable(rows);
  const std::string cost_table = CostTable(costs);
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"tradeoff.csv", SweepCsv(rows)},
           {"tradeoff.md", sweep_table},
           {"ideal.csv", IdealCsv(sweep.ideals)},
           {"harness_cost.csv", CostCsv(costs)},
           {"tradeoff.dat", PlotData(rows, shaders)},
           {"tradeoff.gp", PlotScript("tradeoff.dat", rows, shaders, sweep.ideals, "tradeoff.png",
                                      "tradeoff.svg")}}) {
    if (auto ok = WriteFileAtomically(dir / name, text); !ok) return std::unexpected(ok.error());
  }
  const Plot plot = gnuplot ? Plot::kDrawn : Plot::kNoGnuplot;
  if (gnuplot) {
    if (auto drawn = RunGnuplot(*gnuplot, dir, "tradeoff.gp"); !drawn) {
      return std::unexpected(drawn.error());
    }
  } else {
    for (const char* stale : {"tradeoff.png", "tradeoff.svg"}) fs::remove(dir / stale, error);
  }
  std::string index = "# Accuracy against time\n\n";
  index += "Regenerate with `" + notes.command +
           "`. Times are the CPU time of one render, the "
           "median of " +
           std::to_string(notes.rounds * notes.repetitions) + " per point (" +
           std::to_string(notes.rounds) + " rounds over the whole grid, " +
           std::to_string(notes.repetitions) + " timed renders per point in each after " +
           std::to_string(kWarmUpRenders) +
           " untimed), with LP_NUM_THREADS=" + std::to_string(notes.threads) + " on " +
           notes.gl_renderer + ", " + notes.gl_version +
           ", from one run; compare them as ratios (docs/tradeoff.md).\n\n";
  if (plot == Plot::kDrawn) {
    index += "![RMSE against render time](tradeoff.png)\n\n([SVG](tradeoff.svg), data: ";
  } else {
    index += "No plot: gnuplot was not found. Install it (`" + std::string(kGnuplotInstall) +
             "`) and run `gnuplot tradeoff.gp` in this folder to draw tradeoff.png and "
             "tradeoff.svg from tradeoff.dat.\n\n(Data: ";
  }
  index +=
      "[tradeoff.csv](tradeoff.csv), [ideal.csv](ideal.csv), "
      "[harness_cost.csv](harness_cost.csv))\n\n";
  index += "## Conclusions\n\n" + Conclusions(rows) + "\n";
  index += "## Shading models against the ideal\n\n" + sweep_table;
  index += "\n## What the ideal reference costs\n\n" + IdealTable(sweep.ideals);
  if (!costs.empty()) index += "\n## What the harness's accuracy costs\n\n" + cost_table;
  if (auto ok = WriteFileAtomically(dir / "index.md", index); !ok)
    return std::unexpected(ok.error());
  return plot;
}

}  // namespace shadecheck::tradeoff
