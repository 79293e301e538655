// A scratch folder for one test, named after it and removed afterwards.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include <gtest/gtest.h>

namespace shadecheck {

/// A fresh folder under the system's temporary folder; Write() fills it with files.
class TempFolder {
 public:
  TempFolder() : root_(std::filesystem::temp_directory_path() / UniqueName()) {
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  /// The folder itself.
  const std::filesystem::path& root() const { return root_; }

  /// Writes `text` to `relative` (folders are made as needed) and returns the file's path.
  std::filesystem::path Write(std::string_view relative, std::string_view text) const {
    const std::filesystem::path file = root_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  static std::string UniqueName() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    return "shadecheck-" + std::string(test->test_suite_name()) + "-" + test->name() + "-" +
           std::to_string(::getpid());
  }

  std::filesystem::path root_;
};

}  // namespace shadecheck

namespace shadecheck::testing {

/// The whole of `file`.
inline std::string Slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `text` with every `from` replaced by `to`.
inline std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) {
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace shadecheck::testing
