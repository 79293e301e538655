// One glslang process and one GL context per renderer and test binary, as in a real run.
#pragma once

#include <cctype>
#include <cstdio>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "harness/compile/compiler.h"
#include "harness/compile/stage_file.h"
#include "harness/render/renderer.h"

namespace shadecheck::testing {

/// The binary's compiler.
inline const Compiler& TheCompiler() {
  static const Compiler compiler;
  return compiler;
}

/// `binding`'s own stages (its vertex and fragment files) compiled by TheCompiler, once per
/// binding file in the binary; fails with the read or compile error.
inline Result<const CompiledProgram*> BindingProgram(const ShaderBinding& binding) {
  static auto* programs = new std::map<std::string, CompiledProgram, std::less<>>();
  if (auto found = programs->find(binding.path); found != programs->end()) return &found->second;
  auto vertex = ReadStage((binding.folder / binding.vertex_file).string());
  if (!vertex) return std::unexpected(vertex.error());
  auto fragment = ReadStage((binding.folder / binding.fragment_file).string());
  if (!fragment) return std::unexpected(fragment.error());
  auto compiled = TheCompiler().Compile(*vertex, *fragment);
  if (!compiled) return std::unexpected(compiled.error());
  return &programs->emplace(binding.path, *std::move(compiled)).first->second;
}

/// The binary's renderer called `name`, or nullptr with the reason in `why` if it cannot be
/// created; created once and never destroyed: Mesa tears its global state down in exit handlers
/// registered while it runs, and a context destroyed after those crashes.
inline Renderer* FindRenderer(std::string_view name, std::string* why = nullptr) {
  static auto* renderers = new std::map<std::string, Result<Renderer*>, std::less<>>();
  auto found = renderers->find(name);
  if (found == renderers->end()) {
    auto created = CreateRenderer(name);
    Result<Renderer*> kept = created ? Result<Renderer*>(created->release())
                                     : Result<Renderer*>(std::unexpected(created.error()));
    found = renderers->emplace(name, std::move(kept)).first;
  }
  if (!found->second) {
    if (why != nullptr) *why = found->second.error().message;
    return nullptr;
  }
  return *found->second;
}

/// The binary's OSMesa renderer; a failure to create it fails the test that asked.
inline Renderer& TheRenderer() {
  std::string why;
  Renderer* renderer = FindRenderer("osmesa", &why);
  if (renderer == nullptr) ADD_FAILURE() << why;
  return *renderer;
}

/// The renderer names end-to-end tests run on: every back end; those that cannot create a
/// context here are skipped (RendererForTest).
inline std::vector<std::string> RendererNames() {
  return {std::begin(kRendererNames), std::end(kRendererNames)};
}

/// The renderer `name` for a test, or nullptr: then the test should GTEST_SKIP(). OSMesa must
/// work (its absence fails the test); another back end's absence is printed with the reason.
inline Renderer* RendererForTest(std::string_view name) {
  std::string why;
  Renderer* renderer = FindRenderer(name, &why);
  if (renderer != nullptr) return renderer;
  if (name == "osmesa") {
    ADD_FAILURE() << why;
  } else {
    std::fprintf(stderr, "skipping on %s: %s\n", std::string(name).c_str(), why.c_str());
  }
  return nullptr;
}

/// "egl", "ambient_basic_egl": a parameter turned into a test-name part.
inline std::string TestNamePart(std::string text) {
  for (char& c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return text;
}

/// Names a renderer-parametrised test after its renderer ("osmesa", "egl").
inline std::string RendererParamName(const ::testing::TestParamInfo<std::string>& param) {
  return param.param;
}

/// A test parametrised by renderer name; renderer() is that back end (skipped when absent).
class RendererTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    renderer_ = RendererForTest(GetParam());
    if (renderer_ == nullptr) GTEST_SKIP() << GetParam() << " is not available here";
  }
  Renderer& renderer() { return *renderer_; }

 private:
  Renderer* renderer_ = nullptr;
};

}  // namespace shadecheck::testing
