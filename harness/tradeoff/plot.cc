#include "harness/tradeoff/plot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <set>

#include "harness/io/file_reader.h"

namespace shadecheck::tradeoff {
namespace {

namespace fs = std::filesystem;

constexpr double kMillisecondsPerSecond = 1000.0;
// One panel's size in pixels: room for the legend beside the plot and a label at every point.
constexpr int kPanelWidth = 900;
constexpr int kPanelHeight = 520;
// Panels per row when there are several sizes.
constexpr int kPanelColumns = 2;
// How far the time axis reaches beyond the slowest and fastest mark, as a factor: room for the
// labels beside the outermost points.
constexpr double kTimeMargin = 1.6;

std::string Number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string ShellQuoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// gnuplot's log of a failed plot: a few lines; more is cut off rather than read.
constexpr FileKind kGnuplotLog{"gnuplot's log", std::uint64_t{1} << 20};

std::string ReadLog(const fs::path& path) {
  auto text = ReadFile(path, kGnuplotLog);
  return text ? *text : text.error().message;
}

// The decades [10^floor(log10 low), 10^ceil(log10 high)] around the positive `values`.
std::pair<double, double> Decades(const std::vector<double>& values) {
  double low = 0.0;
  double high = 0.0;
  for (const double v : values) {
    if (!(v > 0.0) || !std::isfinite(v)) continue;
    low = low == 0.0 ? v : std::min(low, v);
    high = std::max(high, v);
  }
  if (low == 0.0) return {1e-6, 1.0};
  return {std::pow(10.0, std::floor(std::log10(low))), std::pow(10.0, std::ceil(std::log10(high)))};
}

// The name of the data block holding `ideals[i]`'s vertical line.
std::string IdealBlock(std::size_t i) { return "$ideal" + std::to_string(i); }

// One data block per ideal: its ray-cast time from the bottom to the top of the y range.
std::string IdealBlocks(const std::vector<IdealRow>& ideals, double y_low, double y_high) {
  std::string out;
  for (std::size_t i = 0; i < ideals.size(); ++i) {
    const std::string ms = Number(ideals[i].seconds * kMillisecondsPerSecond);
    out += IdealBlock(i) + " << EOD\n" + ms + " " + Number(y_low) + "\n" + ms + " " +
           Number(y_high) + "\nEOD\n";
  }
  return out;
}

// The commands drawing every panel, for the current terminal.
std::string Panels(const std::string& data_file, const std::vector<SweepRow>& rows,
                   const std::vector<std::string>& shaders, const std::vector<IdealRow>& ideals) {
  const std::vector<int> sizes = PlotSizes(rows);
  const int columns = sizes.size() > 1 ? kPanelColumns : 1;
  const int panel_rows = static_cast<int>((sizes.size() + columns - 1) / columns);
  std::vector<std::string> formulas;  // in order of first use: one dash type each
  for (const IdealRow& ideal : ideals) {
    if (std::find(formulas.begin(), formulas.end(), ideal.formula) == formulas.end()) {
      formulas.push_back(ideal.formula);
    }
  }
  std::string out = "set multiplot layout " + std::to_string(panel_rows) + "," +
                    std::to_string(columns) +
                    " title \"RMSE against the ideal vs median CPU time per render\\n{/*0.8 Each "
                    "point is labelled "
                    "with its tessellation N (N×N quads).}\\n{/*0.8 Dashed: each ideal reference "
                    "(RMSE 0) at its ray-cast time.}\"\n";
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const int size = sizes[i];
    double x_low = 0.0;
    double x_high = 0.0;
    const auto widen = [&x_low, &x_high](double ms) {
      if (!(ms > 0.0)) return;
      x_low = x_low == 0.0 ? ms : std::min(x_low, ms);
      x_high = std::max(x_high, ms);
    };
    for (const SweepRow& r : rows) {
      if (r.size == size) widen(r.render_seconds * kMillisecondsPerSecond);
    }
    std::string marks;
    for (std::size_t k = 0; k < ideals.size(); ++k) {
      const IdealRow& ideal = ideals[k];
      if (ideal.size != size) continue;
      const double ms = ideal.seconds * kMillisecondsPerSecond;
      widen(ms);
      const auto formula = std::find(formulas.begin(), formulas.end(), ideal.formula);
      char text[32];
      std::snprintf(text, sizeof text, "%.3g", ms);
      marks += ", \\\n     " + IdealBlock(k) + " using 1:2 with lines dashtype " +
               std::to_string(2 + (formula - formulas.begin())) +
               " lw 1.5 lc rgb '#404040' title 'ideal, " + ideal.formula + ": " + text + " ms'";
    }
    out += "set title '" + std::to_string(size) + "×" + std::to_string(size) + " pixels'\n";
    if (x_low > 0.0) {
      out +=
          "set xrange [" + Number(x_low / kTimeMargin) + ":" + Number(x_high * kTimeMargin) + "]\n";
    }
    std::string plot = "plot ";
    for (std::size_t s = 0; s < shaders.size(); ++s) {
      const std::string index = std::to_string(i * shaders.size() + s);
      const std::string type = std::to_string(s + 1);
      if (s > 0) plot += ", \\\n     ";
      plot += "'" + data_file + "' index " + index + " using 1:2 with linespoints lt " + type +
              " lw 2 pt 7 ps 0.8 title '" + shaders[s] + "' noenhanced, \\\n     '" + data_file +
              "' index " + index + " using 1:2:(sprintf('%d', $3)) with labels tc lt " + type +
              " offset char 0.4,0.6 font ',8' notitle";
    }
    out += plot + marks + "\n";
  }
  return out + "unset multiplot\n";
}

}  // namespace

