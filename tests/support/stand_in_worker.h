// Stand-in worker programs for the grader's tests: shell scripts in a test's folder.
#pragma once

#include <sys/stat.h>

#include <string>

#include "tests/support/temp_folder.h"

namespace shadecheck::testing {

/// An executable shell script `name` in `folder` running `body`; its path.
inline std::string Script(const TempFolder& folder, const std::string& body,
                          const std::string& name = "worker.sh") {
  const auto path = folder.Write(name, "#!/bin/sh\n" + body + "\n");
  ::chmod(path.c_str(), 0755);
  return path.string();
}

}  // namespace shadecheck::testing
