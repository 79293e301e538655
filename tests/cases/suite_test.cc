// Where a suite reads a binding's stage files from, and how messages name its shaders' owner.
#include "harness/cases/suite.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// A binding whose own folder is `folder`.
ShaderBinding BindingIn(const fs::path& folder) {
  ShaderBinding binding;
  binding.folder = folder;
  return binding;
}

TEST(FindSource, TakesTheFirstSourceFolderThatHasTheFile) {
  const TempFolder scratch;
  scratch.Write("second/s.frag", "");
  scratch.Write("first/s.vert", "");
  const fs::path first = scratch.root() / "first", second = scratch.root() / "second";
  Suite suite;
  suite.source_folders = {first, second};
  const ShaderBinding binding = BindingIn(scratch.root() / "own");
  EXPECT_EQ(FindSource(suite, binding, "s.frag"), second / "s.frag");
  EXPECT_EQ(FindSource(suite, binding, "s.vert"), first / "s.vert");
}

TEST(FindSource, AFileNoSourceFolderHasIsTheFirstsUnlessTheSuiteFallsBack) {
  const TempFolder scratch;
  scratch.Write("own/s.vert", "");
  const fs::path submission = scratch.root() / "submission", own = scratch.root() / "own";
  fs::create_directories(submission);
  Suite suite;
  suite.source_folders = {submission};
  const ShaderBinding binding = BindingIn(own);
  EXPECT_EQ(FindSource(suite, binding, "s.vert"), submission / "s.vert");
  suite.falls_back_to_binding_folder = true;
  EXPECT_EQ(FindSource(suite, binding, "s.vert"), own / "s.vert");
}

TEST(FindSource, WithoutSourceFoldersReadsTheBindingsFolder) {
  const TempFolder own;
  EXPECT_EQ(FindSource(Suite{}, BindingIn(own.root()), "s.frag"), own.root() / "s.frag");
  EXPECT_EQ(PrimarySourceFolder(Suite{}, BindingIn(own.root())), own.root());
}

TEST(PrimarySourceFolder, IsTheFirstSourceFolder) {
  Suite suite;
  suite.source_folders = {"submission", "other"};
  EXPECT_EQ(PrimarySourceFolder(suite, BindingIn("own")), fs::path("submission"));
}

TEST(HasSourceEntry, CountsADanglingLinkButNotAMissingName) {
  const TempFolder folder;
  fs::create_symlink(folder.root() / "gone.frag", folder.root() / "s.frag");
  EXPECT_TRUE(HasSourceEntry(folder.root() / "s.frag"));
  EXPECT_FALSE(HasSourceEntry(folder.root() / "t.frag"));
}

TEST(OwnShadersOwner, IsTheLecturesForTheLectureSuiteAndTheSuitesOtherwise) {
  Suite suite;
  EXPECT_EQ(OwnShadersOwner(suite), "the lecture's");
  suite.parts = {SuitePart{}};
  EXPECT_EQ(OwnShadersOwner(suite), "the lecture's");
  suite.parts.front().name = "shading-basics";
  EXPECT_EQ(OwnShadersOwner(suite), "the suite's");
}

}  // namespace
}  // namespace shadecheck