std::vector<int> PlotSizes(const std::vector<SweepRow>& rows) {
  std::set<int> sizes;
  for (const SweepRow& r : rows) sizes.insert(r.size);
  return {sizes.begin(), sizes.end()};
}

std::string PlotData(const std::vector<SweepRow>& rows, const std::vector<std::string>& shaders) {
  std::string out;
  for (const int size : PlotSizes(rows)) {
    for (const std::string& shader : shaders) {
      out += "# " + shader + " at " + std::to_string(size) + "x" + std::to_string(size) +
             ": render_ms rmse tessellation\n";
      for (const SweepRow& r : rows) {
        if (r.shader != shader || r.size != size) continue;
        out += Number(r.render_seconds * kMillisecondsPerSecond) + " " + Number(r.error.rmse) +
               " " + std::to_string(r.tessellation) + "\n";
      }
      out += "\n\n";
    }
  }
  return out;
}

std::string PlotScript(const std::string& data_file, const std::vector<SweepRow>& rows,
                       const std::vector<std::string>& shaders, const std::vector<IdealRow>& ideals,
                       const std::string& png_file, const std::string& svg_file) {
  const std::size_t panels = std::max<std::size_t>(1, PlotSizes(rows).size());
  const std::size_t columns = panels > 1 ? kPanelColumns : 1;
  const std::size_t panel_rows = (panels + columns - 1) / columns;
  const std::string size =
      std::to_string(kPanelWidth * columns) + "," + std::to_string(kPanelHeight * panel_rows);
  std::string script = "# Generated by shadecheck tradeoff; draws " + data_file + ".\n";
  script += "set encoding utf8\n";
  script += "set xlabel 'median CPU time per render (ms)'\nset ylabel 'RMSE against the ideal'\n";
  script += "set logscale xy\nset format x '%g'\nset format y '10^{%L}'\n";
  script += "set ytics 10\nset mytics 10\nset mxtics 10\nset grid xtics ytics\n";
  script += "set key outside right top font ',9' width -10\n";  // cairo overestimates its width
  std::vector<double> rmse;
  for (const SweepRow& r : rows) rmse.push_back(r.error.rmse);
  const auto [y_low, y_high] = Decades(rmse);  // the same decades in every panel
  script += "set yrange [" + Number(y_low) + ":" + Number(y_high) + "]\n";
  script += IdealBlocks(ideals, y_low, y_high);
  const std::string panels_text = Panels(data_file, rows, shaders, ideals);
  script += "set terminal pngcairo enhanced size " + size + "\nset output '" + png_file + "'\n" +
            panels_text;
  script +=
      "set terminal svg enhanced size " + size + "\nset output '" + svg_file + "'\n" + panels_text;
  script += "unset output\n";
  return script;
}

std::optional<fs::path> FindGnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "gnuplot";
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  return std::nullopt;
}

Result<void> RunGnuplot(const fs::path& gnuplot, const fs::path& dir, const std::string& script) {
  const std::string command = "cd " + ShellQuoted(dir.string()) + " && " +
                              ShellQuoted(gnuplot.string()) + " " + ShellQuoted(script) +
                              " > gnuplot.log 2>&1";
  const int status = std::system(command.c_str());
  std::error_code error;
  if (status != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : status;
    return Fail((dir / script).string() + ": gnuplot failed (exit " + std::to_string(code) +
                "): " + ReadLog(dir / "gnuplot.log"));
  }
  fs::remove(dir / "gnuplot.log", error);  // kept only to explain a failure
  return {};
}

}  // namespace shadecheck::tradeoff
