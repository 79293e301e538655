// Runs a piece of a test without root's power to read any file, so that permission checks can be
// tested when the tests run as root (as in containers).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <string>

namespace shadecheck::testing {

/// The user id of `nobody` on Debian.
inline constexpr uid_t kNobody = 65534;

/// `compute()`, run in a child process as kNobody when this process is root, else here. The
/// child's answer comes back through a pipe; "(child failed)" if it could not give one.
inline std::string AsNobody(const std::function<std::string()>& compute) {
  if (::geteuid() != 0) return compute();
  int fds[2];
  if (::pipe(fds) != 0) return "(child failed)";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    if (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0) ::_exit(1);
    const std::string answer = compute();
    const ssize_t n = ::write(fds[1], answer.data(), answer.size());
    ::_exit(n == static_cast<ssize_t>(answer.size()) ? 0 : 1);
  }
  ::close(fds[1]);
  std::string answer;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0) answer.append(buffer, n);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "(child failed)";
  return answer;
}

}  // namespace shadecheck::testing
