// Fuzz target: a report folder's journal, as --resume reads it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/report/journal.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shadecheck;
  const auto file = fuzz::WriteInput("report/" + std::string(kJournalFile), data, size);
  (void)ReadJournal(file.parent_path());
  return 0;
}
