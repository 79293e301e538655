#include "harness/process/memory.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace shadecheck {

void KeepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);
  mallopt(M_TRIM_THRESHOLD, 2 * kMmapThresholdBytes);
}

std::optional<std::string> TunablesWithHugePages(const char* current) {
  if (current != nullptr && std::strstr(current, "glibc.malloc.hugetlb") != nullptr) {
    return std::nullopt;
  }
  std::string value = kHugePagesTunable;
  if (current != nullptr && *current != '\0') value = std::string(current) + ":" + value;
  return value;
}

void UseHugePages(char** argv) {
  const std::optional<std::string> value = TunablesWithHugePages(std::getenv("GLIBC_TUNABLES"));
  if (!value) return;
  if (::setenv("GLIBC_TUNABLES", value->c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}

}  // namespace shadecheck
