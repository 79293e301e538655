// Fuzz target: a case folder's expectations file ([fail] and [skip] entries).
#include <cstddef>
#include <cstdint>

#include "harness/cases/expectations.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)shadecheck::LoadExpectations(
      shadecheck::fuzz::WriteInput("expectations.toml", data, size));
  return 0;
}
