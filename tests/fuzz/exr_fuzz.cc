// Fuzz target: a golden image (OpenEXR), as a golden case reads it.
#include <cstddef>
#include <cstdint>

#include "harness/golden/golden_image.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)shadecheck::ReadGoldenImage(shadecheck::fuzz::WriteInput("case.golden.exr", data, size));
  return 0;
}
