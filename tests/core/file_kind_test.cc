#include "core/file_kind.h"

#include <sys/stat.h>

#include <filesystem>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

TEST(DescribeFileType, NamesEachKindAsTheMessagesDo) {
  EXPECT_EQ(DescribeFileType(fs::file_type::regular), "a regular file");
  EXPECT_EQ(DescribeFileType(fs::file_type::directory), "a folder");
  EXPECT_EQ(DescribeFileType(fs::file_type::fifo), "a FIFO (named pipe)");
  EXPECT_EQ(DescribeFileType(fs::file_type::character), "a character device");
  EXPECT_EQ(DescribeFileType(fs::file_type::block), "a block device");
  EXPECT_EQ(DescribeFileType(fs::file_type::socket), "a socket");
  EXPECT_EQ(DescribeFileType(fs::file_type::symlink), "a symbolic link");
}

TEST(DescribeFileType, AnyOtherTypeIsOfAnUnknownKind) {
  EXPECT_EQ(DescribeFileType(fs::file_type::unknown), "an unknown kind of file");
  EXPECT_EQ(DescribeFileType(fs::file_type::none), "an unknown kind of file");
}

TEST(FileTypeOfMode, GivesTheTypeOfEachModeFormat) {
  EXPECT_EQ(FileTypeOfMode(S_IFREG | 0644), fs::file_type::regular);
  EXPECT_EQ(FileTypeOfMode(S_IFDIR | 0755), fs::file_type::directory);
  EXPECT_EQ(FileTypeOfMode(S_IFIFO), fs::file_type::fifo);
  EXPECT_EQ(FileTypeOfMode(S_IFCHR), fs::file_type::character);
  EXPECT_EQ(FileTypeOfMode(S_IFBLK), fs::file_type::block);
  EXPECT_EQ(FileTypeOfMode(S_IFSOCK), fs::file_type::socket);
  EXPECT_EQ(FileTypeOfMode(S_IFLNK), fs::file_type::symlink);
  EXPECT_EQ(FileTypeOfMode(0), fs::file_type::unknown);
}

TEST(FileTypeOfMode, AgreesWithTheFilesystemLibraryOnARealDevice) {
  struct stat status {};
  ASSERT_EQ(::stat("/dev/null", &status), 0);
  EXPECT_EQ(FileTypeOfMode(status.st_mode), fs::status("/dev/null").type());
}

}  // namespace
}  // namespace shadecheck
