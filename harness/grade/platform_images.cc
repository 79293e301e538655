#include "harness/grade/platform_images.h"

#include <algorithm>
#include <optional>

#include "harness/cases/toml_fields.h"  // FormatNumber
#include "harness/report/base64.h"
#include "harness/report/png_scale.h"
#include "harness/report/report_images.h"  // ReadReportImage

namespace shadecheck {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kDataUrlPrefix = "data:image/png;base64,";
constexpr double kBytesPerMegabyte = 1e6;

/// One image as read from the report folder.
struct Source {
  std::optional<std::string> png;  // nullopt: unreadable
  int width = 0;                   // pixels
  int height = 0;
  int max_factor = 1;  // the most it may be shrunk, keeping kMinImageSide
};

Source Read(const std::filesystem::path& report_dir, const std::string& file) {
  Source source;
  auto png = ReadReportImage(report_dir, file);
  if (!png || png->empty()) return source;
  const auto decoded = PngSize(*png);  // no PNG: left out like an unreadable file
  if (!decoded) return source;
  source.png = *std::move(png);
  source.width = decoded->width;
  source.height = decoded->height;
  while (std::min(source.width, source.height) / (source.max_factor * 2) >= kMinImageSide) {
    source.max_factor *= 2;
  }
  return source;
}

/// An image as it goes into the file at one step.
struct Encoded {
  std::string url;
  int factor = 1;
};

std::string SizeText(std::size_t max_bytes) {
  return FormatNumber(static_cast<double>(max_bytes) / kBytesPerMegabyte) + " MB";
}

void AppendNote(Json& object, const std::string& note) {
  const std::string text = object.contains("message") ? object["message"].get<std::string>() : "";
  object["message"] = text.empty() ? note : text + "\n" + note;
}

/// `base` with the first `kept` of `encoded` (nullopt: unreadable) in its tests, and the notes.
Json Assemble(const Json& base, const std::vector<TestImage>& images,
              const std::vector<std::optional<Encoded>>& encoded, std::size_t kept,
              std::size_t max_bytes, ImagesAdded* added) {
  Json results = base;
  *added = {};
  std::vector<int> test_factor(results["tests"].size(), 1);
  std::vector<int> test_left_out(results["tests"].size(), 0);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::size_t test = images[i].test;
    if (i >= kept || !encoded[i]) {
      ++test_left_out[test];
      ++added->left_out;
      continue;
    }
    results["tests"][test]["images"].push_back(
        {{"label", images[i].label}, {"url", encoded[i]->url}});
    ++added->shown;
    if (encoded[i]->factor > 1) ++added->shrunk;
    test_factor[test] = std::max(test_factor[test], encoded[i]->factor);
    added->factor = std::max(added->factor, encoded[i]->factor);
  }
  const std::string why = " to keep the results under " + SizeText(max_bytes) + ")";
  for (std::size_t test = 0; test < test_factor.size(); ++test) {
    Json& entry = results["tests"][test];
    if (test_factor[test] > 1) {
      AppendNote(entry, "(images shown at 1/" + std::to_string(test_factor[test]) +
                            " of their width and height" + why);
    }
    if (test_left_out[test] > 0) {
      AppendNote(entry,
                 "(" + std::to_string(test_left_out[test]) + " of its images left out" + why);
    }
  }
  if (added->shrunk > 0) {
    AppendNote(results, "(" + std::to_string(added->shrunk) + " images shown at down to 1/" +
                            std::to_string(added->factor) + " of their width and height" + why);
  }
  if (added->left_out > 0) {
    AppendNote(results, "(" + std::to_string(added->left_out) + " images left out" + why);
  }
  return results;
}

/// `sources` shrunk by `factor` (each at most by its own max_factor), in order, while the URLs'
/// bytes added to `base_bytes` stay within `max_bytes`; the first that passes it is the last one
/// made. Returns them, and whether every source fitted.
std::pair<std::vector<std::optional<Encoded>>, bool> EncodeWithin(
    const std::vector<Source>& sources, int factor, std::size_t base_bytes, std::size_t max_bytes) {
  std::vector<std::optional<Encoded>> encoded;
  std::size_t bytes = base_bytes;
  for (const Source& source : sources) {
    if (!source.png) {
      encoded.emplace_back();
      continue;
    }
    const int own = std::min(factor, source.max_factor);
    std::string png = *source.png;
    if (own > 1) {
      auto scaled = DownscalePng(*source.png, own);
      if (!scaled) {
        encoded.emplace_back();
        continue;
      }
      png = std::move(scaled->png);
    }
    Encoded image{std::string(kDataUrlPrefix) + Base64(png), own};
    bytes += image.url.size();
    encoded.emplace_back(std::move(image));
    if (bytes > max_bytes) return {std::move(encoded), false};
  }
  return {std::move(encoded), true};
}

}  // namespace

std::string JsonText(const nlohmann::ordered_json& json, int indent) {
  return json.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

ImagesAdded AddImagesWithin(Json& results, const std::vector<TestImage>& images,
                            const std::filesystem::path& report_dir, std::size_t max_bytes) {
  ImagesAdded added;
  if (images.empty()) return added;
  std::vector<Source> sources;
  int largest_factor = 1;
  for (const TestImage& image : images) {
    sources.push_back(Read(report_dir, image.file));
    largest_factor = std::max(largest_factor, sources.back().max_factor);
  }
  const std::size_t base_bytes = JsonText(results).size();
  // Step by step: each factor's images are made only as far as they could still fit.
  for (int factor = 1;; factor *= 2) {
    auto [encoded, all] = EncodeWithin(sources, factor, base_bytes, max_bytes);
    if (all) {
      Json whole = Assemble(results, images, encoded, images.size(), max_bytes, &added);
      if (JsonText(whole).size() <= max_bytes) {
        results = std::move(whole);
        return added;
      }
    }
    if (factor < largest_factor) continue;
    // At the smallest: the most images, first to last, that fit with their notes.
    std::size_t low = 0;
    std::size_t high = std::min(encoded.size(), images.size());
    while (low < high) {
      const std::size_t mid = (low + high + 1) / 2;
      ImagesAdded trial;
      if (JsonText(Assemble(results, images, encoded, mid, max_bytes, &trial)).size() <=
          max_bytes) {
        low = mid;
      } else {
        high = mid - 1;
      }
    }
    encoded.resize(images.size());
    results = Assemble(results, images, encoded, low, max_bytes, &added);
    return added;
  }
}

}  // namespace shadecheck
