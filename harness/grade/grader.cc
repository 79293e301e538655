#include "harness/grade/grader.h"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <list>
#include <map>
#include <optional>
#include <set>

#include "core/file_kind.h"
#include "harness/cases/toml_fields.h"
#include "harness/grade/worker_protocol.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// A worker's start (OSMesa, LLVM, the case files) before its first case; not the case's time.
constexpr double kStartupSeconds = 30.0;
/// How much of a worker's stderr is kept to explain its death.
constexpr std::size_t kStderrTail = 2048;
constexpr int kExecFailed = 127;  // the worker's exit code when the binary cannot be started
/// The shortest wait before a deadline is checked again, when a worker stopped or waiting for a
/// CPU has not used its case's time: long enough for a starved worker to be seen running.
constexpr double kRecheckSeconds = 1.0;
/// cgroup v2's file of the CPU quota and period ("max 100000": none).
constexpr const char* kCgroupCpuMax = "/sys/fs/cgroup/cpu.max";

std::string Seconds(double s) { return FormatNumber(s, 3) + " s"; }

CaseResult Placeholder(const CaseSpec& spec, const std::string& submission) {
  CaseResult result = CaseResultFor(spec, CaseStatus::kError, "not run");
  result.submission = submission;
  return result;
}

// "SIGSEGV" for SIGSEGV.
std::string SignalName(int signal) {
  const char* abbreviation = ::sigabbrev_np(signal);
  return abbreviation != nullptr ? std::string("SIG") + abbreviation
                                 : "signal " + std::to_string(signal);
}

