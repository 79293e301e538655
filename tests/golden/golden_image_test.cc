// Golden images on disk: OpenEXR, float RGBA, every bit kept, top row first.
#include "harness/golden/golden_image.h"

#include <sched.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::HasSubstr;

// A 3 x 2 image whose every channel differs, with the floats a shader can write that a careless
// format loses: -0, a denormal, infinities, NaN, and values that need all 24 bits.
GoldenImage Sample() {
  GoldenImage image{3, 2, {}};
  for (int i = 0; i < 3 * 2 * 4; ++i) image.rgba.push_back(0.1f * static_cast<float>(i) + 1e-7f);
  image.rgba[1] = -0.0f;
  image.rgba[2] = std::numeric_limits<float>::denorm_min();
  image.rgba[5] = std::numeric_limits<float>::infinity();
  image.rgba[6] = -std::numeric_limits<float>::infinity();
  image.rgba[9] = std::numeric_limits<float>::quiet_NaN();
  image.rgba[10] = std::nextafter(1.0f, 2.0f);
  return image;
}

TEST(GoldenImage, ARecordedImageReadsBackBitForBit) {
  const TempFolder scratch;
  const std::filesystem::path path = scratch.root() / "case.golden.exr";
  const GoldenImage written = Sample();
  ASSERT_TRUE(WriteGoldenImage(path, written));
  const auto read = ReadGoldenImage(path, 3, 2);
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->width, 3);
  EXPECT_EQ(read->height, 2);
  ASSERT_EQ(read->rgba.size(), written.rgba.size());
  for (std::size_t i = 0; i < written.rgba.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(read->rgba[i]),
              std::bit_cast<std::uint32_t>(written.rgba[i]))
        << "float " << i;
  }
  // Nothing but the image is left beside it.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch.root()),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(GoldenImage, TheFilesFirstRowIsTheImagesTop) {
  const TempFolder scratch;
  const std::filesystem::path path = scratch.root() / "case.golden.exr";
  const GoldenImage written = Sample();  // row 0 at the bottom, as glReadPixels gives it
  ASSERT_TRUE(WriteGoldenImage(path, written));
  Imf::InputFile file(path.c_str());
  std::vector<float> red(3 * 2, -1.0f);  // EXR's scanlines in its order, first the top
  Imf::FrameBuffer frame;
  frame.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(red.data()), sizeof(float),
                               3 * sizeof(float)));
  file.setFrameBuffer(frame);
  file.readPixels(0, 1);
  for (int x = 0; x < 3; ++x) {
    EXPECT_EQ(red[x], written.rgba[(3 + x) * 4]) << x;  // EXR's row 0 is our row 1, the top
    EXPECT_EQ(red[3 + x], written.rgba[x * 4]) << x;
  }
}

TEST(GoldenImage, WhatIsNoGoldenImageIsNamed) {
  const TempFolder scratch;
  const auto missing = ReadGoldenImage(scratch.root() / "none.golden.exr", 3, 2);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().message,
              HasSubstr("none.golden.exr: no golden image; record it with `shadecheck run "
                        "--record`"));
  std::ofstream(scratch.root() / "text.golden.exr") << "not an image";
  const auto text = ReadGoldenImage(scratch.root() / "text.golden.exr", 3, 2);
  ASSERT_FALSE(text);
  EXPECT_THAT(text.error().message, HasSubstr("text.golden.exr: not a readable golden image"));
  // A folder where the image should be cannot be written over.
  std::filesystem::create_directories(scratch.root() / "dir.golden.exr/inside");
  const auto written = WriteGoldenImage(scratch.root() / "dir.golden.exr", Sample());
  ASSERT_FALSE(written);
  EXPECT_THAT(written.error().message,
              HasSubstr("dir.golden.exr: cannot rename the temporary file to it: Is a directory"));
}

// An EXR file whose header claims `width` x `height` and which holds no pixel: a few KB.
void WriteHeaderOnly(const std::filesystem::path& path, int width, int height) {
  Imf::Header header(width, height);
  for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::FLOAT);
  header.compression() = Imf::ZIP_COMPRESSION;
  Imf::OutputFile file(path.c_str(), header);
}

