// The suite a subcommand works on, as its command line and environment choose it: --suite,
// --cases, SHADECHECK_SUITE, --filter and --exclude, and the lecture suite beside the binary.
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "harness/cases/suite.h"
#include "harness/session/session.h"  // CaseSelection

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

}  // namespace shadecheck
