// The project's own suite (shaders/ bindings, every case under cases/) for end-to-end tests.
#pragma once

#include <filesystem>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/runner/runner.h"

namespace shadecheck::testing {

/// The project's bindings and every case under cases/, on shader sources from `sources`.
inline Suite ProjectSuite(const std::filesystem::path& sources =
                              std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders") {
  const std::filesystem::path project = SHADECHECK_SOURCE_DIR;
  auto bindings = LoadBindings(project / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  if (!bindings) return {};
  auto cases = LoadCases(project / "cases", *bindings);
  EXPECT_TRUE(cases) << cases.error().message;
  Suite suite;
  suite.bindings = std::move(*bindings);
  suite.source_folders = {sources};
  if (cases) suite.cases = std::move(*cases);
  return suite;
}

}  // namespace shadecheck::testing
