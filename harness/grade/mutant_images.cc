#include "harness/grade/mutant_images.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <system_error>
#include <utility>

#include "harness/compile/stage_file.h"
#include "harness/io/file_reader.h"
#include "harness/io/scratch_folder.h"
#include "harness/runner/runner.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

/// The first bytes of a cache file; a file that does not start so, or whose length or checksum
/// disagrees with its header, is not taken (it is drawn again and replaced).
constexpr std::string_view kCacheMagic = "shadecheck-feedback-image 1\n";

constexpr FileKind kCacheFileKind{"the feedback cache file", kMaxFeedbackCacheFileBytes};

/// A 128-bit key of `parts`, as 32 hexadecimal digits: two differently salted hashes of them.
std::string KeyOf(std::initializer_list<std::string_view> parts) {
  std::string joined;
  for (const std::string_view part : parts) {
    joined += std::to_string(part.size());
    joined += ':';
    joined += part;
  }
  char out[33];
  const std::size_t a = std::hash<std::string>{}("a" + joined);
  const std::size_t b = std::hash<std::string>{}("b" + joined);
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return out;
}

std::uint64_t Checksum(std::string_view bytes) {
  return std::hash<std::string_view>{}(bytes);
}

}  // namespace

std::vector<float> ImagePixels(const std::vector<float>& image, int width, int height,
                               ImagePart part) {
  if (part == ImagePart::kWhole) return image;
  const std::vector<std::uint8_t> mask = StratifiedMask(width, height, kSignatureStratum);
  std::vector<float> out;
  for (std::size_t i = 0; i < mask.size() && (i + 1) * 4 <= image.size(); ++i) {
    if (mask[i] == 0) continue;
    out.insert(out.end(), image.begin() + static_cast<std::ptrdiff_t>(i * 4),
               image.begin() + static_cast<std::ptrdiff_t>(i * 4 + 4));
  }
  return out;
}

std::vector<std::uint8_t> StratifiedMask(int width, int height, int stratum) {
  std::vector<std::uint8_t> mask(
      static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(height, 0)),
      0);
  if (stratum <= 1) {
    std::fill(mask.begin(), mask.end(), 1);
    return mask;
  }
  for (int by = 0; by < height; by += stratum) {
    for (int bx = 0; bx < width; bx += stratum) {
      // A fixed scramble of the block's position picks its pixel.
      const auto hash = static_cast<std::uint32_t>(bx / stratum) * 73856093u ^
                        static_cast<std::uint32_t>(by / stratum) * 19349663u;
      const int x =
          std::min(bx + static_cast<int>(hash % static_cast<std::uint32_t>(stratum)), width - 1);
      const int y = std::min(by + static_cast<int>((hash / static_cast<std::uint32_t>(stratum)) %
                                                   static_cast<std::uint32_t>(stratum)),
                             height - 1);
      mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x)] = 1;
    }
  }
  return mask;
}

struct MutantImages::Vocabulary {
  const ShaderBinding* binding = nullptr;
  StageSource vertex;  // the own shader's stages
  StageSource fragment;
  std::vector<Mutant> mutants;
  std::vector<std::string> keys;  // each mutant's, of its two stages' texts
  Suite own;                      // the own shader alone, for its draw inputs
  std::unique_ptr<Runner> own_runner;
  std::map<std::string, std::string, std::less<>> case_keys;  // by case id
  std::unique_ptr<ScratchFolder> scratch;
  // The mutant loaded last, alone in a runner of its own (which keeps the own shader's
  // initialisers from one mutant to the next).
  std::size_t loaded = static_cast<std::size_t>(-1);
  Suite loaded_suite;
  std::unique_ptr<Runner> loaded_runner;
  // The whole image of the mutant and case drawn last for a signature, which a check of the
  // whole image asks for next.
  std::optional<std::pair<std::pair<std::size_t, std::string>, std::optional<std::vector<float>>>>
      last_drawn;
  // Images asked for already, by mutant, case id and part.
  std::map<std::tuple<std::size_t, std::string, ImagePart>, std::optional<std::vector<float>>>
      memo;
};

MutantImages::MutantImages(const Compiler& compiler, Renderer& renderer, const Suite& suite,
                           fs::path cache_folder, std::string renderer_id)
    : compiler_(compiler),
      renderer_(renderer),
      suite_(suite),
      cache_folder_(std::move(cache_folder)),
      renderer_id_(std::move(renderer_id)) {}

MutantImages::~MutantImages() = default;

