#include "harness/compile/stage_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/as_nobody.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr const char* kShader = "#version 330 core\nvoid main() {}\n";
/// Bytes of the hostile file: the size an over-long submission would have.
constexpr off_t kHundredMegabytes = off_t{100} << 20;

TEST(StageFile, ReadsARegularFile) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("sub/a.frag", kShader);
  auto stage = ReadStage(file.string());
  ASSERT_TRUE(stage) << stage.error().message;
  EXPECT_EQ(stage->path, file.string());
  EXPECT_EQ(stage->text, kShader);
}

TEST(StageFile, ByteOrderMarkIsDropped) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("sub/a.frag", std::string("\xEF\xBB\xBF") + kShader);
  auto stage = ReadStage(file.string());
  ASSERT_TRUE(stage) << stage.error().message;
  EXPECT_EQ(stage->text, kShader);
}

TEST(StageFile, CarriageReturnLineEndsAreReadAsNewlines) {
  const TempFolder scratch;
  const fs::path old_mac = scratch.Write("sub/a.frag", "#version 330 core\rvoid main() {}\r");
  const fs::path windows = scratch.Write("sub/b.frag", "#version 330 core\r\nvoid main() {}\r\n");
  for (const fs::path& file : {old_mac, windows}) {
    auto stage = ReadStage(file.string());
    ASSERT_TRUE(stage) << stage.error().message;
    EXPECT_EQ(stage->text, kShader) << file;
  }
}

TEST(StageFile, EachLineEndOfAMixtureIsOneNewline) {
  // CR LF is one line end, LF CR two, a lone CR and a lone LF one each; a mark past the start is
  // text (a zero-width no-break space), left to the compiler.
  EXPECT_EQ(NormalizedSource("a\r\nb\n\rc\rd\ne"), "a\nb\n\nc\nd\ne");
  EXPECT_EQ(NormalizedSource("a\xEF\xBB\xBF"), "a\xEF\xBB\xBF");
  EXPECT_EQ(NormalizedSource("\r\r\n"), "\n\n");
}

TEST(StageFile, MissingFileIsAnErrorSayingWhy) {
  auto stage = ReadStage("no/such/file.frag");
  ASSERT_FALSE(stage);
  EXPECT_EQ(stage.error().message,
            "no/such/file.frag: error: cannot read the shader file: No such file or directory");
}

TEST(StageFile, SymlinkInsideItsFolderIsRead) {
  const TempFolder scratch;
  scratch.Write("sub/shared.glsl", kShader);
  const fs::path link = scratch.root() / "sub" / "a.frag";
  fs::create_symlink("shared.glsl", link);
  auto stage = ReadStage(link.string());
  ASSERT_TRUE(stage) << stage.error().message;
  EXPECT_EQ(stage->text, kShader);
}

TEST(StageFile, SymlinkLeadingOutsideItsFolderIsRefused) {
  const TempFolder scratch;
  const fs::path outside = scratch.Write("other/secret.frag", kShader);
  fs::create_directories(scratch.root() / "sub");
  const fs::path link = scratch.root() / "sub" / "a.frag";
  fs::create_symlink("../other/secret.frag", link);
  auto stage = ReadStage(link.string());
  ASSERT_FALSE(stage);
  EXPECT_EQ(stage.error().message,
            link.string() + ": error: the shader file is a symbolic link leading outside its " +
                "folder " + (scratch.root() / "sub").string() + " (to " +
                fs::canonical(outside).string() + ")");
}

TEST(StageFile, SymlinkLoopIsAnErrorSayingWhy) {
  const TempFolder scratch;
  fs::create_directories(scratch.root() / "sub");
  const fs::path link = scratch.root() / "sub" / "a.frag";
  fs::create_symlink("a.frag", link);
  auto stage = ReadStage(link.string());
  ASSERT_FALSE(stage);
  EXPECT_EQ(stage.error().message,
            link.string() +
                ": error: cannot read the shader file: Too many levels of symbolic "
                "links");
}

TEST(StageFile, FifoIsRefusedWithoutBlocking) {
  const TempFolder scratch;
  fs::create_directories(scratch.root() / "sub");
  const fs::path fifo = scratch.root() / "sub" / "a.frag";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  auto stage = ReadStage(fifo.string());  // opening it to read would wait for a writer forever
  ASSERT_FALSE(stage);
  EXPECT_EQ(stage.error().message,
            fifo.string() + ": error: the shader file is a FIFO (named pipe), not a regular file");
}

TEST(StageFile, DeviceIsRefused) {
  const TempFolder scratch;
  fs::create_directories(scratch.root() / "sub");
  const fs::path device = scratch.root() / "sub" / "a.frag";
  if (::mknod(device.c_str(), S_IFCHR | 0644, ::makedev(1, 5)) != 0) {  // what /dev/zero is
    GTEST_SKIP() << "cannot make a device node here (needs CAP_MKNOD)";
  }
  auto stage = ReadStage(device.string());
  ASSERT_FALSE(stage);
  EXPECT_EQ(stage.error().message,
            device.string() +
                ": error: the shader file is a character device, not a regular "
                "file");
}

TEST(StageFile, FolderIsRefused) {
  const TempFolder scratch;
  const fs::path folder = scratch.root() / "sub" / "a.frag";
  fs::create_directories(folder);
  auto stage = ReadStage(folder.string());
  ASSERT_FALSE(stage);
  EXPECT_EQ(stage.error().message,
            folder.string() + ": error: the shader file is a folder, not a regular file");
}

TEST(StageFile, UnreadableFileIsAnErrorSayingWhy) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("sub/a.frag", kShader);
  fs::permissions(file, fs::perms::none);
  const std::string message = testing::AsNobody([&file] {
    auto stage = ReadStage(file.string());
    return stage ? std::string("(read)") : stage.error().message;
  });
  EXPECT_EQ(message, file.string() + ": error: cannot read the shader file: Permission denied");
}

TEST(StageFile, HugeFileIsRefusedUnread) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("sub/a.frag", "");
  ASSERT_EQ(::truncate(file.c_str(), kHundredMegabytes), 0);  // sparse: no disk, no time
  auto stage = ReadStage(file.string());
  ASSERT_FALSE(stage);
  EXPECT_EQ(stage.error().message, file.string() +
                                       ": error: the shader file is 104857600 bytes, over the "
                                       "limit of 16777216");
}

TEST(StageFile, FileOfExactlyTheLimitIsRead) {
  const TempFolder scratch;
  const fs::path file = scratch.Write("sub/a.frag", "");
  ASSERT_EQ(::truncate(file.c_str(), static_cast<off_t>(kMaxShaderFileBytes)), 0);
  auto stage = ReadStage(file.string());
  ASSERT_TRUE(stage) << stage.error().message;
  EXPECT_EQ(stage->text.size(), kMaxShaderFileBytes);
}

}  // namespace
}  // namespace shadecheck
