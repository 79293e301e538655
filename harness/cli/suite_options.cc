#include "harness/cli/suite_options.h"

#include <algorithm>
#include <optional>
#include <utility>

#include <CLI/CLI.hpp>

#include "harness/cases/suite_loader.h"
#include "harness/cli/cli_common.h"
#include "harness/process/folders.h"
#include "harness/runner/shard.h"  // ProcessEnv

namespace shadecheck {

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

void AddSuiteOptions(CLI::App& command, SuiteChoice& choice) {
  command
      .add_option("--suite", choice.suites,
                  std::string("A suite folder (shaders/, cases/) instead of the lecture's; "
                              "repeatable, they combine (default: $") +
                      kSuiteVariable + ", ':' between folders; docs/using.md)")
      ->allow_extra_args(false)
      ->type_name("DIR");
  command.add_option("--cases", choice.cases,
                     "Case folder instead of the suite's cases/ (default: the lecture's cases/)");
}

std::vector<std::string> SuitePaths(const SuiteChoice& choice) {
  std::vector<std::string> paths = choice.suites;
  if (!choice.cases.empty()) paths.push_back(choice.cases);
  return paths;
}

SuiteChoice WithSuiteVariable(SuiteChoice choice) {
  if (!choice.suites.empty()) return choice;
  const std::optional<std::string> variable = ProcessEnv(kSuiteVariable);
  if (!variable) return choice;
  std::size_t start = 0;
  while (start <= variable->size()) {
    const std::size_t end = std::min(variable->find(':', start), variable->size());
    if (end > start) choice.suites.push_back(variable->substr(start, end - start));
    start = end + 1;
  }
  return choice;
}

Result<Suite> LoadSuite(const SuiteChoice& choice, const std::vector<std::string>& shaders) {
  return LoadSuite(choice, shaders, [] { return ProjectDir(); });
}

Result<SelectedSuite> LoadSelectedSuite(const SuiteChoice& choice, const CaseSelection& selection,
                                        const std::vector<std::string>& shaders,
                                        const std::vector<std::string>& other_paths) {
  SelectedSuite selected;
  selected.choice = WithSuiteVariable(choice);
  std::vector<std::string> paths = SuitePaths(selected.choice);
  paths.insert(paths.end(), other_paths.begin(), other_paths.end());
  if (const auto relative = RelativePathWithoutWorkingFolder(paths)) {
    return Fail(Printable(*relative));
  }
  auto loaded = LoadSuite(selected.choice, shaders);
  if (!loaded) return std::unexpected(loaded.error());
  selected.suite = std::move(*loaded);
  selected.all_cases = selected.suite.cases;
  auto cases = SelectCases(std::move(selected.suite.cases), selection);
  if (!cases) return std::unexpected(cases.error());
  selected.suite.cases = std::move(*cases);
  // No case passes for output the shader does not control (harness/runner/definedness.h).
  SHADECHECK_RETURN_IF_ERROR(CheckCasesDefinedAtLoad(selected.suite, selected.suite.cases));
  return selected;
}

}  // namespace shadecheck
