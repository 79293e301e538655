// Fuzz target: a report.json as merge reads a shard's and --baseline reads a baseline.
#include <cstddef>
#include <cstdint>

#include "harness/report/report_reader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)shadecheck::ReadReport(shadecheck::fuzz::WriteInput("report.json", data, size));
  return 0;
}