// The last non-empty line of a worker's stderr, for a crash message.
std::string LastLine(const std::string& text) {
  std::size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

// What /proc/PID/stat says of a process: its state and the CPU time of all its threads.
struct ProcessTimes {
  char state = '?';          // 'R' running, 'S' sleeping, 'T' stopped, ...
  double cpu_seconds = 0.0;  // user + system
};

std::optional<ProcessTimes> ReadProcessTimes(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return std::nullopt;
  const std::size_t name_end = line.rfind(')');  // the command name may hold spaces and ')'
  if (name_end == std::string::npos) return std::nullopt;
  std::istringstream fields(line.substr(name_end + 1));
  ProcessTimes times;
  std::string skipped;
  fields >> times.state;
  for (int field = 4; field <= 13; ++field) fields >> skipped;  // ppid ... cmajflt
  unsigned long long user = 0;
  unsigned long long system = 0;
  if (!(fields >> user >> system)) return std::nullopt;
  times.cpu_seconds =
      static_cast<double>(user + system) / static_cast<double>(::sysconf(_SC_CLK_TCK));
  return times;
}

// The CPU time `pid` has used so far; 0 when it cannot be read.
double CpuSecondsOf(pid_t pid) {
  const std::optional<ProcessTimes> times = pid > 0 ? ReadProcessTimes(pid) : std::nullopt;
  return times ? times->cpu_seconds : 0.0;
}

// One running worker process.
struct Worker {
  std::size_t plan = 0;
  std::vector<std::size_t> pending;  // result indices it runs, in order
  std::size_t next = 0;              // pending[next] is in flight
  pid_t pid = -1;
  int messages = -1;  // read end of its message pipe
  int errors = -1;    // read end of its stderr
  MessageReader reader;
  std::string stderr_tail;
  bool started = false;  // said hello
  bool messages_closed = false;
  bool timed_out = false;   // killed by the grader
  bool ran_on_cpu = false;  // timed out having run its time on a CPU (else having waited it)
  std::optional<std::string> protocol_error;
  // Its case in flight judged, its feedback under way: the result kept if the feedback does not
  // finish.
  std::optional<CaseResult> judged;
  // The time it has for its start-up or its case in flight, measured on its CPU time: the wall
  // clock's deadline is when that time would be up, checked then and moved while it is not.
  double budget = 0.0;        // seconds
  double cpu_at_start = 0.0;  // its CPU time when the start-up or the case began
  double cpu_at_check = 0.0;  // and at the last check of the deadline
  bool stopped_at_check = false;
  Clock::time_point deadline;
  Clock::time_point spawned;  // when it was started, for GradeRun::worker_startup
};

void CloseFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

Clock::time_point After(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

class Scheduler {
 public:
  Scheduler(GradeRun& run, const GradeConfig& config, const GradeCallbacks& callbacks)
      : run_(run), config_(config), callbacks_(callbacks) {}

  void Run() {
    for (std::size_t p = 0; p < run_.submissions.size(); ++p) {
      const SubmissionPlan& plan = run_.submissions[p];
      std::set<std::size_t> runs(plan.to_run.begin(), plan.to_run.end());
      for (std::size_t i = 0; i < plan.results.size(); ++i) {
        if (!runs.contains(i)) Emit(p, i);
      }
      if (!plan.to_run.empty()) queue_.push_back(p);
    }
    while (Busy()) {
      if (callbacks_.stop && callbacks_.stop()) {
        StopAll();
        return;
      }
      StartRestarts();
      while (static_cast<int>(workers_.size()) < std::max(1, config_.jobs) && !queue_.empty()) {
        const std::size_t p = queue_.front();
        queue_.pop_front();
        Start(p, run_.submissions[p].to_run);
      }
      Wait();
    }
  }

 private:
  // Reports a final result, then frees its pixels: the caller has written what it needs.
  void Emit(std::size_t plan, std::size_t index) {
    CaseResult& result = run_.submissions[plan].results[index];
    if (const auto retried = retried_.find({plan, index}); retried != retried_.end()) {
      result.grade.retried = true;
      result.grade.retry_signal = SignalName(retried->second);
    }
    if (callbacks_.on_case) callbacks_.on_case(run_.submissions[plan], result);
    result.width = 0;
    result.height = 0;
    result.expected = std::vector<float>();  // not `= {}`, which keeps the capacity
    result.actual = std::vector<float>();
    if (result.comparison) result.comparison->error_map = std::vector<float>();
  }

  void Finalize(std::size_t plan, std::size_t index, CaseStatus status, std::string message) {
    CaseResult& result = run_.submissions[plan].results[index];
    result.status = status;
    result.message = std::move(message);
    result.comparison.reset();
    Emit(plan, index);
  }

  void Start(std::size_t plan, std::vector<std::size_t> pending) {
    Worker& worker = workers_.emplace_back();
    worker.plan = plan;
    worker.pending = std::move(pending);
    worker.budget = kStartupSeconds + config_.timeout_seconds;
    worker.deadline = After(worker.budget);
    worker.spawned = Clock::now();
    const SubmissionPlan& submission = run_.submissions[plan];
    std::vector<std::string> ids;
    for (std::size_t index : worker.pending) ids.push_back(submission.results[index].id);
    const std::vector<std::string> command = WorkerCommand(config_, submission.submission, ids);

    int message_pipe[2];
    int error_pipe[2];
    if (::pipe2(message_pipe, O_CLOEXEC) != 0) {
      worker.protocol_error = std::string("cannot create a pipe: ") + std::strerror(errno);
      return;
    }
    if (::pipe2(error_pipe, O_CLOEXEC) != 0) {
      worker.protocol_error = std::string("cannot create a pipe: ") + std::strerror(errno);
      ::close(message_pipe[0]);
      ::close(message_pipe[1]);
      return;
    }
    std::vector<char*> argv;
    for (const std::string& arg : command) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    const std::string threads = std::to_string(std::max(1, config_.llvmpipe_threads));

    // The grader holds no GL context and runs no threads, so a plain fork before exec is safe.
    const pid_t grader = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
      // A grader killed outright (SIGKILL, then `grade --resume`) takes its workers with it.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != grader) ::_exit(kExecFailed);
      // Its own process group: a Ctrl-C at the terminal reaches the grader, which stops the
      // workers itself, and not the workers, whose death would read as the submission's crash.
      ::setpgid(0, 0);
      ::dup2(message_pipe[1], kWorkerMessageFd);
      ::fcntl(kWorkerMessageFd, F_SETFD, 0);  // dup2 onto itself would keep O_CLOEXEC
      ::dup2(error_pipe[1], STDERR_FILENO);
      const int null = ::open("/dev/null", O_RDWR);
      if (null >= 0) {
        ::dup2(null, STDIN_FILENO);
        ::dup2(null, STDOUT_FILENO);
      }
      const rlimit address_space{config_.address_space, config_.address_space};
      ::setrlimit(RLIMIT_AS, &address_space);
      const rlimit no_core{0, 0};  // a crashing shader leaves no core file behind
      ::setrlimit(RLIMIT_CORE, &no_core);
      ::setenv("LP_NUM_THREADS", threads.c_str(), 1);
      ::execv(argv[0], argv.data());
      ::_exit(kExecFailed);
    }
    ::close(message_pipe[1]);
    ::close(error_pipe[1]);
    if (pid < 0) {
      worker.protocol_error = std::string("cannot start a worker: ") + std::strerror(errno);
      ::close(message_pipe[0]);
      ::close(error_pipe[0]);
      return;
    }
    worker.pid = pid;
    worker.messages = message_pipe[0];
    worker.errors = error_pipe[0];
    ::fcntl(worker.messages, F_SETFL, O_NONBLOCK);
    ::fcntl(worker.errors, F_SETFL, O_NONBLOCK);
  }

  // Reads what `fd` has; false at end of file or on an error.
  static bool Drain(int fd, std::string& into) {
    char buffer[kReadChunk];
    while (true) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n > 0) {
        into.append(buffer, static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
      return false;
    }
  }

  void HandleMessages(Worker& worker, const std::string& bytes) {
    worker.reader.Append(bytes.data(), bytes.size());
    while (!worker.protocol_error) {
      auto message = worker.reader.Next();
      if (!message) {
        worker.protocol_error = message.error().message;
        return;
      }
      if (!*message) return;
      const nlohmann::json& m = **message;
      if (m.contains("hello")) {
        auto environment = ParseHello(m);
        if (!environment) {
          worker.protocol_error = environment.error().message;
          return;
        }
        if (!have_environment_) {
          run_.environment = *environment;
          have_environment_ = true;
          if (callbacks_.on_environment) callbacks_.on_environment(run_.environment);
        }
        worker.started = true;
        run_.worker_startup += Clock::now() - worker.spawned;
        ++run_.workers_started;
        StartCase(worker);
        continue;
      }
      auto result = ParseResult(m);
      if (!result) {
        worker.protocol_error = result.error().message;
        return;
      }
      SubmissionPlan& plan = run_.submissions[worker.plan];
      if (worker.next >= worker.pending.size() ||
          plan.results[worker.pending[worker.next]].id != result->id) {
        worker.protocol_error = "worker sent a result for an unexpected case " + result->id;
        return;
      }
      if (IsJudged(m)) {  // its feedback begins, with time of its own
        worker.judged = std::move(*result);
        StartCase(worker, kFeedbackTimeouts * config_.timeout_seconds);
        continue;
      }
      worker.judged.reset();
      const std::size_t index = worker.pending[worker.next++];
      result->submission = plan.submission;
      plan.results[index] = std::move(*result);
      Emit(worker.plan, index);
      StartCase(worker);
    }
  }

  // The worker's next case (or its feedback) begins now, with `seconds` as its time: by default
  // the timeout.
  void StartCase(Worker& worker, double seconds = 0.0) const {
    worker.budget = seconds > 0.0 ? seconds : config_.timeout_seconds;
    worker.cpu_at_start = worker.cpu_at_check = CpuSecondsOf(worker.pid);
    worker.stopped_at_check = false;
    worker.deadline = After(worker.budget);
  }

  // At its deadline: whether `worker` is out of time, having run its budget on a CPU or, neither
  // running nor stopped since the last check, having waited it (blocked). A worker stopped
  // (SIGSTOP) or kept from a CPU by the machine's load gets its deadline moved instead.
  static bool OutOfTime(Worker& worker) {
    const std::optional<ProcessTimes> times = ReadProcessTimes(worker.pid);
    if (!times) return true;  // it cannot be asked: the wall clock decides
    const double used = times->cpu_seconds - worker.cpu_at_start;
    if (used >= worker.budget) {
      worker.ran_on_cpu = true;
      return true;
    }
    const bool stopped = times->state == 'T' || times->state == 't';
    if (!stopped && !worker.stopped_at_check && times->cpu_seconds <= worker.cpu_at_check) {
      return true;
    }
    worker.cpu_at_check = times->cpu_seconds;
    worker.stopped_at_check = stopped;
    worker.deadline = After(std::max(worker.budget - used, kRecheckSeconds));
    return false;
  }

  void Wait() {
    std::vector<pollfd> fds;
    Clock::time_point earliest = Clock::time_point::max();
    for (Worker& worker : workers_) {
      if (worker.messages >= 0) fds.push_back({worker.messages, POLLIN, 0});
      if (worker.errors >= 0) fds.push_back({worker.errors, POLLIN, 0});
      earliest = std::min(earliest, worker.deadline);
    }
    int timeout_ms = 0;
    const Clock::time_point now = Clock::now();
    if (earliest > now) {
      timeout_ms = static_cast<int>(
          std::chrono::duration_cast<std::chrono::milliseconds>(earliest - now).count() + 1);
    }
    if (!fds.empty()) ::poll(fds.data(), fds.size(), timeout_ms);

    for (auto it = workers_.begin(); it != workers_.end();) {
      Worker& worker = *it;
      if (worker.errors >= 0) {
        std::string text;
        const bool open = Drain(worker.errors, text);
        worker.stderr_tail += text;
        if (worker.stderr_tail.size() > kStderrTail) {
          worker.stderr_tail.erase(0, worker.stderr_tail.size() - kStderrTail);
        }
        if (!open) CloseFd(worker.errors);
      }
      if (worker.messages >= 0) {
        std::string bytes;
        const bool open = Drain(worker.messages, bytes);
        HandleMessages(worker, bytes);
        if (!open) worker.messages_closed = true;
      }
      const bool finished = worker.pid < 0 || worker.messages_closed || worker.protocol_error;
      if (!finished && Clock::now() >= worker.deadline) {
        worker.timed_out = OutOfTime(worker);
      }
      if (finished || worker.timed_out) {
        End(worker);
        it = workers_.erase(it);
      } else {
        ++it;
      }
    }
  }

  // Kills and reaps every worker, reporting nothing more: the run was stopped.
  void StopAll() {
    for (Worker& worker : workers_) {
      if (worker.pid > 0) {
        ::kill(worker.pid, SIGKILL);
        while (::waitpid(worker.pid, nullptr, 0) < 0 && errno == EINTR) {
        }
      }
      CloseFd(worker.messages);
      CloseFd(worker.errors);
    }
    workers_.clear();
    restart_.clear();
    queue_.clear();
    run_.interrupted = true;
  }

  // Reaps `worker`, settles its case in flight and starts a fresh worker for the rest.
  void End(Worker& worker) {
    int status = 0;
    bool reaped = false;
    if (worker.pid > 0) {
      if (worker.timed_out || worker.protocol_error) ::kill(worker.pid, SIGKILL);
      while (::waitpid(worker.pid, &status, 0) < 0 && errno == EINTR) {
      }
      reaped = true;
      if (worker.errors >= 0) {
        std::string text;
        Drain(worker.errors, text);
        worker.stderr_tail += text;
      }
    }
    CloseFd(worker.messages);
    CloseFd(worker.errors);
    if (worker.next >= worker.pending.size()) return;

    const SubmissionPlan& plan = run_.submissions[worker.plan];
    const std::size_t in_flight = worker.pending[worker.next];
    const bool from_outside =
        reaped && WIFSIGNALED(status) && !worker.timed_out && !worker.protocol_error &&
        std::ranges::find(kOutsideSignals, WTERMSIG(status)) != std::end(kOutsideSignals);
    if (from_outside && !retried_.contains({worker.plan, in_flight})) {
      // Not the submission's fault: the same cases again in a fresh worker, once.
      retried_[{worker.plan, in_flight}] = WTERMSIG(status);
      restart_.push_back(
          {worker.plan, std::vector<std::size_t>(
                            worker.pending.begin() + static_cast<std::ptrdiff_t>(worker.next),
                            worker.pending.end())});
      return;
    }

    const std::string last_line = LastLine(worker.stderr_tail);
    const std::string said = last_line.empty() ? "" : " (it said: " + last_line + ")";
    if (worker.judged) {
      // Judged, its feedback cut short: the verdict stands, without feedback; the rest run in a
      // fresh worker.
      CaseResult result = std::move(*worker.judged);
      worker.judged.reset();
      // The kernel's CPU limit (SIGXCPU) is the same limit as the grader's watch, reached first
      // when the grader looks late.
      const bool over_cpu = reaped && WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU;
      const std::string why =
          worker.timed_out || over_cpu
              ? "it did not finish within " + Seconds(kFeedbackTimeouts * config_.timeout_seconds) +
                    (over_cpu || worker.ran_on_cpu ? " of CPU time" : " (wall clock)")
              : "the worker ended while searching" + said;
      result.grade.no_feedback = why;
      result.submission = plan.submission;
      run_.submissions[worker.plan].results[in_flight] = std::move(result);
      Emit(worker.plan, in_flight);
      std::vector<std::size_t> rest(
          worker.pending.begin() + static_cast<std::ptrdiff_t>(worker.next) + 1,
          worker.pending.end());
      if (!rest.empty()) restart_.push_back({worker.plan, std::move(rest)});
      return;
    }
    CaseStatus verdict = CaseStatus::kCrash;
    std::string message;
    if (worker.timed_out) {
      verdict = CaseStatus::kTimeout;
      message = worker.started ? "did not finish within " + Seconds(config_.timeout_seconds) +
                                     (worker.ran_on_cpu ? " of CPU time" : " (wall clock)") +
                                     "; the worker was killed"
                               : "the worker did not start within " +
                                     Seconds(kStartupSeconds + config_.timeout_seconds);
    } else if (worker.protocol_error) {
      message = "the worker broke the protocol: " + *worker.protocol_error;
    } else if (reaped && WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU) {
      verdict = CaseStatus::kTimeout;
      message = "used more than its CPU-time limit of " + Seconds(CpuSeconds()) +
                "; the worker was stopped (SIGXCPU)";
    } else if (reaped && WIFSIGNALED(status)) {
      message = "the worker died of " + SignalName(WTERMSIG(status)) + " running this case" + said;
    } else if (reaped && WIFEXITED(status) && WEXITSTATUS(status) == kExecFailed &&
               !worker.started) {
      message = "cannot start the worker " + config_.worker_binary;
    } else if (reaped && WIFEXITED(status)) {
      message = "the worker exited with code " + std::to_string(WEXITSTATUS(status)) +
                " running this case" + said;
    } else {
      message = "the worker could not be started";
    }

    if (!worker.started) {
      // Nothing of the submission ran: a fresh worker would fail, or hang, the same way.
      for (std::size_t i = worker.next; i < worker.pending.size(); ++i) {
        Finalize(worker.plan, worker.pending[i], verdict, message);
      }
      return;
    }
    const std::string shader = plan.results[in_flight].shader;
    const std::string id = plan.results[in_flight].id;
    Finalize(worker.plan, in_flight, verdict, message);
    // A timeout is the case's own: a program may be slow on one scene only, so the rest run in
    // a fresh worker, each under its own limits. A crash of the toolchain comes from the program,
    // which every case of the shader shares.
    std::vector<std::size_t> rest;
    for (std::size_t i = worker.next + 1; i < worker.pending.size(); ++i) {
      const std::size_t index = worker.pending[i];
      if (verdict == CaseStatus::kCrash && plan.results[index].shader == shader) {
        Finalize(worker.plan, index, verdict, "not run: " + id + " of the same shader crashed");
      } else {
        rest.push_back(index);
      }
    }
    if (!rest.empty()) restart_.push_back({worker.plan, std::move(rest)});
  }

  double CpuSeconds() const {
    return config_.cpu_seconds > 0.0
               ? config_.cpu_seconds
               : config_.timeout_seconds * std::max(1, config_.llvmpipe_threads);
  }

 public:
  // Workers to restart after End (started by the loop, not while iterating workers_).
  void StartRestarts() {
    for (auto& [plan, pending] : restart_) Start(plan, std::move(pending));
    restart_.clear();
  }

  bool Busy() const { return !queue_.empty() || !workers_.empty() || !restart_.empty(); }

 private:
  GradeRun& run_;
  const GradeConfig& config_;
  const GradeCallbacks& callbacks_;
  std::deque<std::size_t> queue_;
  std::list<Worker> workers_;
  std::vector<std::pair<std::size_t, std::vector<std::size_t>>> restart_;
  // (plan, result index) of cases run again after a signal from outside -> that signal.
  std::map<std::pair<std::size_t, std::size_t>, int> retried_;
  bool have_environment_ = false;
};

}  // namespace

