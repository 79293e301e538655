// What the shadecheck subcommands share: exit codes and where the project's files are.
#pragma once

#include <malloc.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "core/result.h"
#include "harness/render/renderer.h"
#include "harness/session/console.h"  // the exit codes
#include "harness/session/session.h"

namespace shadecheck {

/// Large allocations below this come from the heap and stay there when freed: each case
/// allocates images of a few MB (256 x 256 pixels of colours, bands, coverage), and getting them
/// from the kernel afresh costs a page fault per page and zeroing (docs/performance.md).
inline constexpr int kMmapThresholdBytes = 256 << 20;

/// Makes freed memory reused instead of returned to the kernel (call first in main).
inline void KeepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);
  mallopt(M_TRIM_THRESHOLD, 2 * kMmapThresholdBytes);
}

/// The glibc tunable that makes malloc ask for transparent huge pages (madvise), read only when a
/// process starts.
inline constexpr const char* kHugePagesTunable = "glibc.malloc.hugetlb=1";

/// Restarts the process with kHugePagesTunable added to GLIBC_TUNABLES, unless some
/// glibc.malloc.hugetlb value is set already (call first in main). A case's images are a few MB
/// each; in 4 KiB pages the first cases' fresh memory cost a page fault per page (about 3 ms per
/// 256 x 256 case here, docs/performance.md), in 2 MiB pages one per 2 MiB. Where the kernel has
/// no transparent huge pages the tunable does nothing; if the restart fails, the run goes on.
inline void UseHugePages(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr) return;
  std::string value = kHugePagesTunable;
  if (tunables != nullptr && *tunables != '\0') value = std::string(tunables) + ":" + value;
  if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}

/// Prints `error`'s message, which reads as a line of its own, to stderr; returns kExitBadInput.
inline int PrintError(const Error& error) {
  std::cerr << error.message << "\n";
  return kExitBadInput;
}

/// Prints why `stop` ended a session to stderr; returns kExitInterrupted when interrupted, else
/// kExitBadInput.
inline int PrintStop(const SessionStop& stop) {
  std::cerr << stop.message << "\n";
  return stop.interrupted ? kExitInterrupted : kExitBadInput;
}

/// Set by the first SIGINT or SIGTERM after CatchInterrupts().
inline volatile std::sig_atomic_t g_interrupted = 0;

/// First SIGINT/SIGTERM: sets g_interrupted, and the command stops where it safely can. A second
/// one ends the process.
extern "C" inline void OnInterrupt(int signal_number) {
  if (g_interrupted != 0) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  g_interrupted = 1;
}

/// Installs OnInterrupt for SIGINT and SIGTERM.
inline void CatchInterrupts() {
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
}

/// When the working folder is gone (deleted under the process), the error of the first of `paths`
/// that is relative and so names nothing, in one line; nullopt when there is none or the folder
/// is there. Absolute paths need no working folder.
inline std::optional<std::string> RelativePathWithoutWorkingFolder(
    const std::vector<std::string>& paths) {
  char folder[2];  // too small on purpose: ERANGE says the folder is there, ENOENT that it is not
  if (::getcwd(folder, sizeof folder) != nullptr || errno != ENOENT) return std::nullopt;
  for (const std::string& path : paths) {
    if (std::filesystem::path(path).is_absolute()) continue;
    return "error: the working folder was deleted, so the relative path '" + path +
           "' names nothing: give absolute paths (--report-dir too), or run from a folder that "
           "exists";
  }
  return std::nullopt;
}

/// The folder holding the shadecheck executable (build/, or PREFIX/bin when installed).
inline std::filesystem::path ExecutableDir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe", error);
  return error ? std::filesystem::current_path(error) : self.parent_path();
}

/// Where an installed shadecheck keeps the lecture suite, relative to ExecutableDir()
/// (`cmake --install` puts it there: PREFIX/bin/shadecheck, PREFIX/share/shadecheck/).
inline constexpr const char* kInstalledDataDir = "../share/shadecheck";

/// The report folder when no --report-dir is given, relative to the working directory
/// (docs/report.md).
inline constexpr const char* kDefaultReportDir = "shadecheck-report";

/// Help text of every subcommand's --report-dir option.
inline constexpr const char* kReportDirHelp = "Report folder (default: ./shadecheck-report)";

/// Help text of every subcommand's --renderer option.
inline constexpr const char* kRendererHelp =
    "GL back end: osmesa (default) or egl (Mesa's llvmpipe without OSMesa, docs/renderers.md)";

/// Help text of the --inline-images flag of every subcommand that writes a report folder.
inline constexpr const char* kInlineImagesHelp =
    "Embed the images in report.html (data: URIs), making it one self-contained file";

/// The values --renderer accepts.
inline std::vector<std::string> RendererNames() {
  return {std::begin(kRendererNames), std::end(kRendererNames)};
}

/// Whether this is the binary of the build tree it was built in (build/shadecheck), which reads
/// the lecture suite from the source tree; any other, installed or copied, reads its own data.
inline bool IsBuildTreeBinary() {
  std::error_code error;
  return std::filesystem::equivalent(ExecutableDir(), SHADECHECK_BUILD_DIR, error);
}

/// The folder of the lecture suite (shaders/ with their binding files, cases/ with the rubric):
/// the source tree for the build tree's binary, else ExecutableDir()/kInstalledDataDir, which must
/// hold shaders/ and cases/ (an installed binary never falls back to the tree it was built from).
/// The folder is given relative to the working directory, so messages read `cases/x.toml:3:1:
/// ...` when run from the project root; an installed suite too, unless it lies outside the working
/// directory (then /usr/share/shadecheck/cases/x.toml, not ../../usr). Without a working folder
/// (deleted under the process) it is given absolute.
inline Result<std::filesystem::path> ProjectDir() {
  std::error_code error;
  // proximate(path, error) would throw without a working folder: it is asked for here.
  const std::filesystem::path here = std::filesystem::current_path(error);
  const bool no_working_folder = static_cast<bool>(error);
  if (IsBuildTreeBinary()) {
    const std::filesystem::path source = SHADECHECK_SOURCE_DIR;
    if (no_working_folder) return source;
    const std::filesystem::path relative = std::filesystem::proximate(source, here, error);
    return error ? source : relative;
  }
  const std::filesystem::path data =
      std::filesystem::weakly_canonical(ExecutableDir() / kInstalledDataDir, error);
  if (error || !std::filesystem::is_directory(data / "shaders", error) ||
      !std::filesystem::is_directory(data / "cases", error)) {
    return Fail("error: " + data.string() +
                ": no shadecheck data here (the lecture suite's shaders/ and cases/, which an "
                "installed shadecheck keeps in " +
                kInstalledDataDir + " beside its binary): reinstall it, or give --suite");
  }
  if (no_working_folder) return data;
  const std::filesystem::path relative = std::filesystem::proximate(data, here, error);
  return error || relative.empty() || *relative.begin() == ".." ? data : relative;
}

}  // namespace shadecheck
