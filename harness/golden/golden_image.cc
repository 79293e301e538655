#include "harness/golden/golden_image.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <exception>
#include <string>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 4> kChannelNames = {"R", "G", "B", "A"};
constexpr int kChannels = 4;

// The frame buffer of `rgba` (width x height, row 0 at the bottom) as OpenEXR slices: EXR's row
// 0 is the top, so the slices start at the last row and step backwards.
Imf::FrameBuffer FrameBufferOf(float* rgba, int width, int height) {
  Imf::FrameBuffer frame;
  const std::size_t pixel = sizeof(float) * kChannels;
  const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(pixel) * width;
  char* last_row = reinterpret_cast<char*>(rgba) + row * (height - 1);
  for (int c = 0; c < kChannels; ++c) {
    frame.insert(kChannelNames[c],
                 Imf::Slice(Imf::FLOAT, last_row + c * sizeof(float), pixel, -row));
  }
  return frame;
}

}  // namespace

Result<void> WriteGoldenImage(const fs::path& path, const GoldenImage& image) {
  std::string temporary = path.string() + ".XXXXXX.tmp";
  const int fd = ::mkostemps(temporary.data(), 4, O_CLOEXEC);
  if (fd < 0) return Fail(path.string() + ": cannot write the golden image: " + strerror(errno));
  ::fchmod(fd, 0644);  // mkostemps makes it 0600; the image is data to share, as the case file
  ::close(fd);
  try {
    Imf::Header header(image.width, image.height);
    for (const char* name : kChannelNames) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    header.compression() = Imf::ZIP_COMPRESSION;  // lossless
    Imf::OutputFile file(temporary.c_str(), header);
    std::vector<float> pixels = image.rgba;
    file.setFrameBuffer(FrameBufferOf(pixels.data(), image.width, image.height));
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    fs::remove(temporary);
    return Fail(path.string() + ": cannot write the golden image: " + e.what());
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary);
    return Fail(path.string() + ": cannot write the golden image: " + error.message());
  }
  return {};
}

Result<GoldenImage> ReadGoldenImage(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    return Fail(path.string() +
                ": no golden image; record it with `shadecheck run --record` (docs/cases.md)");
  }
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    GoldenImage image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    for (const char* name : kChannelNames) {
      const Imf::Channel* channel = file.header().channels().findChannel(name);
      if (channel == nullptr || channel->type != Imf::FLOAT) {
        return Fail(path.string() + ": not a golden image: no 32-bit float channel " + name);
      }
    }
    if (window.min.x != 0 || window.min.y != 0) {
      return Fail(path.string() + ": not a golden image: its data window does not start at 0,0");
    }
    image.rgba.assign(static_cast<std::size_t>(image.width) * image.height * kChannels, 0.0f);
    file.setFrameBuffer(FrameBufferOf(image.rgba.data(), image.width, image.height));
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const std::exception& e) {
    return Fail(path.string() + ": not a readable golden image: " + e.what());
  }
}

Result<reference::ReferenceImage> GoldenReference(const CaseSpec& spec, const GoldenImage& golden) {
  const int width = spec.scene.width;
  const int height = spec.scene.height;
  if (golden.width != width || golden.height != height) {
    return Fail(GoldenImagePath(spec).string() + ": the golden image is " +
                std::to_string(golden.width) + " x " + std::to_string(golden.height) +
                ", the case draws " + std::to_string(width) + " x " + std::to_string(height) +
                ": record it again with `shadecheck run --record`");
  }
  const GoldenTolerance& tolerance = spec.golden_tolerance;
  reference::ReferenceImage image;
  image.width = width;
  image.height = height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  image.rgba.resize(pixels);
  image.coverage.assign(pixels, reference::Coverage::kCovered);
  image.bands.resize(pixels);
  image.band_sample = 1;
  for (std::size_t i = 0; i < pixels; ++i) {
    reference::PixelBand& band = image.bands[i];
    for (int c = 0; c < kChannels; ++c) {
      const float value = golden.rgba[i * kChannels + c];
      image.rgba[i][c] = value;
      if (std::isnan(value)) {  // the shader wrote NaN when recorded: only NaN again is the same
        band.may_be_nan = true;
        band.lo[c] = INFINITY;
        band.hi[c] = -INFINITY;
        continue;
      }
      const double spread = tolerance.abs + tolerance.rel * std::fabs(value);
      band.lo[c] = std::nextafter(static_cast<float>(value - spread), -INFINITY);
      band.hi[c] = std::nextafter(static_cast<float>(value + spread), INFINITY);
      if (spread == 0.0) band.lo[c] = band.hi[c] = value;
    }
  }
  return image;
}

double GoldenRmse(const GoldenImage& golden, const std::vector<float>& actual) {
  if (golden.rgba.empty() || actual.size() != golden.rgba.size()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const double d = static_cast<double>(actual[i]) - golden.rgba[i];
    if (std::isfinite(d)) sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(actual.size()));
}

}  // namespace shadecheck