Result<MutantImages::Vocabulary*> MutantImages::VocabularyOf(std::string_view shader) {
  if (const auto found = vocabularies_.find(shader); found != vocabularies_.end()) {
    if (!found->second) return Fail("shader '" + std::string(shader) + "' has no vocabulary");
    return found->second.get();
  }
  std::unique_ptr<Vocabulary>& slot = vocabularies_[std::string(shader)];
  const auto binding = suite_.bindings.find(shader);
  if (binding == suite_.bindings.end()) return Fail("unknown shader '" + std::string(shader) + "'");
  auto v = std::make_unique<Vocabulary>();
  v->binding = &binding->second;
  const ShaderBinding& b = binding->second;
  auto vertex = ReadStage((b.folder / b.vertex_file).string());
  if (!vertex) return std::unexpected(vertex.error());
  auto fragment = ReadStage((b.folder / b.fragment_file).string());
  if (!fragment) return std::unexpected(fragment.error());
  v->vertex = std::move(*vertex);
  v->fragment = std::move(*fragment);
  auto mutants = MutateStage(Stage::kVertex, b.vertex_file, v->vertex.text);
  if (!mutants) return std::unexpected(mutants.error());
  auto fragment_mutants = MutateStage(Stage::kFragment, b.fragment_file, v->fragment.text);
  if (!fragment_mutants) return std::unexpected(fragment_mutants.error());
  v->mutants = std::move(*mutants);
  v->mutants.insert(v->mutants.end(), std::make_move_iterator(fragment_mutants->begin()),
                    std::make_move_iterator(fragment_mutants->end()));
  for (const Mutant& mutant : v->mutants) {
    const bool vertex_edit = mutant.stage == Stage::kVertex;
    v->keys.push_back(KeyOf({renderer_id_, vertex_edit ? mutant.text : v->vertex.text,
                             vertex_edit ? v->fragment.text : mutant.text}));
  }
  v->own = suite_;
  v->own.cases.clear();
  v->own.source_folders.clear();  // the binding's own folder
  v->own.falls_back_to_binding_folder = false;
  v->own_runner = std::make_unique<Runner>(compiler_, renderer_);
  v->scratch = std::make_unique<ScratchFolder>("shadecheck-feedback");
  slot = std::move(v);
  return slot.get();
}

Result<std::span<const Mutant>> MutantImages::MutantsOf(std::string_view shader) {
  auto vocabulary = VocabularyOf(shader);
  if (!vocabulary) return std::unexpected(vocabulary.error());
  return std::span<const Mutant>((*vocabulary)->mutants);
}

Result<std::string> MutantImages::CaseKey(Vocabulary& v, const CaseSpec& spec) {
  if (const auto found = v.case_keys.find(spec.id); found != v.case_keys.end()) {
    return found->second;
  }
  const auto draws = v.own_runner->Draws(v.own, spec);
  if (!draws) return std::unexpected(draws.error());
  return v.case_keys[spec.id] = KeyOf({DrawInputBytes(draws->frame, draws->draws)});
}

std::optional<std::optional<std::vector<float>>> MutantImages::ReadCached(
    const fs::path& file, std::size_t floats) const {
  std::error_code error;
  if (!fs::exists(file, error)) return std::nullopt;
  auto bytes = ReadFile(file, kCacheFileKind);
  if (!bytes) return std::nullopt;
  const std::string_view text = *bytes;
  constexpr std::size_t kHeader = kCacheMagic.size() + 1 + 2 * sizeof(std::uint64_t);
  if (text.size() < kHeader || !text.starts_with(kCacheMagic)) return std::nullopt;
  const char status = text[kCacheMagic.size()];
  std::uint64_t count = 0;
  std::uint64_t checksum = 0;
  std::memcpy(&count, text.data() + kCacheMagic.size() + 1, sizeof count);
  std::memcpy(&checksum, text.data() + kCacheMagic.size() + 1 + sizeof count, sizeof checksum);
  const std::string_view payload = text.substr(kHeader);
  if (Checksum(payload) != checksum) return std::nullopt;
  if (status == 0 && count == 0 && payload.empty()) {
    return std::optional<std::vector<float>>();
  }
  if (status != 1 || count != floats || payload.size() != floats * sizeof(float)) {
    return std::nullopt;
  }
  std::vector<float> image(floats);
  std::memcpy(image.data(), payload.data(), payload.size());
  return std::optional<std::vector<float>>(std::move(image));
}

