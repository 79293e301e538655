// The tradeoff's files: a CSV and markdown tables of the measurements, a gnuplot script and the
// plot it draws (PNG and SVG), and an index that embeds the plot.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/tradeoff/harness_cost.h"
#include "harness/tradeoff/sweep.h"

namespace shadecheck::tradeoff {

/// How the measurements were taken, stated in the index.
struct RunNotes {
  std::string command;  // the command line that regenerates the outputs
  int threads = 0;      // LP_NUM_THREADS
  int repetitions = 0;  // renders per point, median kept
  std::string gl_renderer;
  std::string gl_version;
};

/// One line per row: shader, size, tessellation, triangles, render_ms, max_abs, rmse, psnr_db,
/// fraction_over.
std::string SweepCsv(const std::vector<SweepRow>& rows);

/// The rows as a markdown table.
std::string SweepTable(const std::vector<SweepRow>& rows);

/// The yardstick model and its meshes for Conclusions().
inline constexpr std::string_view kYardstick = "phong";
inline const std::vector<int> kYardstickTessellations = {1, 4, 16};

/// Sentences in numbers, at PlotSize: per yardstick mesh T (kYardstickTessellations) and other
/// model, the coarsest mesh whose RMSE is at most phong's at T x T, and its render time as a
/// multiple of phong's there; or that no measured mesh gets there.
std::string Conclusions(const std::vector<SweepRow>& rows);

/// One line per variant: variant, suite_s, mutate_s, cases, cases_wrong, scored, missed.
std::string CostCsv(const std::vector<VariantCost>& costs);

/// The variants as a markdown table, with their time relative to the first.
std::string CostTable(const std::vector<VariantCost>& costs);

/// The image size the plot shows: 256 if measured, else the one measured at the most
/// tessellations.
int PlotSize(const std::vector<SweepRow>& rows);

/// Rows at PlotSize, one gnuplot data block per shader (blocks separated by two blank lines, in
/// `shaders` order): render_ms, rmse, tessellation.
std::string PlotData(const std::vector<SweepRow>& rows, const std::vector<std::string>& shaders);

/// A gnuplot script drawing `data_file` (PlotData) as RMSE against render time, log axes, one
/// line per shader, into `png_file` and `svg_file`.
std::string PlotScript(const std::string& data_file, const std::vector<std::string>& shaders,
                       int size, const std::string& png_file, const std::string& svg_file);

/// Writes tradeoff.csv, tradeoff.md, tradeoff.dat, tradeoff.gp, tradeoff.png and tradeoff.svg
/// (gnuplot run on tradeoff.gp), harness_cost.csv with `costs`, and index.md embedding the plot
/// with both tables, into `dir` (created). Fails naming the file that cannot be written, or
/// gnuplot's exit status.
Result<void> WriteOutputs(const std::filesystem::path& dir, const std::vector<SweepRow>& rows,
                          const std::vector<std::string>& shaders,
                          const std::vector<VariantCost>& costs, const RunNotes& notes);

}  // namespace shadecheck::tradeoff
