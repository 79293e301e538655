#include "harness/io/scratch_folder.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>

namespace shadecheck {

namespace fs = std::filesystem;

ScratchFolder::ScratchFolder(std::string_view prefix) {
  static std::atomic<int> counter{0};
  const fs::path temp = fs::temp_directory_path(error_);
  if (error_) return;
  root_ = temp / (std::string(prefix) + "-" + std::to_string(::getpid()) + "-" +
                  std::to_string(counter++));
  fs::remove_all(root_, error_);
  if (!error_) fs::create_directories(root_, error_);
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  if (!root_.empty()) fs::remove_all(root_, ignored);
}

Result<fs::path> ScratchFolder::root() const {
  if (error_) return Fail("cannot make a scratch folder: " + error_.message());
  return root_;
}

Result<void> WriteScratchFile(const fs::path& file, std::string_view text, std::string_view what) {
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (error || !out) return Fail(file.string() + ": cannot write " + std::string(what));
  return {};
}

}  // namespace shadecheck
