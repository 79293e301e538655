#include "harness/process/folders.h"

#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace shadecheck {

namespace fs = std::filesystem;

fs::path ExecutableDir() {
  std::error_code error;
  const fs::path self = fs::canonical("/proc/self/exe", error);
  return error ? fs::current_path(error) : self.parent_path();
}

bool IsBuildTreeBinary() {
  std::error_code error;
  return fs::equivalent(ExecutableDir(), SHADECHECK_BUILD_DIR, error);
}

Result<fs::path> ProjectDir() {
  std::error_code error;
  // proximate(path, error) would throw without a working folder: it is asked for here.
  const fs::path here = fs::current_path(error);
  const bool no_working_folder = static_cast<bool>(error);
  if (IsBuildTreeBinary()) {
    const fs::path source = SHADECHECK_SOURCE_DIR;
    if (no_working_folder) return source;
    const fs::path relative = fs::proximate(source, here, error);
    return error ? source : relative;
  }
  const fs::path data = fs::weakly_canonical(ExecutableDir() / kInstalledDataDir, error);
  if (error || !fs::is_directory(data / "shaders", error) ||
      !fs::is_directory(data / "cases", error)) {
    return Fail("error: " + data.string() +
                ": no shadecheck data here (the lecture suite's shaders/ and cases/, which an "
                "installed shadecheck keeps in " +
                kInstalledDataDir + " beside its binary): reinstall it, or give --suite");
  }
  if (no_working_folder) return data;
  const fs::path relative = fs::proximate(data, here, error);
  return error || relative.empty() || *relative.begin() == ".." ? data : relative;
}

std::optional<std::string> RelativePathWithoutWorkingFolder(const std::vector<std::string>& paths) {
  char folder[2];  // too small on purpose: ERANGE says the folder is there, ENOENT that it is not
  if (::getcwd(folder, sizeof folder) != nullptr || errno != ENOENT) return std::nullopt;
  for (const std::string& path : paths) {
    if (fs::path(path).is_absolute()) continue;
    return "error: the working folder was deleted, so the relative path '" + path +
           "' names nothing: give absolute paths (--report-dir too), or run from a folder that "
           "exists";
  }
  return std::nullopt;
}

}  // namespace shadecheck
