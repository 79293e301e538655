#include "harness/render/renderer.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace shadecheck {
namespace {

template <typename T>
void AppendBytes(std::string& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

}  // namespace

std::string DrawInputBytes(const FrameSetup& frame, const std::vector<DrawCall>& draws) {
  std::string out;
  AppendBytes(out, frame.width);
  AppendBytes(out, frame.height);
  AppendBytes(out, frame.clear_color);
  AppendBytes(out, frame.depth_test);
  AppendBytes(out, frame.clear_depth);
  AppendBytes(out, frame.provoking_first);
  AppendBytes(out, frame.unorm8);
  for (const DrawCall& draw : draws) {
    AppendBytes(out, draw.uniforms.size());
    for (const auto& [name, value] : draw.uniforms) {
      out += name;
      out += '\0';
      AppendBytes(out, value.type);
      AppendBytes(out, value.v);
    }
    AppendBytes(out, draw.attributes.size());
    for (const AttributeBinding& binding : draw.attributes) {
      AppendBytes(out, binding.location);
      AppendBytes(out, binding.attribute);
    }
    AppendBytes(out, draw.mesh->vertices.size());
    for (const Vertex& vertex : draw.mesh->vertices) {
      AppendBytes(out, vertex.position);
      AppendBytes(out, vertex.normal);
      AppendBytes(out, vertex.color);
    }
    AppendBytes(out, draw.mesh->indices.size());
    out.append(reinterpret_cast<const char*>(draw.mesh->indices.data()),
               draw.mesh->indices.size() * sizeof(std::uint32_t));
  }
  return out;
}

Result<std::unique_ptr<Renderer>> CreateRenderer(std::string_view name) {
  if (name == "osmesa") return CreateOsMesaRenderer();
  if (name == "egl") return CreateEglRenderer();
  return Fail("render: unknown renderer '" + std::string(name) + "' (osmesa or egl)");
}

Result<void> ProbeRenderer(std::string_view name) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    return Fail(std::string("render: cannot create a pipe: ") + std::strerror(errno));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    return Fail(std::string("render: cannot start a process: ") + std::strerror(errno));
  }
  if (pid == 0) {  // the child: make the context, say what went wrong, never return
    ::close(pipe_fds[0]);
    auto renderer = CreateRenderer(name);
    if (renderer) ::_exit(0);
    const std::string& message = renderer.error().message;
    [[maybe_unused]] const ssize_t n = ::write(pipe_fds[1], message.data(), message.size());
    ::_exit(1);
  }
  ::close(pipe_fds[1]);
  std::string message;
  char buffer[512];
  while (true) {
    const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    message.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  if (WIFEXITED(status)) return Fail(message);
  const char* abbreviation = WIFSIGNALED(status) ? ::sigabbrev_np(WTERMSIG(status)) : nullptr;
  const std::string signal_name =
      abbreviation != nullptr ? std::string("SIG") + abbreviation : "a signal";
  const char* driver = std::getenv("GALLIUM_DRIVER");
  std::string hint = "Mesa's llvmpipe may be missing (the Debian package libgl1-mesa-dri)";
  if (driver != nullptr) {
    hint = "GALLIUM_DRIVER=" + std::string(driver) +
           " may name no Gallium driver of this Mesa: unset it, or name an installed one such as "
           "llvmpipe";
  }
  return Fail("render: creating the " + std::string(name) + " context crashed with " + signal_name +
              ": " + hint);
}

}  // namespace shadecheck
