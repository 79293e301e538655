#include "harness/golden/golden_image.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>

#include "harness/io/atomic_file.h"
#include "harness/io/file_reader.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 4> kChannelNames = {"R", "G", "B", "A"};
constexpr int kChannels = 4;
constexpr FileKind kGoldenFileKind{"the golden image", kMaxGoldenFileBytes};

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

// The message for a golden image of another size than its case draws.
std::string SizeMismatch(const fs::path& path, std::int64_t width, std::int64_t height,
                         int case_width, int case_height) {
  return path.string() + ": the golden image is " + std::to_string(width) + " x " +
         std::to_string(height) + ", the case draws " + std::to_string(case_width) + " x " +
         std::to_string(case_height) + ": record it again with `shadecheck run --record`";
}

}  // namespace

Result<void> WriteGoldenImage(const fs::path& path, const GoldenImage& image) {
  // Encoded in memory first, then written and synced by WriteFileAtomically, which checks every
  // write: OpenEXR's own file writer flushes its last bytes unchecked when it closes, so a full
  // disk gave a short file, renamed over the previous image.
  Imf::StdOSStream encoded;
  try {
    Imf::Header header(image.width, image.height);
    for (const char* name : kChannelNames) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    header.compression() = Imf::ZIP_COMPRESSION;  // lossless
    Imf::OutputFile file(encoded, header);
    std::vector<float> pixels = image.rgba;
    file.setFrameBuffer(FrameBufferOf(pixels.data(), image.width, image.height));
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    return Fail(path.string() + ": cannot write the golden image: " + e.what());
  }
  return WriteFileAtomically(path, encoded.str());
}

Result<GoldenImage> ReadGoldenImage(const fs::path& path, int width, int height) {
  std::error_code error;
  if (!fs::exists(fs::symlink_status(path, error))) {
    return Fail(path.string() +
                ": no golden image; record it with `shadecheck run --record` (docs/cases.md)");
  }
  auto bytes = ReadFile(path, kGoldenFileKind);
  if (!bytes) return std::unexpected(bytes.error());
  try {
    Imf::StdISStream stream;
    stream.str(*bytes);
    Imf::InputFile file(stream);
    const Imath::Box2i window = file.header().dataWindow();
    for (const char* name : kChannelNames) {
      const Imf::Channel* channel = file.header().channels().findChannel(name);
      if (channel == nullptr || channel->type != Imf::FLOAT) {
        return Fail(path.string() + ": not a golden image: no 32-bit float channel " + name);
      }
    }
    if (window.min.x != 0 || window.min.y != 0) {
      return Fail(path.string() + ": not a golden image: its data window does not start at 0,0");
    }
    // The header's size is checked before any pixel is read: it alone decides the allocation.
    const std::int64_t file_width = std::int64_t{window.max.x} + 1;
    const std::int64_t file_height = std::int64_t{window.max.y} + 1;
    if (file_width != width || file_height != height) {
      return Fail(SizeMismatch(path, file_width, file_height, width, height));
    }
    GoldenImage image{width, height, {}};
    image.rgba.assign(static_cast<std::size_t>(width) * height * kChannels, 0.0f);
    file.setFrameBuffer(FrameBufferOf(image.rgba.data(), width, height));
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
    return Fail(SizeMismatch(GoldenImagePath(spec), golden.width, golden.height, width, height));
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
