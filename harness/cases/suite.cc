#include "harness/cases/suite.h"

namespace shadecheck {

std::filesystem::path FindSource(const Suite& suite, const ShaderBinding& binding,
                                 const std::string& file) {
  for (const std::filesystem::path& folder : suite.source_folders) {
    if (HasSourceEntry(folder / file)) return folder / file;
  }
  if (suite.source_folders.empty() || suite.falls_back_to_binding_folder) {
    return binding.folder / file;
  }
  return suite.source_folders.front() / file;
}

std::filesystem::path PrimarySourceFolder(const Suite& suite, const ShaderBinding& binding) {
  return suite.source_folders.empty() ? binding.folder : suite.source_folders.front();
}

std::string_view OwnShadersOwner(const Suite& suite) {
  const bool lecture = suite.parts.size() == 1 && suite.parts.front().name.empty();
  return lecture || suite.parts.empty() ? "the lecture's" : "the suite's";
}

bool HasSourceEntry(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::symlink_status(path, error).type() !=
         std::filesystem::file_type::not_found;
}

}  // namespace shadecheck
