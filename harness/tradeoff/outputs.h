// The tradeoff's files: CSV and markdown tables of the measurements, the plot's data and script
// and the plot gnuplot draws from them (harness/tradeoff/plot.h), and an index that embeds it.
#pragma once

#include <filesystem>
#include <optional>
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
  int rounds = 0;       // passes over the grid (SweepOptions)
  int repetitions = 0;  // timed renders per point per round; the median of all is kept
  std::string gl_renderer;
  std::string gl_version;
};

/// A header, then one record per row (harness/csv/csv_writer.h): shader, size, tessellation,
/// triangles, render_ms, max_abs, rmse, psnr_db, fraction_over.
std::string SweepCsv(const std::vector<SweepRow>& rows);

/// The rows as a markdown table.
std::string SweepTable(const std::vector<SweepRow>& rows);

/// A header, then one record per ideal (harness/csv/csv_writer.h): formula, size, ray_cast_ms.
std::string IdealCsv(const std::vector<IdealRow>& ideals);

/// The ideals as a markdown table.
std::string IdealTable(const std::vector<IdealRow>& ideals);

/// The yardstick model and its meshes for Conclusions().
inline constexpr std::string_view kYardstick = "phong";
inline const std::vector<int> kYardstickTessellations = {1, 4, 16};

/// Sentences in numbers, at ConclusionSize: per yardstick mesh T (kYardstickTessellations) and
/// other model, the coarsest mesh whose RMSE is at most phong's at T x T, and its render time as a
/// multiple of phong's there; or that no measured mesh gets there.
std::string Conclusions(const std::vector<SweepRow>& rows);

/// A header, then one record per variant (harness/csv/csv_writer.h): variant, suite_s, mutate_s,
/// cases, cases_wrong, scored, missed.
std::string CostCsv(const std::vector<VariantCost>& costs);

/// The variants as a markdown table, with their time relative to the first.
std::string CostTable(const std::vector<VariantCost>& costs);

/// The image size the conclusions are drawn at: 256 if measured, else the one measured at the
/// most tessellations.
int ConclusionSize(const std::vector<SweepRow>& rows);

/// Whether WriteOutputs drew the plot.
enum class Plot {
  kDrawn,      // tradeoff.png and tradeoff.svg written
  kNoGnuplot,  // no gnuplot: the tables, tradeoff.dat and tradeoff.gp only
};

/// Writes tradeoff.csv, tradeoff.md, ideal.csv, harness_cost.csv with `costs`, tradeoff.dat and
/// tradeoff.gp into `dir` (created); then, with `gnuplot`, tradeoff.png and tradeoff.svg (gnuplot
/// run on tradeoff.gp); without it, removes any earlier tradeoff.png and tradeoff.svg, which
/// would no longer match. Last index.md: the plot (or how to draw it) with every table. Fails
/// naming the file that cannot be written, or gnuplot's exit status.
Result<Plot> WriteOutputs(const std::filesystem::path& dir, const SweepResult& sweep,
                          const std::vector<std::string>& shaders,
                          const std::vector<VariantCost>& costs, const RunNotes& notes,
                          const std::optional<std::filesystem::path>& gnuplot);

}  // namespace shadecheck::tradeoff
