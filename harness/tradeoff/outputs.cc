#include "harness/tradeoff/outputs.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace shadecheck::tradeoff {
namespace {

namespace fs = std::filesystem;

constexpr double kMillisecondsPerSecond = 1000.0;
// Plot size in pixels: wide enough for five legend entries beside the lines.
constexpr int kPlotWidth = 900;
constexpr int kPlotHeight = 600;
// The size the plot shows when measured: the one docs/tradeoff.md draws its conclusions at.
constexpr int kPreferredPlotSize = 256;

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string Csv(const std::string& text) {
  return text.find(',') == std::string::npos ? text : "\"" + text + "\"";
}

std::string Quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

Result<void> WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) return Fail(path.string() + ": cannot write");
  return {};
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string SweepCsv(const std::vector<SweepRow>& rows) {
  std::string out =
      "shader,size,tessellation,triangles,render_ms,max_abs,rmse,psnr_db,fraction_over\n";
  for (const SweepRow& r : rows) {
    out += r.shader + "," + std::to_string(r.size) + "," + std::to_string(r.tessellation) + "," +
           std::to_string(r.triangles) + "," +
           Format("%.4g", r.render_seconds * kMillisecondsPerSecond) + "," +
           Format("%.6g", r.error.max_abs) + "," + Format("%.6g", r.error.rmse) + "," +
           Format("%.4g", r.error.psnr) + "," + Format("%.6g", r.error.fraction_over) + "\n";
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
  const int size = PlotSize(rows);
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

std::string CostCsv(const std::vector<VariantCost>& costs) {
  std::string out = "variant,suite_s,mutate_s,cases,cases_wrong,scored,missed\n";
  for (const VariantCost& c : costs) {
    out += Csv(c.variant) + "," + Format("%.4g", c.suite_seconds) + "," +
           Format("%.4g", c.mutate_seconds) + "," + std::to_string(c.cases) + "," +
           std::to_string(c.cases_wrong) + "," + std::to_string(c.scored) + "," +
           std::to_string(c.missed) + "\n";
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

int PlotSize(const std::vector<SweepRow>& rows) {
  std::map<int, std::set<int>> tessellations;
  for (const SweepRow& r : rows) tessellations[r.size].insert(r.tessellation);
  if (tessellations.contains(kPreferredPlotSize)) return kPreferredPlotSize;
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

std::string PlotData(const std::vector<SweepRow>& rows, const std::vector<std::string>& shaders) {
  const int size = PlotSize(rows);
  std::string out;
  for (const std::string& shader : shaders) {
    out += "# " + shader + " at " + std::to_string(size) + "x" + std::to_string(size) +
           ": render_ms rmse tessellation\n";
    for (const SweepRow& r : rows) {
      if (r.shader != shader || r.size != size) continue;
      out += Format("%.6g", r.render_seconds * kMillisecondsPerSecond) + " " +
             Format("%.6g", r.error.rmse) + " " + std::to_string(r.tessellation) + "\n";
    }
    out += "\n\n";
  }
  return out;
}

std::string PlotScript(const std::string& data_file, const std::vector<std::string>& shaders,
                       int size, const std::string& png_file, const std::string& svg_file) {
  std::string plot = "plot ";
  for (std::size_t i = 0; i < shaders.size(); ++i) {
    if (i > 0) plot += ", \\\n     ";
    plot += "'" + data_file + "' index " + std::to_string(i) +
            " using 1:2 with linespoints lw 2 pt 7 title '" + shaders[i] + "'";
  }
  const std::string size_text = std::to_string(kPlotWidth) + "," + std::to_string(kPlotHeight);
  std::string script = "# Generated by shadecheck tradeoff; draws " + data_file + ".\n";
  script += "set title 'RMSE against the ideal vs median render time at " + std::to_string(size) +
            "x" + std::to_string(size) + ": one point per tessellation, coarsest on the left'\n";
  script += "set xlabel 'median render time (ms)'\nset ylabel 'RMSE against the ideal'\n";
  script += "set logscale xy\nset grid\nset key outside right\n";
  script += "set terminal pngcairo noenhanced size " + size_text + "\nset output '" + png_file +
            "'\n" + plot + "\n";
  script +=
      "set terminal svg noenhanced size " + size_text + "\nset output '" + svg_file + "'\nreplot\n";
  script += "unset output\n";
  return script;
}

Result<void> WriteOutputs(const fs::path& dir, const std::vector<SweepRow>& rows,
                          const std::vector<std::string>& shaders,
                          const std::vector<VariantCost>& costs, const RunNotes& notes) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return Fail(dir.string() + ": cannot create: " + error.message());
  const int size = PlotSize(rows);
  const std::string sweep_table = SweepTable(rows);
  const std::string cost_table = CostTable(costs);
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"tradeoff.csv", SweepCsv(rows)},
           {"tradeoff.md", sweep_table},
           {"harness_cost.csv", CostCsv(costs)},
           {"tradeoff.dat", PlotData(rows, shaders)},
           {"tradeoff.gp",
            PlotScript("tradeoff.dat", shaders, size, "tradeoff.png", "tradeoff.svg")}}) {
    if (auto ok = WriteText(dir / name, text); !ok) return ok;
  }
  const std::string command = "cd " + Quoted(dir.string()) + " && " + Quoted(SHADECHECK_GNUPLOT) +
                              " tradeoff.gp > gnuplot.log 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : status;
    return Fail((dir / "tradeoff.gp").string() + ": gnuplot failed (exit " + std::to_string(code) +
                "): " + ReadText(dir / "gnuplot.log"));
  }
  fs::remove(dir / "gnuplot.log", error);  // kept only to explain a failure
  std::string index = "# Accuracy against time\n\n";
  index += "Regenerate with `" + notes.command + "`. Times are medians of " +
           std::to_string(notes.repetitions) +
           " renders with LP_NUM_THREADS=" + std::to_string(notes.threads) + " on " +
           notes.gl_renderer + ", " + notes.gl_version +
           ", from one run; compare them as ratios.\n\n";
  index +=
      "![RMSE against render time](tradeoff.png)\n\n([SVG](tradeoff.svg), data: "
      "[tradeoff.csv](tradeoff.csv), [harness_cost.csv](harness_cost.csv))\n\n";
  index += "## Conclusions\n\n" + Conclusions(rows) + "\n";
  index += "## Shading models against the ideal\n\n" + sweep_table;
  if (!costs.empty()) index += "\n## What the harness's accuracy costs\n\n" + cost_table;
  return WriteText(dir / "index.md", index);
}

}  // namespace shadecheck::tradeoff
