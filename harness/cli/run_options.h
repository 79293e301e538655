// The options of `shadecheck run`, and the front ends --frontend names.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/cases/suite.h"
#include "harness/render/renderer.h"  // Frontend
#include "harness/session/session.h"  // CaseSelection

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck run`.
struct RunArgs {
  SuiteChoice suite;                 // --suite, --cases (harness/cases/suite.h)
  std::vector<std::string> shaders;  // shader folders, first wins
  CaseSelection selection;           // --filter, --exclude
  std::string report_dir;            // empty: ./shadecheck-report
  bool inline_images = false;        // report.html embeds its images
  bool all_images = false;
  bool strict = false;
  bool record = false;               // store golden cases' images (docs/cases.md#golden-images)
  bool resume = false;               // continue the journal in report_dir
  std::string baseline;              // an earlier report.json to compare with
  std::optional<std::string> shard;  // "I/N" or "N" (index from the environment)
  std::string renderer = "osmesa";   // a name CreateRenderer knows
  std::string frontend = "spirv";    // spirv, glsl or both
  bool all_bands = false;            // every pixel's band, no cheap check
  bool profile = false;              // print the stage table and write it into report.json
  int threads = 0;                   // reference threads; 0: one per core
};

/// Adds the `run` subcommand to `app`; parsing fills `args`.
void AddRunCommand(CLI::App& app, RunArgs& args);

/// The front ends of `--frontend` (spirv, glsl or both): SPIR-V first under `both`, so its
/// image gives the verdict.
std::vector<Frontend> Frontends(const std::string& frontend);

}  // namespace shadecheck
