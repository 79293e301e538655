// The machine check before grading, with stand-in workers (the real one, with a missing GL
// driver, is tested in tests/e2e/grade_test.cc).
#include "harness/grade/preflight.h"

#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "harness/grade/worker_protocol.h"
#include "tests/support/stand_in_worker.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using testing::Script;

CaseSpec Case(const std::string& id, int size, int objects, bool xfail = false) {
  CaseSpec spec;
  spec.id = id;
  spec.shader = "directional";
  spec.scene.width = size;
  spec.scene.height = size;
  spec.scene.objects.resize(static_cast<std::size_t>(objects));
  spec.expect_xfail = xfail;
  return spec;
}

TEST(Preflight, CaseIsTheCheapestOfTheSelectionThatDrawsAndIsExpectedToPass) {
  const std::vector<CaseSpec> selection = {Case("big", 256, 1), Case("empty", 8, 0),
                                           Case("known_bad", 8, 1, true), Case("small", 32, 2),
                                           Case("smaller", 32, 1)};
  const CaseSpec* chosen = PreflightCase(selection, selection);
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->id, "smaller");
}

TEST(Preflight, CaseComesFromTheWholeSuiteWhenTheSelectionHasNone) {
  const std::vector<CaseSpec> selection = {Case("known_bad", 8, 1, true)};
  const std::vector<CaseSpec> all = {Case("known_bad", 8, 1, true), Case("fine", 64, 1)};
  const CaseSpec* chosen = PreflightCase(selection, all);
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->id, "fine");
}

TEST(Preflight, NoCaseWhenNoneIsExpectedToPass) {
  const std::vector<CaseSpec> cases = {Case("known_bad", 8, 1, true)};
  EXPECT_EQ(PreflightCase(cases, cases), nullptr);
}

const Environment kLlvmpipe{"osmesa", "spirv",   "llvmpipe (LLVM 15.0.6, 256 bits)",
                            "4.5",    "glslang", "spirv-tools"};

// A stand-in worker that says hello as kLlvmpipe and sends `result`.
std::string ReplayingWorker(const TempFolder& folder, const CaseResult& result) {
  const auto messages = folder.root() / "messages.bin";
  const int fd = ::open(messages.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  EXPECT_TRUE(WriteMessage(fd, HelloMessage(kLlvmpipe)));
  EXPECT_TRUE(WriteMessage(fd, ResultMessage(result)));
  ::close(fd);
  return Script(folder, "cat '" + messages.string() + "' >&3");
}

TEST(Preflight, PassingCaseGivesTheWorkersEnvironment) {
  const TempFolder folder;
  folder.Write("lecture/directional.frag", "");
  CaseResult passed;
  passed.id = "directional/front";
  passed.shader = "directional";
  passed.status = CaseStatus::kPass;
  passed.comparison = CompareResult{};
  GradeConfig config;
  config.worker_binary = ReplayingWorker(folder, passed);
  const auto environment = RunPreflight(Case("directional/front", 8, 1),
                                        (folder.root() / "lecture").string(), config, nullptr);
  ASSERT_TRUE(environment) << environment.error().message;
  EXPECT_EQ(environment->renderer, kLlvmpipe.renderer);
}

TEST(Preflight, CrashingWorkerFailsNamingTheCauseAndChargingNobody) {
  const TempFolder folder;
  folder.Write("lecture/directional.frag", "");
  GradeConfig config;
  config.worker_binary =
      Script(folder, "echo 'Segmentation fault in the driver' >&2; kill -SEGV $$");
  const std::string lecture = (folder.root() / "lecture").string();
  const auto environment = RunPreflight(Case("directional/front", 8, 1), lecture, config, nullptr);
  ASSERT_FALSE(environment);
  EXPECT_EQ(environment.error().message,
            "error: this machine cannot grade: the lecture's own shaders (" + lecture +
                ") do not pass directional/front in a worker (crash: the worker died of SIGSEGV "
                "running this case (it said: Segmentation fault in the driver)); nobody was "
                "graded or charged");
}

TEST(Preflight, RendererOtherThanLlvmpipeIsWarnedAbout) {
  Environment softpipe = kLlvmpipe;
  softpipe.renderer = "softpipe";
  EXPECT_EQ(RendererWarning(softpipe),
            "warning: the renderer is 'softpipe', not llvmpipe, for which the bands were "
            "derived: the lecture's shaders pass the check here, but other cases may differ");
}

TEST(Preflight, LlvmpipeIsNotWarnedAbout) { EXPECT_EQ(RendererWarning(kLlvmpipe), ""); }

}  // namespace
}  // namespace shadecheck
