#include "harness/grade/worker.h"

#include <sys/resource.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <string>

#include "harness/grade/feedback.h"
#include "harness/grade/worker_protocol.h"

namespace shadecheck {
namespace {

// CPU seconds the process has used, all threads (llvmpipe's included).
double CpuSecondsUsed() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Lets the next case use `budget` more CPU seconds before the kernel sends SIGXCPU.
void LimitCpu(double budget) {
  if (budget <= 0.0) return;
  rlimit limit{};
  ::getrlimit(RLIMIT_CPU, &limit);
  limit.rlim_cur = static_cast<rlim_t>(std::ceil(CpuSecondsUsed() + budget));
  if (limit.rlim_max != RLIM_INFINITY && limit.rlim_cur > limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
  }
  ::setrlimit(RLIMIT_CPU, &limit);
}

// An error about a uniform ("uniform 'Shininess' (int) is bound to ...", located in the binding
// file) located where the submission's own file of `spec`'s shader declares it, so the student
// sees their line: "sub/directional.frag:13: error: uniform ...". Unchanged if not found.
std::string LocateInSubmission(const Suite& suite, const CaseSpec& spec,
                               const std::string& message) {
  static const std::regex kUniform("uniform '([A-Za-z_][A-Za-z0-9_]*)'");
  std::smatch match;
  if (!std::regex_search(message, match, kUniform)) return message;
  const auto binding = suite.bindings.find(spec.shader);
  if (binding == suite.bindings.end()) return message;
  const std::regex declaration("\\buniform\\s+\\w+\\s+" + match[1].str() + "\\b");
  for (const std::string& file : {binding->second.vertex_file, binding->second.fragment_file}) {
    const std::filesystem::path path = suite.shader_sources / file;
    std::ifstream in(path);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (std::regex_search(line, declaration)) {
        return path.string() + ":" + std::to_string(number) + ": error: " + message;
      }
    }
  }
  return message;
}

}  // namespace

Result<void> ServeWorker(const Suite& suite, const WorkerOptions& options, int out_fd) {
  auto renderer = CreateOsMesaRenderer();
  if (!renderer) return std::unexpected(renderer.error());
  const Compiler compiler;
  Runner runner(compiler, **renderer);
  const Environment environment{(*renderer)->name(), (*renderer)->gl_renderer(),
                                (*renderer)->gl_version(), Compiler::GlslangVersion(),
                                Compiler::SpirvToolsVersion()};
  if (auto sent = WriteMessage(out_fd, HelloMessage(environment)); !sent) return sent;

  Suite one = suite;
  for (const CaseSpec& spec : suite.cases) {
    LimitCpu(options.cpu_seconds);
    one.cases = {spec};
    RunResult run = runner.Run(one, nullptr);
    CaseResult& result = run.cases.at(0);
    if (result.status == CaseStatus::kError) {
      result.message = LocateInSubmission(suite, spec, result.message);
    }
    if (options.feedback && result.status == CaseStatus::kFail && !spec.expect_xfail) {
      if (auto described = DescribeFailure(runner, one, spec, result)) {
        result.message = result.message.empty() ? *described : result.message + "; " + *described;
      }
    }
    if (auto sent = WriteMessage(out_fd, ResultMessage(result)); !sent) return sent;
  }
  return {};
}

}  // namespace shadecheck