void MutantImages::WriteCached(const fs::path& file,
                               const std::optional<std::vector<float>>& image) const {
  std::string payload;
  if (image) {
    payload.assign(reinterpret_cast<const char*>(image->data()), image->size() * sizeof(float));
  }
  const std::uint64_t count = image ? image->size() : 0;
  const std::uint64_t checksum = Checksum(payload);
  std::string bytes(kCacheMagic);
  bytes += image ? '\1' : '\0';
  bytes.append(reinterpret_cast<const char*>(&count), sizeof count);
  bytes.append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  bytes += payload;
  // Written beside it under a name of this process's, then renamed over it: a reader sees the
  // whole file or none; one cut short by a fault fails its checksum and is drawn again.
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  const fs::path temporary = file.string() + "." + std::to_string(::getpid()) + ".tmp";
  if (WriteScratchFile(temporary, bytes, "the feedback cache file")) {
    fs::rename(temporary, file, error);
    if (error) fs::remove(temporary, error);
  }
}

Result<std::optional<std::vector<float>>> MutantImages::Image(const CaseSpec& spec,
                                                              std::size_t index, ImagePart part) {
  auto vocabulary = VocabularyOf(spec.shader);
  if (!vocabulary) return std::unexpected(vocabulary.error());
  Vocabulary& v = **vocabulary;
  if (index >= v.mutants.size()) return Fail("no mutant " + std::to_string(index));
  const auto memo_key = std::make_tuple(index, spec.id, part);
  if (const auto found = v.memo.find(memo_key); found != v.memo.end()) return found->second;

  const auto case_key = CaseKey(v, spec);
  if (!case_key) return std::unexpected(case_key.error());
  const std::size_t pixels =
      static_cast<std::size_t>(spec.scene.width) * static_cast<std::size_t>(spec.scene.height);
  const std::vector<std::uint8_t> mask =
      StratifiedMask(spec.scene.width, spec.scene.height, kSignatureStratum);
  const std::size_t floats =
      part == ImagePart::kWhole
          ? pixels * 4
          : 4 * static_cast<std::size_t>(std::count(mask.begin(), mask.end(), std::uint8_t{1}));
  const fs::path file =
      cache_folder_.empty()
          ? fs::path()
          : cache_folder_ / (v.keys[index] + "-" + *case_key +
                             (part == ImagePart::kWhole ? "-whole" : "-signature"));
  if (!file.empty()) {
    if (auto cached = ReadCached(file, floats)) return v.memo[memo_key] = std::move(*cached);
  }
  if (part == ImagePart::kWhole && v.last_drawn &&
      v.last_drawn->first == std::make_pair(index, spec.id)) {
    if (!file.empty()) WriteCached(file, v.last_drawn->second);
    return v.memo[memo_key] = v.last_drawn->second;
  }
  if (v.loaded != index) {
    if (v.loaded_runner) v.loaded_runner->DropPrograms();
    auto root = v.scratch->root();
    if (!root) return std::unexpected(root.error());
    const fs::path folder = *root / std::to_string(index);
    const Mutant& mutant = v.mutants[index];
    const bool vertex_edit = mutant.stage == Stage::kVertex;
    SHADECHECK_RETURN_IF_ERROR(WriteScratchFile(folder / v.binding->vertex_file,
                                                vertex_edit ? mutant.text : v.vertex.text,
                                                "the mutant's source"));
    SHADECHECK_RETURN_IF_ERROR(WriteScratchFile(folder / v.binding->fragment_file,
                                                vertex_edit ? v.fragment.text : mutant.text,
                                                "the mutant's source"));
    v.loaded_suite = v.own;
    v.loaded_suite.source_folders = {folder};
    if (!v.loaded_runner) v.loaded_runner = std::make_unique<Runner>(compiler_, renderer_);
    v.loaded = index;
    ++loaded_;
  }
  std::optional<std::vector<float>> image;
  v.last_drawn.reset();
  if (auto drawn = v.loaded_runner->Draw(v.loaded_suite, spec)) {
    image = ImagePixels(*drawn, spec.scene.width, spec.scene.height, part);
    if (part == ImagePart::kSignature) {
      v.last_drawn.emplace(std::make_pair(index, spec.id), std::move(*drawn));
    }
  } else if (part == ImagePart::kSignature) {
    v.last_drawn.emplace(std::make_pair(index, spec.id), std::nullopt);
  }
  if (!file.empty()) WriteCached(file, image);
  return v.memo[memo_key] = std::move(image);
}

}  // namespace shadecheck
