#include "harness/grade/worker_main.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <map>
#include <utility>

#include "harness/cases/toml_fields.h"  // FormatNumber
#include "harness/grade/worker.h"

namespace shadecheck {
namespace {

// The line a fault writes after an allocation failed, built before any case runs: the handler
// only write(2)s it.
char g_out_of_memory[160] = "";
std::size_t g_out_of_memory_size = 0;
constexpr std::size_t kAltStackBytes = 64 * 1024;  // room for the handler when the stack overflowed
alignas(16) char g_alt_stack[kAltStackBytes];
constexpr double kBytesPerGiB = 1024.0 * 1024.0 * 1024.0;

extern "C" void OnFatalSignal(int signal_number) {
  if (errno == ENOMEM && g_out_of_memory_size > 0) {
    [[maybe_unused]] const ssize_t n =
        ::write(STDERR_FILENO, g_out_of_memory, g_out_of_memory_size);
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void ReportFatalSignalsAfterFailedAllocations() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return;
  const int size = std::snprintf(
      g_out_of_memory, sizeof g_out_of_memory,
      "\nerror: out of memory: an allocation failed under the worker's address-space limit of "
      "%s GiB\n",
      FormatNumber(static_cast<double>(limit.rlim_cur) / kBytesPerGiB, 3).c_str());
  if (size <= 0) return;
  g_out_of_memory_size = std::min(static_cast<std::size_t>(size), sizeof g_out_of_memory - 1);
  const stack_t alternate{.ss_sp = g_alt_stack, .ss_flags = 0, .ss_size = sizeof g_alt_stack};
  ::sigaltstack(&alternate, nullptr);
  struct sigaction action {};
  action.sa_handler = OnFatalSignal;
  action.sa_flags = SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (const int fatal : {SIGSEGV, SIGBUS, SIGABRT}) ::sigaction(fatal, &action, nullptr);
}

Result<void> RunGradeWorker(Suite suite, const GradeWorkerArgs& args, int out_fd) {
  suite.falls_back_to_binding_folder = true;
  const std::vector<CaseSpec> all_cases = suite.cases;
  std::map<std::string, const CaseSpec*> by_id;
  for (const CaseSpec& spec : suite.cases) by_id[spec.id] = &spec;
  std::vector<CaseSpec> cases;
  for (const std::string& id : args.case_ids) {
    const auto found = by_id.find(id);
    if (found == by_id.end()) return Fail("error: no case '" + id + "'");
    cases.push_back(*found->second);
  }
  suite.cases = std::move(cases);
  WorkerOptions options;
  options.cpu_seconds = args.cpu_seconds;
  options.feedback = !args.no_feedback;
  options.feedback_cache = args.feedback_cache;
  options.initializers_graded = args.initializers == "graded";
  options.all_cases = all_cases;
  for (const std::string& accept : args.accept) {  // SHADER=FORMULA,FORMULA
    const std::size_t equals = accept.find('=');
    if (equals == std::string::npos) {
      return Fail("error: --accept '" + accept + "' is not SHADER=FORMULA,...");
    }
    std::vector<std::string>& formulas = options.formulas[accept.substr(0, equals)];
    for (std::size_t at = equals + 1; at <= accept.size();) {
      const std::size_t comma = std::min(accept.find(',', at), accept.size());
      formulas.push_back(accept.substr(at, comma - at));
      at = comma + 1;
    }
  }
  if (auto served = ServeWorker(suite, options, out_fd); !served) {
    return Fail("error: " + served.error().message);
  }
  return {};
}

}  // namespace shadecheck
