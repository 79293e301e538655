// What one run reads: the shaders' binding files and the cases, in run order, and the suite
// folders they came from (docs/using.md#a-suite-of-ones-own).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/cases/expectations.h"

namespace shadecheck {

/// Where a run's shaders and cases come from, as the command line and environment say.
struct SuiteChoice {
  std::vector<std::string>
      suites;         // suite folders (--suite, SHADECHECK_SUITE); none: the lecture's
  std::string cases;  // --cases: a case folder replacing the one suite's cases/
};

/// One suite folder of a run: its binding files and stage sources, and its cases.
struct SuitePart {
  std::string name;               // the folder's own name; its ids' prefix when they collide
  std::filesystem::path shaders;  // binding files and their stage sources
  std::filesystem::path cases;    // case files, with rubric.toml and expectations.toml
  std::string prefix;             // "NAME/" before its ids and shader names, or ""
  std::vector<std::string> ids;   // its case ids before --filter, without the prefix
  std::vector<std::string> shader_names;  // its binding files' shader names, without the prefix
};

/// The shaders and cases of one run.
struct Suite {
  std::map<std::string, ShaderBinding, std::less<>> bindings;  // by shader name
  std::vector<CaseSpec> cases;  // in run order: each part's in turn, each part's sorted by id
  // Folders the .vert/.frag files are read from, searched in order (--shaders; a submission);
  // none: each binding's own folder.
  std::vector<std::filesystem::path> source_folders;
  // A file none of source_folders has is read from its binding's folder (grade: a submission
  // need not include the stages it does not change).
  bool falls_back_to_binding_folder = false;
  std::vector<SuitePart> parts;  // in the order given
  // Every part's expectations file, its patterns prefixed as its ids are; the expected failures
  // are applied to `cases` already.
  Expectations expectations;
};

/// Where a shader file `file` of `binding` is read from: the first of suite.source_folders that
/// has it, else the binding's folder if suite.falls_back_to_binding_folder, else the first
/// source folder (whose error then names it); the binding's folder when there are none.
std::filesystem::path FindSource(const Suite& suite, const ShaderBinding& binding,
                                 const std::string& file);

/// The folder whose files are the ones under test for `binding`: suite.source_folders' first
/// (a submission), or the binding's own folder.
std::filesystem::path PrimarySourceFolder(const Suite& suite, const ShaderBinding& binding);

/// How messages name the owner of the shaders the binding files come with: "the lecture's" for
/// the lecture suite (also with --cases), "the suite's" for suite folders of one's own.
std::string_view OwnShadersOwner(const Suite& suite);

/// Whether `path` names a directory entry of any kind, even a dangling link.
bool HasSourceEntry(const std::filesystem::path& path);

}  // namespace shadecheck
