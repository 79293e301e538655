#include "harness/cases/suite_loader.h"

#include <map>
#include <set>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"

namespace shadecheck {

namespace fs = std::filesystem;

namespace {

// An error naming `path` as given, with the system's reason when there is one.
std::string FolderError(const std::string& path, const std::string& what,
                        const std::error_code& error) {
  return "error: " + path + ": " + what +
         (error && error != std::errc::no_such_file_or_directory ? " (" + error.message() + ")"
                                                                 : "");
}

// The name a suite folder is known by: its own name, also when given as "." or "dir/".
std::string SuiteName(const fs::path& folder) {
  std::error_code error;
  fs::path full = fs::weakly_canonical(folder, error);
  if (error) full = fs::absolute(folder, error).lexically_normal();
  if (!full.has_filename()) full = full.parent_path();
  return full.filename().string();
}

// A suite folder of `choice` as a part, checked to have shaders/ and cases/.
Result<SuitePart> SuiteFolder(const std::string& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    return Fail(FolderError(folder, "no such suite folder", error));
  }
  SuitePart part;
  part.name = SuiteName(folder);
  part.shaders = fs::path(folder) / "shaders";
  part.cases = fs::path(folder) / "cases";
  for (const fs::path& inside : {part.shaders, part.cases}) {
    if (!fs::is_directory(inside, error)) {
      return Fail(FolderError(inside.string(),
                              "no such folder: a suite folder holds shaders/ (binding files and "
                              "their shaders) and cases/ (docs/using.md)",
                              error));
    }
  }
  return part;
}

// The parts `choice` names, in order: each suite folder, or the lecture suite.
Result<std::vector<SuitePart>> SuiteParts(const SuiteChoice& choice,
                                          const LectureFolder& lecture_folder) {
  std::vector<SuitePart> parts;
  if (choice.suites.empty()) {
    auto project = lecture_folder();
    if (!project) return std::unexpected(project.error());
    SuitePart lecture;
    lecture.shaders = (*project / "shaders").lexically_normal();
    lecture.cases = (*project / "cases").lexically_normal();
    parts.push_back(std::move(lecture));
  }
  std::map<std::string, std::string> given;  // the canonical folder -> as first given
  for (const std::string& folder : choice.suites) {
    auto part = SuiteFolder(folder);
    if (!part) return std::unexpected(part.error());
    std::error_code error;
    const fs::path identity = fs::weakly_canonical(folder, error);
    const auto [first, inserted] = given.try_emplace(identity.string(), folder);
    if (!inserted) {
      return Fail("error: " + folder + ": suite given twice" +
                  (first->second == folder ? "" : " (as " + first->second + ")"));
    }
    parts.push_back(*std::move(part));
  }
  if (!choice.cases.empty()) {
    if (parts.size() > 1) {
      return Fail("error: --cases " + choice.cases + " replaces one suite's cases/, but " +
                  std::to_string(parts.size()) + " suites are given");
    }
    parts.front().cases = choice.cases;
  }
  return parts;
}

// Whether any of `names` is in another part's `names_of` (index `self` aside).
bool Collides(const std::vector<std::set<std::string>>& names_of, std::size_t self) {
  for (std::size_t other = 0; other < names_of.size(); ++other) {
    if (other == self) continue;
    for (const std::string& name : names_of[self]) {
      if (names_of[other].contains(name)) return true;
    }
  }
  return false;
}

// Sets each part's prefix: "NAME/" when one of its ids or shader names is another part's too.
Result<void> PrefixCollidingParts(std::vector<SuitePart>& parts) {
  std::vector<std::set<std::string>> ids;
  std::vector<std::set<std::string>> shaders;
  for (const SuitePart& part : parts) {
    ids.emplace_back(part.ids.begin(), part.ids.end());
    shaders.emplace_back(part.shader_names.begin(), part.shader_names.end());
  }
  std::map<std::string, const SuitePart*> prefixed;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!Collides(ids, i) && !Collides(shaders, i)) continue;
    SuitePart& part = parts[i];
    if (part.name.find_first_of("*?[]\\") != std::string::npos) {
      return Fail("error: suite " + part.shaders.parent_path().string() + ": its case ids " +
                  "collide with another suite's, and its name '" + part.name +
                  "' cannot go before them (it has a glob character): rename the folder");
    }
    const auto [first, inserted] = prefixed.try_emplace(part.name, &part);
    if (!inserted) {
      return Fail("error: suites " + first->second->shaders.parent_path().string() + " and " +
                  part.shaders.parent_path().string() + " have case ids or shaders in common " +
                  "and the same name '" + part.name + "': rename one folder");
    }
    part.prefix = part.name + "/";
  }
  return {};
}