double BudgetTimeout(double budget_seconds, std::size_t pairs, int jobs) {
  if (pairs == 0) return kDefaultCaseTimeoutSeconds;
  const double share =
      budget_seconds * std::max(1, jobs) / static_cast<double>(pairs) - kCaseOverheadSeconds;
  return std::clamp(share, kMinBudgetTimeoutSeconds, kDefaultCaseTimeoutSeconds);
}

int MachineCpus() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  int cpus = ::sched_getaffinity(0, sizeof allowed, &allowed) == 0
                 ? CPU_COUNT(&allowed)
                 : static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN));
  std::ifstream quota_file(kCgroupCpuMax);
  std::string quota;
  double period = 0.0;
  if (quota_file >> quota >> period && quota != "max" && period > 0.0) {
    char* end = nullptr;
    const double microseconds = std::strtod(quota.c_str(), &end);
    if (end != quota.c_str() && microseconds > 0.0) {
      cpus = std::min(cpus, static_cast<int>(std::ceil(microseconds / period)));
    }
  }
  return std::max(1, cpus);
}

SubmissionPlan PlanSubmission(const Suite& suite, const std::string& submission) {
  SubmissionPlan plan;
  plan.submission = submission;
  std::error_code error;
  CaseStatus unusable = CaseStatus::kError;  // the status of every case when `problem` is set
  const fs::file_status status = fs::status(submission, error);
  if (status.type() == fs::file_type::not_found) {
    unusable = CaseStatus::kMissing;
    plan.problem = submission + ": no such submission folder";
  } else if (error) {
    plan.problem = submission + ": cannot open the submission folder: " + error.message();
  } else if (status.type() != fs::file_type::directory) {
    plan.problem = submission + ": " + std::string(DescribeFileType(status.type())) +
                   ", not a submission folder";
  } else if (::access(submission.c_str(), R_OK | X_OK) != 0) {
    plan.problem = submission + ": cannot read the submission folder: " + std::strerror(errno);
  }
  for (const CaseSpec& spec : suite.cases) {
    CaseResult result = Placeholder(spec, submission);
    const auto binding = suite.bindings.find(spec.shader);
    if (!plan.problem.empty()) {
      result.status = unusable;
      result.message = plan.problem;
    } else if (binding != suite.bindings.end() &&
               !HasSourceEntry(fs::path(submission) / binding->second.vertex_file) &&
               !HasSourceEntry(fs::path(submission) / binding->second.fragment_file)) {
      result.status = CaseStatus::kMissing;
      result.message = "the submission has neither " + binding->second.vertex_file + " nor " +
                       binding->second.fragment_file;
    } else {
      plan.to_run.push_back(plan.results.size());
    }
    plan.results.push_back(std::move(result));
  }
  return plan;
}

