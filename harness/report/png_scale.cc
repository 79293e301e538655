#include "harness/report/png_scale.h"

#include <png.h>

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace shadecheck {
namespace {

constexpr int kChannelsRgba = 4;
constexpr double kMaxByte = 255.0;
// The most pixels decoded: the largest image a case draws, 4096 x 4096; a PNG's header may claim
// any size, and decoding it would take that much memory before anything could refuse it.
constexpr std::size_t kMaxPixels = std::size_t{4096} * 4096;

std::size_t At(std::size_t x, std::size_t y, std::size_t width) {
  return (y * width + x) * kChannelsRgba;
}

std::uint8_t ToByte(double value) {
  return static_cast<std::uint8_t>(std::lround(std::fmin(std::fmax(value, 0.0), kMaxByte)));
}

}  // namespace

Result<std::string> EncodePng(int width, int height, const std::uint8_t* rgba, bool fast) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGBA;
  if (fast) image.flags = PNG_IMAGE_FLAG_FAST;
  // Encoded once into a buffer of libpng's bound (asking for the size first encodes twice).
  std::string encoded(PNG_IMAGE_PNG_SIZE_MAX(image), '\0');
  png_alloc_size_t size = encoded.size();
  if (png_image_write_to_memory(&image, encoded.data(), &size, 0, rgba, 0, nullptr) == 0) {
    return Fail(std::string("cannot encode the PNG: ") + image.message);
  }
  encoded.resize(size);
  return encoded;
}

Result<ScaledPng> PngSize(std::string_view png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&image, png.data(), png.size()) == 0) {
    return Fail(std::string("not a PNG libpng reads: ") + image.message);
  }
  ScaledPng size{{}, static_cast<int>(image.width), static_cast<int>(image.height)};
  png_image_free(&image);
  return size;
}

Result<ScaledPng> DownscalePng(std::string_view png, int factor) {
  if (factor < 1) return Fail("cannot shrink an image by " + std::to_string(factor));
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&image, png.data(), png.size()) == 0) {
    return Fail(std::string("not a PNG libpng reads: ") + image.message);
  }
  if (std::size_t{image.width} * image.height > kMaxPixels) {
    png_image_free(&image);
    return Fail("a PNG of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                " pixels is larger than any case draws");
  }
  image.format = PNG_FORMAT_RGBA;
  const std::size_t width = image.width;
  const std::size_t height = image.height;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr) == 0) {
    return Fail(std::string("cannot decode the PNG: ") + image.message);
  }
  const auto step = static_cast<std::size_t>(factor);
  const std::size_t out_width = (width + step - 1) / step;
  const std::size_t out_height = (height + step - 1) / step;
  std::vector<std::uint8_t> out(out_width * out_height * kChannelsRgba);
  for (std::size_t oy = 0; oy < out_height; ++oy) {
    for (std::size_t ox = 0; ox < out_width; ++ox) {
      double colour[3] = {0.0, 0.0, 0.0};  // sums of channel x alpha
      double alpha = 0.0;
      double count = 0.0;
      for (std::size_t y = oy * step; y < std::min(height, (oy + 1) * step); ++y) {
        for (std::size_t x = ox * step; x < std::min(width, (ox + 1) * step); ++x) {
          const std::uint8_t* p = &pixels[At(x, y, width)];
          for (int c = 0; c < 3; ++c) colour[c] += static_cast<double>(p[c]) * p[3];
          alpha += p[3];
          count += 1.0;
        }
      }
      std::uint8_t* q = &out[At(ox, oy, out_width)];
      for (int c = 0; c < 3; ++c) q[c] = alpha > 0.0 ? ToByte(colour[c] / alpha) : 0;
      q[3] = ToByte(alpha / count);
    }
  }
  // Default compression: these copies are made to be small.
  auto encoded = EncodePng(static_cast<int>(out_width), static_cast<int>(out_height), out.data(),
                           /*fast=*/false);
  if (!encoded) return std::unexpected(encoded.error());
  return ScaledPng{*std::move(encoded), static_cast<int>(out_width), static_cast<int>(out_height)};
}

}  // namespace shadecheck
