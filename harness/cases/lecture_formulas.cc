#include "harness/cases/lecture_formulas.h"

#include <algorithm>
#include <map>
#include <string>

#include <toml++/toml.h>

#include "harness/cases/model_table.h"

namespace shadecheck {
namespace {

/// One built-in binding file: its name and its text.
struct BuiltInBinding {
  std::string_view name;
  std::string_view text;
};

// kLectureBindings: every shaders/*.toml, written by CMake (harness/CMakeLists.txt).
#include "harness/cases/lecture_bindings.inc"

/// The [model] table of the built-in binding `b`, its uniform names checked against its own
/// [uniforms]. The files are the project's own, parsed by the test suite: a failure here is a
/// broken build, reported as no formula.
std::optional<reference::Composition> Read(const BuiltInBinding& b) {
  const std::string path = "shaders/" + std::string(b.name) + ".toml";
  toml::table root;
  try {
    root = toml::parse(b.text, std::string_view(path));
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
  const toml::table* model = root["model"].as_table();
  if (model == nullptr) return std::nullopt;
  std::map<std::string, std::string, std::less<>> bound;
  if (const toml::table* uniforms = root["uniforms"].as_table()) {
    for (const auto& [key, value] : *uniforms) {
      bound.emplace(std::string(key.str()), value.value_or(std::string()));
    }
  }
  auto composition = ReadModelTable(path, *model, std::string(b.name), bound);
  if (!composition) return std::nullopt;
  return *std::move(composition);
}

}  // namespace

std::optional<reference::Composition> LectureComposition(std::string_view name) {
  for (const BuiltInBinding& b : kLectureBindings) {
    if (b.name == name) return Read(b);
  }
  return std::nullopt;
}

std::vector<std::string_view> LectureCompositionNames() {
  std::vector<std::string_view> names;
  for (const BuiltInBinding& b : kLectureBindings) {
    if (LectureComposition(b.name)) names.push_back(b.name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace shadecheck
