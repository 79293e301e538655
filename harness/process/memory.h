// How a shadecheck process asks glibc for memory: freed memory kept for reuse, and transparent
// huge pages where the kernel offers them (docs/performance.md, "How the run is organised").
#pragma once

#include <optional>
#include <string>

namespace shadecheck {

/// Allocations below this come from the heap and stay there when freed, so that a case's images
/// (a few MB each) reuse the memory of the case before instead of faulting in fresh pages.
inline constexpr int kMmapThresholdBytes = 256 << 20;

/// Makes freed memory reused instead of returned to the kernel (call first in main).
void KeepFreedMemory();

/// The glibc tunable that makes malloc ask for transparent huge pages (madvise), read only when a
/// process starts.
inline constexpr const char* kHugePagesTunable = "glibc.malloc.hugetlb=1";

/// The GLIBC_TUNABLES value that adds kHugePagesTunable to `current` (the variable's value, null
/// when unset); nullopt when `current` sets some glibc.malloc.hugetlb value already.
std::optional<std::string> TunablesWithHugePages(const char* current);

/// Restarts the process with TunablesWithHugePages's GLIBC_TUNABLES, unless there is none to add
/// (call first in main, while single-threaded). Where the kernel has no transparent huge pages the
/// tunable does nothing; if the restart fails, the process goes on as it was.
void UseHugePages(char** argv);

}  // namespace shadecheck
