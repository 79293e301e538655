// Runs the real shadecheck binary from the project root, as a user would.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/temp_folder.h"  // Slurp

namespace shadecheck::testing {

/// What one run printed and returned.
struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// `env` without the variables that choose a shard or a suite, so that the test's own environment
/// (ctest sharded by GoogleTest, a Slurm array task, a user's SHADECHECK_SUITE) does not change
/// the run under test.
inline constexpr const char* kWithoutRunVariables =
    "env -u GTEST_SHARD_INDEX -u GTEST_TOTAL_SHARDS -u JOB_COMPLETION_INDEX "
    "-u SHADECHECK_TOTAL_SHARDS -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT "
    "-u SLURM_ARRAY_TASK_MIN -u SLURM_ARRAY_TASK_STEP -u SHADECHECK_SUITE ";

/// `s` in single quotes for the shell.
inline std::string Quote(const std::string& s) { return "'" + s + "'"; }

/// Runs `ENV shadecheck ARGS` in `working_dir`; stderr goes through `scratch_dir`.
inline Outcome RunShadecheckIn(const std::filesystem::path& working_dir,
                               const std::filesystem::path& scratch_dir, const std::string& args,
                               const std::string& env = "") {
  const std::filesystem::path err = scratch_dir / "stderr.txt";
  const std::string command = "cd " + Quote(working_dir.string()) + " && " +
                              std::string(kWithoutRunVariables) + env + " " +
                              Quote(SHADECHECK_BINARY) + " " + args + " 2>" + Quote(err.string());
  Outcome outcome;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) outcome.out.append(buffer, n);
  const int status = pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  outcome.err = Slurp(err);
  return outcome;
}

/// Runs `ENV shadecheck ARGS` in the project root; stderr goes through `scratch_dir`.
inline Outcome RunShadecheck(const std::filesystem::path& scratch_dir, const std::string& args,
                             const std::string& env = "") {
  return RunShadecheckIn(SHADECHECK_SOURCE_DIR, scratch_dir, args, env);
}

/// Runs `shadecheck ARGS` in the project root on a pseudo-terminal (script(1)), as a user at a
/// terminal does; stdout and stderr both come back in `out`.
inline Outcome RunShadecheckOnATerminal(const std::string& args) {
  const std::string run = Quote(SHADECHECK_BINARY) + " " + args;
  const std::string command = "cd " + Quote(SHADECHECK_SOURCE_DIR) + " && " +
                              std::string(kWithoutRunVariables) + "TERM=xterm script -qec " +
                              Quote(run) + " /dev/null";
  Outcome outcome;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    outcome.out.append(buffer, n);
  const int status = pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

}  // namespace shadecheck::testing
