#include "harness/grade/render_cache.h"

#include <algorithm>

namespace shadecheck {

CachingRenderer::CachingRenderer(Renderer& renderer, std::size_t bytes)
    : renderer_(renderer), capacity_(bytes) {}

Result<ProgramHandle> CachingRenderer::LoadProgram(const CompiledProgram& program,
                                                   Frontend frontend) {
  return renderer_.LoadProgram(program, frontend);
}

void CachingRenderer::UnloadProgram(ProgramHandle program) {
  renderer_.UnloadProgram(program);
  auto kept = images_.lower_bound(Key{program, std::string()});
  while (kept != images_.end() && kept->first.first == program) {
    const auto next = std::next(kept);
    Forget(kept);
    kept = next;
  }
}

Result<std::vector<float>> CachingRenderer::Render(ProgramHandle program, const FrameSetup& frame,
                                                   const std::vector<DrawCall>& draws) {
  last_kept_ = false;
  if (capacity_ == 0) return renderer_.Render(program, frame, draws);
  Key key{program, DrawInputBytes(frame, draws)};
  if (const auto kept = images_.find(key); kept != images_.end()) {
    last_kept_ = true;
    return kept->second;
  }
  auto image = renderer_.Render(program, frame, draws);
  if (!image) return image;
  const std::size_t bytes = BytesOf(key, *image);
  if (bytes > capacity_) return image;
  while (kept_bytes_ + bytes > capacity_) Forget(arrivals_.front());
  kept_bytes_ += bytes;
  arrivals_.push_back(images_.emplace(std::move(key), *image).first);
  return image;
}

RenderTimes CachingRenderer::last_render_times() const {
  return last_kept_ ? RenderTimes{} : renderer_.last_render_times();
}

std::size_t CachingRenderer::BytesOf(const Key& key, const std::vector<float>& image) {
  return key.second.size() + image.size() * sizeof(float);
}

void CachingRenderer::Forget(Images::iterator kept) {
  kept_bytes_ -= BytesOf(kept->first, kept->second);
  arrivals_.erase(std::find(arrivals_.begin(), arrivals_.end(), kept));
  images_.erase(kept);
}

}  // namespace shadecheck