void PrefixPatterns(const std::string& prefix, std::vector<Expectation>& entries) {
  for (Expectation& entry : entries) entry.pattern = prefix + entry.pattern;
}

}  // namespace

Result<Suite> LoadSuite(const SuiteChoice& choice, const std::vector<std::string>& shaders,
                        const LectureFolder& lecture_folder) {
  auto parts = SuiteParts(choice, lecture_folder);
  if (!parts) return std::unexpected(parts.error());
  for (const std::string& folder : shaders) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
      return Fail(FolderError(folder, "no such shader folder", error));
    }
  }

  // Each part on its own first: its bindings, its cases and its expectations, by its own names.
  std::vector<std::map<std::string, ShaderBinding, std::less<>>> bindings_of;
  std::vector<std::vector<CaseSpec>> cases_of;
  std::vector<Expectations> expectations_of;
  for (SuitePart& part : *parts) {
    auto bindings = LoadBindings(part.shaders);
    if (!bindings) return std::unexpected(bindings.error());
    auto cases = LoadCases(part.cases, *bindings);
    if (!cases) return std::unexpected(cases.error());
    auto expectations = LoadExpectations(part.cases / kExpectationsFileName);
    if (!expectations) return std::unexpected(expectations.error());
    SHADECHECK_RETURN_IF_ERROR(CheckExpectations(*expectations, *cases));
    ApplyExpectedFailures(*expectations, *cases);
    for (const auto& [name, binding] : *bindings) part.shader_names.push_back(name);
    for (const CaseSpec& spec : *cases) part.ids.push_back(spec.id);
    bindings_of.push_back(*std::move(bindings));
    cases_of.push_back(*std::move(cases));
    expectations_of.push_back(*std::move(expectations));
  }
  SHADECHECK_RETURN_IF_ERROR(PrefixCollidingParts(*parts));

  Suite suite;
  std::set<std::string, std::less<>> ids;
  for (std::size_t i = 0; i < parts->size(); ++i) {
    const std::string& prefix = (*parts)[i].prefix;
    for (auto& [name, binding] : bindings_of[i]) {
      binding.name = prefix + name;
      const std::string key = binding.name;
      if (!suite.bindings.emplace(key, std::move(binding)).second) {
        return Fail("error: two suites have a shader '" + key + "' (" + binding.path +
                    "): rename a folder");
      }
    }
    for (CaseSpec& spec : cases_of[i]) {
      spec.id = prefix + spec.id;
      if (!ids.insert(spec.id).second) {  // a prefixed id equal to another suite's own
        return Fail("error: two suites have a case '" + spec.id + "' (" + spec.path +
                    "): rename a folder");
      }
      spec.shader = prefix + spec.shader;
      suite.cases.push_back(std::move(spec));
    }
    Expectations& expectations = expectations_of[i];
    PrefixPatterns(prefix, expectations.fails);
    PrefixPatterns(prefix, expectations.skips);
    for (Expectation& entry : expectations.fails) suite.expectations.fails.push_back(entry);
    for (Expectation& entry : expectations.skips) suite.expectations.skips.push_back(entry);
  }
  suite.parts = *std::move(parts);
  for (const std::string& folder : shaders) suite.source_folders.emplace_back(folder);
  return suite;
}

}  // namespace shadecheck
