// A Renderer that keeps the images another one draws: a program given the same inputs again
// (DrawInputBytes) gets the image drawn before. For a case run again with other reference
// options (an accepted formula), which change the reference alone, never what the GPU is given.
#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "harness/render/renderer.h"

namespace shadecheck {

/// Draws through another renderer, keeping what it drew by program and inputs.
class CachingRenderer final : public Renderer {
 public:
  /// Draws through `renderer`, which must outlive it, keeping at most `bytes` of images and their
  /// keys, the oldest dropped first; 0: none, every Render() draws.
  CachingRenderer(Renderer& renderer, std::size_t bytes);

  std::string name() const override { return renderer_.name(); }
  std::string gl_renderer() const override { return renderer_.gl_renderer(); }
  std::string gl_version() const override { return renderer_.gl_version(); }
  using Renderer::LoadProgram;
  Result<ProgramHandle> LoadProgram(const CompiledProgram& program, Frontend frontend) override;
  /// Unloads `program` and forgets its images (the handle may be given out again).
  void UnloadProgram(ProgramHandle program) override;
  /// The image kept of `program` given the same inputs, else the renderer's, kept if it drew one
  /// that fits.
  Result<std::vector<float>> Render(ProgramHandle program, const FrameSetup& frame,
                                    const std::vector<DrawCall>& draws) override;
  /// The renderer's times of the last draw; zero when the last image was a kept one.
  RenderTimes last_render_times() const override;

  /// The bytes kept: the images and their keys.
  std::size_t kept_bytes() const { return kept_bytes_; }

 private:
  using Key = std::pair<ProgramHandle, std::string>;  // the program and its DrawInputBytes
  using Images = std::map<Key, std::vector<float>>;
  static std::size_t BytesOf(const Key& key, const std::vector<float>& image);
  void Forget(Images::iterator kept);

  Renderer& renderer_;
  std::size_t capacity_;
  std::size_t kept_bytes_ = 0;
  Images images_;
  std::deque<Images::iterator> arrivals_;  // every image kept, oldest first
  bool last_kept_ = false;                 // the last Render() returned a kept image
};

}  // namespace shadecheck
