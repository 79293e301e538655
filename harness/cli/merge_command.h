// `shadecheck merge`: shard reports (or reports of disjoint cases) combined into one report folder.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck merge`.
struct MergeArgs {
  std::vector<std::string> reports;  // report.json files or the folders holding them
  std::string report_dir;            // empty: ./shadecheck-report
  bool inline_images = false;        // report.html embeds its images
  std::string baseline;              // an earlier report.json to compare the merged one with
};

/// Adds the `merge` subcommand to `app`; parsing fills `args`.
void AddMergeCommand(CLI::App& app, MergeArgs& args);

/// Merges the reports, copies their images and writes every format into the report folder. Exit
/// code as `run`'s for the merged cases: 0, 1 when any fails or errs, 2 on bad input.
int RunMergeCommand(const MergeArgs& args);

}  // namespace shadecheck
