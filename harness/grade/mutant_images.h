// The feedback's vocabulary: every one-edit mutant of a suite's own shaders (the files beside the
// binding files: the lecture's), and their images on the GPU the student's images come from.
// An image is drawn the first time a feedback needs it and kept, in memory and in a cache folder
// that every worker of a grade run shares (the report folder's feedback-cache/), so that a class
// draws each (mutant, case) image once and each later failing student costs a comparison.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "harness/cases/suite.h"
#include "harness/compile/compiler.h"
#include "harness/mutate/mutator.h"
#include "harness/render/renderer.h"

namespace shadecheck {

class Runner;

/// The folder of the report folder that grade's workers keep the mutants' images in.
inline constexpr std::string_view kFeedbackCacheFolder = "feedback-cache";
/// The largest feedback cache file read: a 1024 x 1024 case's whole image and its header. A
/// larger one, like any file that is not a sound image of its key, is drawn again and replaced.
inline constexpr std::uint64_t kMaxFeedbackCacheFileBytes = std::uint64_t{1024} * 1024 * 16 + 64;

/// The pixels a signature holds: one in each block of this many pixels square
/// (StratifiedMask), a 16th of an image; a mutant is screened on them before it is drawn whole.
inline constexpr int kSignatureStratum = 4;

/// width x height flags with one pixel set in each `stratum` x `stratum` block, at a position a
/// fixed scramble of the block's varies (at the suite's sizes every row and every column of the
/// image holds one). Every pixel for stratum <= 1.
std::vector<std::uint8_t> StratifiedMask(int width, int height, int stratum);

/// Which pixels of an image are asked for.
enum class ImagePart {
  kSignature,  // the StratifiedMask(kSignatureStratum) pixels, in scan order, RGBA each
  kWhole,      // every pixel, RGBA, row 0 at the bottom
};

/// `image` (width x height RGBA floats) cut to `part`'s pixels.
std::vector<float> ImagePixels(const std::vector<float>& image, int width, int height,
                               ImagePart part);

/// Images of the mutants of one suite's own shaders on its cases.
class MutantImages {
 public:
  /// Draws on `renderer` with `compiler`, for `suite`'s bindings; `cache_folder` empty: images
  /// are kept in memory only. `renderer_id` names the driver (its GL_RENDERER and GL_VERSION):
  /// an image cached by another driver is never taken.
  MutantImages(const Compiler& compiler, Renderer& renderer, const Suite& suite,
               std::filesystem::path cache_folder, std::string renderer_id);
  ~MutantImages();
  MutantImages(const MutantImages&) = delete;
  MutantImages& operator=(const MutantImages&) = delete;

  /// The mutants of `shader`'s own stages by every mutation operator (MutationOperators), in
  /// MutateStage's order, vertex stage first; fails when its sources cannot be read or parsed.
  Result<std::span<const Mutant>> MutantsOf(std::string_view shader);

  /// Mutant `index` of MutantsOf(spec.shader) drawn on `spec`, cut to `part`; nullopt when it
  /// does not compile or the case errs with it (no image to compare). Fails only when the own
  /// shader itself cannot be drawn on the case or the scratch files cannot be written.
  Result<std::optional<std::vector<float>>> Image(const CaseSpec& spec, std::size_t index,
                                                  ImagePart part);

  /// How many mutants this object loaded to draw (the others' images came from the cache).
  int loaded() const { return loaded_; }

 private:
  struct Vocabulary;
  Result<Vocabulary*> VocabularyOf(std::string_view shader);
  // The key of what decides the image of the own shader's program on `spec` (DrawInputBytes).
  Result<std::string> CaseKey(Vocabulary& vocabulary, const CaseSpec& spec);
  std::optional<std::optional<std::vector<float>>> ReadCached(const std::filesystem::path& file,
                                                              std::size_t floats) const;
  void WriteCached(const std::filesystem::path& file,
                   const std::optional<std::vector<float>>& image) const;

  const Compiler& compiler_;
  Renderer& renderer_;
  const Suite& suite_;
  std::filesystem::path cache_folder_;
  std::string renderer_id_;
  std::map<std::string, std::unique_ptr<Vocabulary>, std::less<>> vocabularies_;
  int loaded_ = 0;
};

}  // namespace shadecheck