TEST(GoldenImage, AHeaderOfAnotherSizeIsRefusedBeforeThePixelsAreRead) {
  const TempFolder scratch;
  const std::filesystem::path path = scratch.root() / "case.golden.exr";
  WriteHeaderOnly(path, 8192, 8192);  // 1 GiB of floats, were it believed
  ASSERT_LT(std::filesystem::file_size(path), 1u << 20);
  const auto read = ReadGoldenImage(path, 48, 48);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message, path.string() +
                                      ": the golden image is 8192 x 8192, the case draws 48 x 48: "
                                      "record it again with `shadecheck run --record`");
}

TEST(GoldenImage, AFifoIsNamedAsAFifo) {
  const TempFolder scratch;
  const std::filesystem::path path = scratch.root() / "case.golden.exr";
  ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0);
  const auto read = ReadGoldenImage(path, 3, 2);  // opened to read, it would wait forever
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message,
            path.string() + ": the golden image is a FIFO (named pipe), not a regular file");
}

TEST(GoldenImage, ALinkToADeviceIsRefusedUnread) {
  const TempFolder scratch;
  const std::filesystem::path path = scratch.root() / "case.golden.exr";
  std::filesystem::create_symlink("/dev/zero", path);
  const auto read = ReadGoldenImage(path, 3, 2);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message, path.string() +
                                      ": the golden image is a symbolic link leading outside its "
                                      "folder " +
                                      scratch.root().string() + " (to /dev/zero)");
}

// A disk that is full when the image is recorded again: the previous image stays, and the error
// says the disk is full. A tmpfs in a mount namespace of the child's own (needs root).
TEST(GoldenImage, ARecordingOnAFullDiskKeepsThePreviousImage) {
  const TempFolder scratch;
  const std::filesystem::path disk = scratch.root() / "disk";
  std::filesystem::create_directories(disk);
  const std::filesystem::path path = disk / "case.golden.exr";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::unshare(CLONE_NEWNS) != 0 ||
        ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=1m") != 0) {
      ::_exit(77);
    }
    GoldenImage before = Sample();
    if (!WriteGoldenImage(path, before)) ::_exit(3);
    {
      std::ofstream fill(disk / "fill", std::ios::binary);  // every free page taken
      const std::string block(1 << 16, 'x');
      while (fill.write(block.data(), static_cast<std::streamsize>(block.size()))) {
      }
    }
    GoldenImage after = Sample();
    for (float& v : after.rgba) v += 1.0f;
    const auto written = WriteGoldenImage(path, after);
    if (written || written.error().message.find("No space left on device") == std::string::npos) {
      ::_exit(4);
    }
    const auto read = ReadGoldenImage(path, 3, 2);
    if (!read) ::_exit(5);
    for (std::size_t i = 0; i < before.rgba.size(); ++i) {
      if (std::bit_cast<std::uint32_t>(read->rgba[i]) !=
          std::bit_cast<std::uint32_t>(before.rgba[i])) {
        ::_exit(6);
      }
    }
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "3: the first recording failed, 4: the full disk was not named, 5: the previous image "
         "is unreadable, 6: it changed";
}

TEST(GoldenImage, TheBandIsTheToleranceRoundedOutwards) {
  CaseSpec spec;
  spec.path = "cases/x.toml";
  spec.scene.width = 3;
  spec.scene.height = 2;
  spec.golden_tolerance.abs = 0.01;
  spec.golden_tolerance.rel = 0.1;
  const GoldenImage golden = Sample();
  const auto image = GoldenReference(spec, golden);
  ASSERT_TRUE(image) << image.error().message;
  const float value = golden.rgba[4 * 4 + 1];  // an ordinary one
  const reference::PixelBand& band = image->bands[4];
  EXPECT_LE(band.lo[1], value - (0.01 + 0.1 * value));
  EXPECT_GE(band.hi[1], value + (0.01 + 0.1 * value));
  EXPECT_TRUE(image->bands[2].may_be_nan);  // the recorded NaN: only NaN is the same
  EXPECT_GT(image->bands[2].lo[1], image->bands[2].hi[1]);
  spec.scene.width = 4;
  const auto wrong_size = GoldenReference(spec, golden);
  ASSERT_FALSE(wrong_size);
  EXPECT_THAT(wrong_size.error().message,
              HasSubstr("cases/x.golden.exr: the golden image is 3 x 2, the case draws 4 x 2"));
}

}  // namespace
}  // namespace shadecheck
