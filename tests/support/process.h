// Runs the real shadecheck binary as a child process the test can signal, with its output in files.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace shadecheck::testing {

/// A started `shadecheck` process; stdout and stderr go to `out` and `err`.
class Process {
 public:
  /// Starts `shadecheck ARGS` in the project root with `env` ("NAME=value") added to an
  /// environment from which sharding variables are removed.
  Process(const std::vector<std::string>& args, const std::filesystem::path& out,
          const std::filesystem::path& err, const std::vector<std::string>& env = {}) {
    pid_ = ::fork();
    if (pid_ != 0) return;
    // Child: only async-signal-safe work would be strictly right; this runs before exec in a
    // single-threaded test binary, where the rest is safe in practice.
    if (::chdir(SHADECHECK_SOURCE_DIR) != 0) ::_exit(127);
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out_fd < 0 || err_fd < 0) ::_exit(127);
    ::dup2(out_fd, STDOUT_FILENO);
    ::dup2(err_fd, STDERR_FILENO);
    for (const char* name :
         {"GTEST_SHARD_INDEX", "GTEST_TOTAL_SHARDS", "JOB_COMPLETION_INDEX",
          "SHADECHECK_TOTAL_SHARDS", "SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT",
          "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_STEP"}) {
      ::unsetenv(name);
    }
    for (const std::string& assignment : env) {
      const std::size_t eq = assignment.find('=');
      ::setenv(assignment.substr(0, eq).c_str(), assignment.substr(eq + 1).c_str(), 1);
    }
    std::vector<char*> argv;
    std::string binary = SHADECHECK_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copies = args;
    for (std::string& arg : copies) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      Wait();
    }
  }

  /// The process's id.
  pid_t pid() const { return pid_; }

  /// Sends `signal_number` to the process.
  void Signal(int signal_number) const { ::kill(pid_, signal_number); }

  /// Waits for the end; the exit code, or 128 + the signal that ended it.
  int Wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0) {
    }
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  bool waited_ = false;
};

}  // namespace shadecheck::testing
