#include "harness/process/memory.h"

#include <optional>
#include <string>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(TunablesWithHugePages, AddsTheTunableWhenNoneIsSet) {
  EXPECT_EQ(TunablesWithHugePages(nullptr), std::optional<std::string>(kHugePagesTunable));
  EXPECT_EQ(TunablesWithHugePages(""), std::optional<std::string>(kHugePagesTunable));
}

TEST(TunablesWithHugePages, KeepsTheOtherTunablesBeforeIt) {
  EXPECT_EQ(TunablesWithHugePages("glibc.malloc.tcache_count=0"),
            std::optional<std::string>("glibc.malloc.tcache_count=0:glibc.malloc.hugetlb=1"));
}

TEST(TunablesWithHugePages, LeavesAHugePagesValueGivenAlone) {
  EXPECT_EQ(TunablesWithHugePages("glibc.malloc.hugetlb=0"), std::nullopt);
  EXPECT_EQ(TunablesWithHugePages("glibc.malloc.tcache_count=0:glibc.malloc.hugetlb=2"),
            std::nullopt);
}

}  // namespace
}  // namespace shadecheck
