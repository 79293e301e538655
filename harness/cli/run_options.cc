#include "harness/cli/run_options.h"

#include <CLI/CLI.hpp>

#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/render/renderer.h"

namespace shadecheck {

std::vector<Frontend> Frontends(const std::string& frontend) {
  if (frontend == "glsl") return {Frontend::kGlsl};
  if (frontend == "both") return {Frontend::kSpirv, Frontend::kGlsl};
  return {Frontend::kSpirv};
}

void AddRunCommand(CLI::App& app, RunArgs& args) {
  CLI::App* run = app.add_subcommand("run", "Run the case suite and write the report");
  AddSuiteOptions(*run, args.suite);
  run->add_option("--shaders", args.shaders,
                  "Take shader sources from this folder (binding files stay the suite's); "
                  "repeat it to fall back to later folders for files the first lacks");
  AddSelectionOptions(*run, args.selection);
  run->add_option("--report-dir", args.report_dir, kReportDirHelp);
  run->add_flag("--inline-images", args.inline_images, kInlineImagesHelp);
  run->add_flag("--all-images", args.all_images,
                "Write expected, actual and heat-map images of every case, not only failing ones");
  run->add_flag("--record", args.record,
                "Store each golden case's image (beside its case file) before judging it: "
                "docs/cases.md#golden-images");
  run->add_flag("--strict", args.strict,
                "Fail pixels whose value GLSL leaves undefined (pow(0, 0), normalize(0), ...)");
  run->add_option("--renderer", args.renderer, kRendererHelp)
      ->check(CLI::IsMember(RendererNames()));
  run->add_option("--frontend", args.frontend,
                  "Compile path: spirv (glslang, default), glsl (Mesa's own compiler) or both "
                  "(each case through both; differing verdicts are 'disagree')")
      ->check(CLI::IsMember({"spirv", "glsl", "both"}));
  run->add_flag("--resume", args.resume,
                "Continue an interrupted run: keep the cases in the report folder's journal and "
                "run the rest");
  run->add_option("--baseline", args.baseline,
                  "Compare with an earlier report.json: new failures, fixes, changed errors");
  run->add_flag("--profile", args.profile,
                "Print the time per stage (and write it into report.json's `profile`)");
  run->add_flag("--all-bands", args.all_bands,
                "Compute every pixel's band instead of clearing pixels with the cheap check first "
                "(same verdicts; band statistics from every pixel, not a sample)");
  run->add_option("--threads", args.threads,
                  "Threads computing references (default: one per core); verdicts do not depend "
                  "on it")
      ->check(CLI::Range(1, 256));
  run->add_option("--shard", args.shard,
                  "Run slice I of N (I/N, from 0), or N with the index from GTEST_SHARD_INDEX, "
                  "JOB_COMPLETION_INDEX or SLURM_ARRAY_TASK_ID (docs/scaling.md)");
}

}  // namespace shadecheck
