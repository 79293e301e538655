// What the fuzz targets share: the input written as a file where its reader looks for it (every
// reader takes a path, and the file checks are part of what is fuzzed), in one scratch folder per
// process that is removed at exit.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace shadecheck::fuzz {

/// The process's scratch folder, made on first use under the temporary folder.
inline const std::filesystem::path& Scratch() {
  struct Folder {
    std::filesystem::path path;
    Folder() {
      path = std::filesystem::temp_directory_path() /
             ("shadecheck-fuzz-" + std::to_string(::getpid()));
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

/// Writes `data` to `relative` under Scratch() (its folders made) and returns its path.
inline std::filesystem::path WriteInput(std::string_view relative, const std::uint8_t* data,
                                        std::size_t size) {
  const std::filesystem::path path = Scratch() / relative;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// The project's folder (the lecture's shaders and cases), fixed when the target was built.
inline std::filesystem::path Project() { return SHADECHECK_SOURCE_DIR; }

}  // namespace shadecheck::fuzz