std::string SubmissionIdentity(const std::string& submission) {
  std::error_code error;
  fs::path path = fs::canonical(submission, error);
  if (error) path = fs::absolute(submission, error).lexically_normal();
  if (error) path = fs::path(submission).lexically_normal();
  if (!path.has_filename() && path.has_relative_path()) path = path.parent_path();
  return path.string();
}

std::vector<std::string> WorkerCommand(const GradeConfig& config, const std::string& submission,
                                       const std::vector<std::string>& case_ids) {
  const double cpu = config.cpu_seconds > 0.0
                         ? config.cpu_seconds
                         : config.timeout_seconds * std::max(1, config.llvmpipe_threads);
  // NAME=VALUE, so that a folder starting with '-' is not read as an option.
  std::vector<std::string> command = {config.worker_binary, "grade-worker",
                                      "--submission=" + submission,
                                      "--cpu-seconds=" + FormatNumber(cpu)};
  for (const std::string& folder : config.suite.suites) command.push_back("--suite=" + folder);
  if (!config.suite.cases.empty()) command.push_back("--cases=" + config.suite.cases);
  if (!config.feedback) command.push_back("--no-feedback");
  if (config.feedback && !config.feedback_cache.empty()) {
    command.push_back("--feedback-cache=" + config.feedback_cache);
  }
  if (config.initializers_graded) command.push_back("--initializers=graded");
  for (const auto& [shader, formulas] : config.formulas) {
    std::string joined;
    for (const std::string& f : formulas) joined += (joined.empty() ? "" : ",") + f;
    command.push_back("--accept=" + shader + "=" + joined);
  }
  command.push_back("--");
  command.insert(command.end(), case_ids.begin(), case_ids.end());
  return command;
}

void KeepResults(SubmissionPlan& plan, const std::function<bool(std::size_t index)>& keep) {
  const std::set<std::size_t> runs(plan.to_run.begin(), plan.to_run.end());
  std::vector<CaseResult> results;
  std::vector<std::size_t> to_run;
  for (std::size_t i = 0; i < plan.results.size(); ++i) {
    if (!keep(i)) continue;
    if (runs.contains(i)) to_run.push_back(results.size());
    results.push_back(std::move(plan.results[i]));
  }
  plan.results = std::move(results);
  plan.to_run = std::move(to_run);
}

GradeRun Grade(std::vector<SubmissionPlan> plans, const GradeConfig& config,
               const GradeCallbacks& callbacks) {
  GradeRun run;
  run.submissions = std::move(plans);
  Scheduler scheduler(run, config, callbacks);
  scheduler.Run();
  return run;
}

}  // namespace shadecheck
