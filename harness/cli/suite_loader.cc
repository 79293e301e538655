#include "harness/cli/suite_loader.h"

#include <algorithm>
#include <thread>

#include <CLI/CLI.hpp>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/cli/cli_common.h"
#include "harness/compile/compiler.h"
#include "harness/runner/definedness.h"

namespace shadecheck {

namespace fs = std::filesystem;

void AddSelectionOptions(CLI::App& command, CaseSelection& selection) {
  // One glob per use, so that `--filter a sub1` leaves sub1 to the positionals.
  command
      .add_option("--filter", selection.filters,
                  "Only case ids matching this glob (directional/*); repeat it for any of several")
      ->allow_extra_args(false)
      ->type_name("GLOB");
  command
      .add_option("--exclude", selection.excludes,
                  "Leave out case ids matching this glob; repeatable, applied after --filter")
      ->allow_extra_args(false)
      ->type_name("GLOB");
}

fs::path CaseFolder(const std::string& cases) {
  return cases.empty() ? (ProjectDir() / "cases").lexically_normal() : fs::path(cases);
}

Result<Suite> LoadSuite(const std::string& cases, const std::vector<std::string>& shaders) {
  const fs::path project_shaders = (ProjectDir() / "shaders").lexically_normal();
  auto bindings = LoadBindings(project_shaders);
  if (!bindings) return std::unexpected(bindings.error());
  auto loaded = LoadCases(CaseFolder(cases), *bindings);
  if (!loaded) return std::unexpected(loaded.error());
  for (const std::string& folder : shaders) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
      return Fail("error: " + folder + ": no such shader folder" +
                  (error && error != std::errc::no_such_file_or_directory
                       ? " (" + error.message() + ")"
                       : ""));
    }
  }
  Suite suite;
  suite.bindings = std::move(*bindings);
  suite.cases = std::move(*loaded);
  suite.shader_sources = shaders.empty() ? project_shaders : fs::path(shaders[0]);
  for (std::size_t i = 1; i < shaders.size(); ++i) suite.fallback_sources.push_back(shaders[i]);
  return suite;
}

Result<Expectations> ApplyCaseFolderExpectations(const std::string& cases,
                                                 std::vector<CaseSpec>& specs) {
  auto expectations = LoadExpectations(CaseFolder(cases) / kExpectationsFileName);
  if (!expectations) return expectations;
  SHADECHECK_RETURN_IF_ERROR(CheckExpectations(*expectations, specs));
  ApplyExpectedFailures(*expectations, specs);
  return expectations;
}

Result<void> CheckCasesDefinedAtLoad(const Suite& suite, const std::vector<CaseSpec>& cases) {
  const Compiler compiler;
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return CheckCasesDefined(suite, compiler, cases, threads);
}

}  // namespace shadecheck
