// A copy of the project's shaders with one known defect, for tests that need a failing run.
#pragma once

#include <filesystem>
#include <string>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck::testing {

/// A copy of the project's shaders in `scratch`/broken with directional.frag's diffuse term
/// unclamped (its back-lit cases fail); returns the folder.
inline std::filesystem::path BrokenShaders(const TempFolder& scratch) {
  namespace fs = std::filesystem;
  const fs::path project = SHADECHECK_SOURCE_DIR;
  const fs::path dir = scratch.root() / "broken";
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(project / "shaders")) {
    if (entry.is_regular_file()) fs::copy_file(entry.path(), dir / entry.path().filename());
  }
  std::string frag = Slurp(project / "shaders" / "directional.frag");
  const std::string clamped = "max(0.0, dot(Normal, LightDirection))";
  frag.replace(frag.find(clamped), clamped.size(), "dot(Normal, LightDirection)");
  scratch.Write("broken/directional.frag", frag);
  return dir;
}

}  // namespace shadecheck::testing
