// The tradeoff's plot: RMSE against median CPU time per render, one panel per image size, a line
// per shading model, each point labelled with its tessellation and each ideal reference's ray-cast
// time marked; drawn by gnuplot (found at run time) as PNG and SVG.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/tradeoff/sweep.h"

namespace shadecheck::tradeoff {

/// How to get gnuplot when it is missing, for messages (Debian's package without X11).
inline constexpr std::string_view kGnuplotInstall = "apt-get install gnuplot-nox";

/// The image sizes measured, ascending: one panel each.
std::vector<int> PlotSizes(const std::vector<SweepRow>& rows);

/// One gnuplot data block per (size, shader): sizes as PlotSizes, shaders in `shaders` order
/// within each size, blocks separated by two blank lines; each line render_ms, rmse, tessellation.
/// Block size_index * shaders.size() + shader_index is that pair's.
std::string PlotData(const std::vector<SweepRow>& rows, const std::vector<std::string>& shaders);

/// A gnuplot script drawing `data_file` (PlotData of `rows`) into `png_file` and `svg_file`: one
/// panel per size with log axes (y ticks at powers of ten, the same decades in every panel), a
/// line per shader with its points labelled by tessellation, and a dashed vertical line at each
/// of `ideals`' ray-cast times at that size.
std::string PlotScript(const std::string& data_file, const std::vector<SweepRow>& rows,
                       const std::vector<std::string>& shaders, const std::vector<IdealRow>& ideals,
                       const std::string& png_file, const std::string& svg_file);

/// The gnuplot on PATH, if any.
std::optional<std::filesystem::path> FindGnuplot();

/// Runs `gnuplot` on `script` (a file name) inside `dir`. Fails with gnuplot's exit status and
/// output, naming the script.
Result<void> RunGnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                        const std::string& script);

}  // namespace shadecheck::tradeoff
