// Suite folders of one's own (--suite, docs/using.md) made for a test from the lecture's files.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck::testing {

/// A suite folder `name` under `scratch`: the lecture's directional shader renamed `shader` (its
/// stages and binding file), with the lecture's directional cases `head_on` and `backlit` as its
/// own. Returns the folder.
inline std::filesystem::path DirectionalSuite(const TempFolder& scratch, const std::string& name,
                                              const std::string& shader = "sun") {
  const std::filesystem::path project = SHADECHECK_SOURCE_DIR;
  for (const char* stage : {"vert", "frag"}) {
    scratch.Write(name + "/shaders/" + shader + "." + stage,
                  Slurp(project / "shaders" / (std::string("directional.") + stage)));
  }
  scratch.Write(name + "/shaders/" + shader + ".toml",
                Replaced(Slurp(project / "shaders/directional.toml"), "\"directional.",
                         "\"" + shader + "."));
  for (const char* id : {"head_on", "backlit"}) {
    scratch.Write(name + "/cases/" + shader + "/" + id + ".toml",
                  Replaced(Slurp(project / "cases/directional" / (std::string(id) + ".toml")),
                           "shader = \"directional\"", "shader = \"" + shader + "\""));
  }
  return scratch.root() / name;
}

/// Binding file `text` without its [model] table and sub-tables (up to the next other table or
/// the comment of one).
inline std::string WithoutModel(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  bool in_model = false;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("[model]")) in_model = true;
    if (in_model &&
        ((line.starts_with("[") && !line.starts_with("[model")) || line.starts_with("# "))) {
      in_model = false;
    }
    if (!in_model) out += line + "\n";
  }
  return out;
}

/// DirectionalSuite with its shader `toon` given no model (a shader no formula describes) and
/// its two cases golden (docs/cases.md#golden-images), nothing recorded yet.
inline std::filesystem::path GoldenSuite(const TempFolder& scratch, const std::string& name) {
  const std::filesystem::path root = DirectionalSuite(scratch, name, "toon");
  const std::filesystem::path binding = root / "shaders/toon.toml";
  const std::string without_model = WithoutModel(Slurp(binding));
  std::ofstream(binding) << without_model;
  for (const char* id : {"head_on", "backlit"}) {
    const std::filesystem::path file = root / "cases/toon" / (std::string(id) + ".toml");
    const std::string text = Slurp(file) + "\n[expect]\nstatus = \"golden\"\n";
    std::ofstream(file) << text;
  }
  return root;
}

/// The lecture's directional fragment stage with its diffuse clamp dropped: backlit pixels differ.
inline std::string UnclampedDirectionalFragment() {
  const std::filesystem::path project = SHADECHECK_SOURCE_DIR;
  return Replaced(Slurp(project / "shaders/directional.frag"),
                  "max(0.0, dot(Normal, LightDirection))", "dot(Normal, LightDirection)");
}

}  // namespace shadecheck::testing
