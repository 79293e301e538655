// The suite a subcommand works on, as its command line and environment choose it: --suite,
// --cases, SHADECHECK_SUITE, --filter and --exclude, and the lecture suite beside the binary.
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "harness/cases/suite.h"
#include "harness/session/session.h"

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The environment variable naming suite folders (':' between them) when no --suite is given.
inline constexpr const char* kSuiteVariable = "SHADECHECK_SUITE";

/// Adds --filter and --exclude (each repeatable, one glob per use) to `command`.
void AddSelectionOptions(CLI::App& command, CaseSelection& selection);

/// Adds --suite (repeatable, one folder per use) and --cases to `command`.
void AddSuiteOptions(CLI::App& command, SuiteChoice& choice);

/// The folders `choice` names (its suites, its --cases), for RelativePathWithoutWorkingFolder.
std::vector<std::string> SuitePaths(const SuiteChoice& choice);

/// `choice` with its suites taken from kSuiteVariable when it names none (empty entries aside).
SuiteChoice WithSuiteVariable(SuiteChoice choice);

/// LoadSuite (harness/cases/suite_loader.h) with the lecture suite at ProjectDir().
Result<Suite> LoadSuite(const SuiteChoice& choice, const std::vector<std::string>& shaders);

/// The suite a session judges and the cases it selects.
struct SelectedSuite {
  SuiteChoice choice;               // as given, with kSuiteVariable's folders when it names none
  Suite suite;                      // its cases: the selected ones, in order
  std::vector<CaseSpec> all_cases;  // before --filter and --exclude
};

/// What `run` and `grade` start from: with `choice` (WithSuiteVariable), the error of a relative
/// path among the suite's and `other_paths` when the working folder is gone; then the suite
/// loaded with `shaders`, its cases as `selection` selects them, each checked by
/// CheckCasesDefinedAtLoad. An error's message is printed as it is.
Result<SelectedSuite> LoadSelectedSuite(const SuiteChoice& choice, const CaseSelection& selection,
                                        const std::vector<std::string>& shaders,
                                        const std::vector<std::string>& other_paths);

}  // namespace shadecheck
