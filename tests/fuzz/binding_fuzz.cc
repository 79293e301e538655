// Fuzz target: a binding file (shaders/NAME.toml), with empty stage files beside it.
#include <cstddef>
#include <cstdint>

#include "harness/cases/binding.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shadecheck;
  for (const char* stage : {"shaders/fuzz.vert", "shaders/fuzz.frag"}) {
    fuzz::WriteInput(stage, nullptr, 0);
  }
  (void)LoadBinding(fuzz::WriteInput("shaders/fuzz.toml", data, size));
  return 0;
}
