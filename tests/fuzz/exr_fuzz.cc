// Fuzz target: a golden image (OpenEXR), as a golden case of the seeds' size reads it (the header
// checked against that size before any pixel is read).
#include <cstddef>
#include <cstdint>

#include "harness/golden/golden_image.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr int kCaseSize = 64;  // examples/golden-toon's cases, whose images seed the corpus
  (void)shadecheck::ReadGoldenImage(shadecheck::fuzz::WriteInput("case.golden.exr", data, size),
                                    kCaseSize, kCaseSize);
  return 0;
}
