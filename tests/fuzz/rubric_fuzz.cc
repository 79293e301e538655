// Fuzz target: a rubric (cases/rubric.toml) over the lecture suite's case ids and shaders.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "harness/grade/rubric.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

struct Suite {
  std::vector<std::string> ids;
  std::vector<std::string> shaders;
};

Suite LectureSuite() {
  using namespace shadecheck;
  Suite suite;
  const auto bindings = LoadBindings(fuzz::Project() / "shaders");
  if (!bindings) return suite;
  for (const auto& [name, binding] : *bindings) suite.shaders.push_back(name);
  if (const auto cases = LoadCases(fuzz::Project() / "cases", *bindings)) {
    for (const auto& spec : *cases) suite.ids.push_back(spec.id);
  }
  return suite;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Suite suite = LectureSuite();
  (void)shadecheck::LoadRubric(shadecheck::fuzz::WriteInput("rubric.toml", data, size), suite.ids,
                               suite.shaders);
  return 0;
}
