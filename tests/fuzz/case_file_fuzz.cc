// Fuzz target: a case file (cases/*.toml), parsed against the lecture's shaders.
#include <cstddef>
#include <cstdint>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shadecheck;
  static const auto bindings = LoadBindings(fuzz::Project() / "shaders");
  if (!bindings) return 0;
  const auto file = fuzz::WriteInput("cases/fuzz.toml", data, size);
  (void)LoadCaseFile(file, file.parent_path(), *bindings);
  return 0;
}
