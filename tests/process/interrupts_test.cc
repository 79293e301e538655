#include "harness/process/interrupts.h"

#include <csignal>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

// Each runs in a child process of its own (a death test), so the handlers and the flag start
// afresh and the process this test runs in keeps its own.
TEST(CatchInterruptsDeathTest, TheFirstSignalIsNotedAndTheProcessGoesOn) {
  EXPECT_EXIT(
      {
        CatchInterrupts();
        const bool before = Interrupted();
        std::raise(SIGTERM);
        std::_Exit(!before && Interrupted() ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(CatchInterruptsDeathTest, ASecondSignalEndsTheProcessByIt) {
  EXPECT_EXIT(
      {
        CatchInterrupts();
        std::raise(SIGINT);
        std::raise(SIGINT);
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGINT), "");
}

}  // namespace
}  // namespace shadecheck
