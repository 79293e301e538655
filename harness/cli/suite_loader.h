// Loading what every subcommand starts from: the project's binding files, a case folder and the
// shader source folders.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/cases/expectations.h"
#include "harness/runner/runner.h"
#include "harness/session/session.h"

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// Adds --filter and --exclude (each repeatable, one glob per use) to `command`.
void AddSelectionOptions(CLI::App& command, CaseSelection& selection);

/// The case folder a subcommand reads: `cases`, or the project's cases/ when empty.
std::filesystem::path CaseFolder(const std::string& cases);

/// The project's bindings (binding files stay the project's), every case under CaseFolder(cases),
/// unfiltered, and the shader folders: the first of `shaders` (the project's shaders/ when empty),
/// falling back to the others in order. An error's message is what the CLI prints as it is.
Result<Suite> LoadSuite(const std::string& cases, const std::vector<std::string>& shaders);

/// The expectations file of CaseFolder(cases) (none: no expectations), checked against `specs`,
/// with its expected failures applied to them: what run and list expect of each case.
Result<Expectations> ApplyCaseFolderExpectations(const std::string& cases,
                                                 std::vector<CaseSpec>& specs);

/// CheckCasesDefined (harness/runner/definedness.h) on `cases` of `suite`, with a compiler of its
/// own and a thread per core: the check `grade`, `run` and `list` make when they load a suite.
Result<void> CheckCasesDefinedAtLoad(const Suite& suite, const std::vector<CaseSpec>& cases);

}  // namespace shadecheck
