#include "harness/results/environment.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

Environment Here() {
  return Environment{"osmesa", "spirv", "llvmpipe", "4.5 (Mesa 22.3)", "11.0", "v2022.4"};
}

TEST(EnvironmentDifference, NothingWhenEveryPartIsTheSame) {
  EXPECT_EQ(EnvironmentDifference(Here(), Here(), "in the journal", "here"), std::nullopt);
}

TEST(EnvironmentDifference, NamesEachDifferingPartWithBothSides) {
  Environment journal = Here();
  journal.renderer = "softpipe";
  journal.glslang_version = "10.0";
  EXPECT_EQ(EnvironmentDifference(journal, Here(), "in the journal", "here"),
            "renderer 'softpipe' in the journal, 'llvmpipe' here; glslang '10.0' in the journal, "
            "'11.0' here");
}

TEST(EnvironmentDifference, AJournalRecordingNoPartsIsADifference) {
  EXPECT_EQ(EnvironmentDifference(Environment{}, Here(), "recorded", "here"),
            "the journal records no renderer or compiler");
}

}  // namespace
}  // namespace shadecheck
