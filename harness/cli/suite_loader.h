// Loading what every subcommand starts from: the suite folders (the lecture's, or --suite ones)
// with their binding files and cases, and the shader source folders.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/cases/expectations.h"
#include "harness/cases/suite.h"
#include "harness/runner/runner.h"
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

/// Loads the suite `choice` names (docs/using.md#a-suite-of-ones-own): each suite folder's
/// binding files (shaders/*.toml) and cases (cases/, or choice.cases for the one suite), the
/// lecture suite when it names none. A suite whose case ids or shader names another suite also
/// has keeps its folder's name in front of them ("NAME/"), and so do the patterns of its
/// expectations file, which is loaded, checked against its cases and its expected failures
/// applied. `shaders`: the folders stage sources are read from, the first that has a file (none:
/// each binding's own folder). An error's message is what the CLI prints as it is.
Result<Suite> LoadSuite(const SuiteChoice& choice, const std::vector<std::string>& shaders);

/// CheckCasesDefined (harness/runner/definedness.h) on `cases` of `suite`, with a compiler of its
/// own and a thread per core: the check `grade`, `run` and `list` make when they load a suite.
Result<void> CheckCasesDefinedAtLoad(const Suite& suite, const std::vector<CaseSpec>& cases);

}  // namespace shadecheck
