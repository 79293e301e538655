#include "harness/io/scratch_folder.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

std::string Contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(ScratchFolder, IsAFreshEmptyFolderRemovedWithItsFilesWhenItGoes) {
  fs::path root;
  {
    const ScratchFolder scratch("shadecheck-scratch-test");
    auto made = scratch.root();
    ASSERT_TRUE(made) << made.error().message;
    root = *made;
    EXPECT_TRUE(fs::is_directory(root));
    EXPECT_TRUE(fs::is_empty(root));
    EXPECT_TRUE(root.filename().string().starts_with("shadecheck-scratch-test-"));
    std::ofstream(root / "inside.txt") << "x";
  }
  EXPECT_FALSE(fs::exists(root));
}

TEST(ScratchFolder, TwoAtOnceAreTwoFolders) {
  const ScratchFolder a("shadecheck-scratch-test");
  const ScratchFolder b("shadecheck-scratch-test");
  ASSERT_TRUE(a.root());
  ASSERT_TRUE(b.root());
  EXPECT_NE(*a.root(), *b.root());
}

TEST(WriteScratchFile, MakesItsFolderAndReplacesTheFile) {
  const TempFolder folder;
  const fs::path file = folder.root() / "deep" / "er" / "f.txt";
  ASSERT_TRUE(WriteScratchFile(file, "first, longer", "the file"));
  ASSERT_TRUE(WriteScratchFile(file, "second", "the file"));
  EXPECT_EQ(Contents(file), "second");
}

TEST(WriteScratchFile, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
  const TempFolder folder;
  const fs::path file = folder.Write("plain", "") / "f.txt";  // under a regular file
  const auto written = WriteScratchFile(file, "x", "the shader");
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message, file.string() + ": cannot write the shader");
}

}  // namespace
}  // namespace shadecheck
