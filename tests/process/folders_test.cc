#include "harness/process/folders.h"

#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

TEST(ExecutableDir, IsTheFolderOfTheRunningBinary) {
  EXPECT_TRUE(fs::exists(ExecutableDir() / "process_tests"));
}

// The test binary lies under build/tests/, not in the build tree's top folder: it reads the suite
// as an installed binary does, and the build tree holds no installed suite beside it.
TEST(ProjectDir, RefusesAnInstalledLayoutWithoutTheSuite) {
  EXPECT_FALSE(IsBuildTreeBinary());
  const auto project = ProjectDir();
  ASSERT_FALSE(project.has_value());
  EXPECT_EQ(project.error().message,
            "error: " + fs::weakly_canonical(ExecutableDir() / kInstalledDataDir).string() +
                ": no shadecheck data here (the lecture suite's shaders/ and cases/, which an "
                "installed shadecheck keeps in ../share/shadecheck beside its binary): reinstall "
                "it, or give --suite");
}

TEST(RelativePathWithoutWorkingFolder, IsNoneWhileTheWorkingFolderIsThere) {
  EXPECT_EQ(RelativePathWithoutWorkingFolder({"cases", "report"}), std::nullopt);
}

TEST(RelativePathWithoutWorkingFolder, NamesTheFirstRelativePathOnceTheFolderIsGone) {
  const fs::path back = fs::current_path();
  std::optional<std::string> relative;
  std::optional<std::string> all_absolute;
  {
    const TempFolder scratch;
    const fs::path gone = scratch.root() / "gone";
    fs::create_directories(gone);
    fs::current_path(gone);
    fs::remove(gone);
    relative = RelativePathWithoutWorkingFolder({"/abs", "cases", "report"});
    all_absolute = RelativePathWithoutWorkingFolder({"/abs"});
    fs::current_path(back);
  }
  EXPECT_EQ(relative,
            "error: the working folder was deleted, so the relative path 'cases' names nothing: "
            "give absolute paths (--report-dir too), or run from a folder that exists");
  EXPECT_EQ(all_absolute, std::nullopt);
}

}  // namespace
}  // namespace shadecheck
