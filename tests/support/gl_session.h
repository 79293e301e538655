// One glslang process and one GL context per renderer and test binary, as in a real run.
#pragma once

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "harness/compile/compiler.h"
#include "harness/render/renderer.h"

namespace shadecheck::testing {

/// The binary's compiler.
inline const Compiler& TheCompiler() {
  static const Compiler compiler;
  return compiler;
}

/// The binary's renderer called `name`, or nullptr with the reason in `why` if it cannot be
/// created; created once.
inline Renderer* FindRenderer(std::string_view name, std::string* why = nullptr) {
  static std::map<std::string, Result<std::unique_ptr<Renderer>>, std::less<>> renderers;
  auto found = renderers.find(name);
  if (found == renderers.end()) found = renderers.emplace(name, CreateRenderer(name)).first;
  if (!found->second) {
    if (why != nullptr) *why = found->second.error().message;
    return nullptr;
  }
  return found->second->get();
}

/// The binary's OSMesa renderer; a failure to create it fails the test that asked.
inline Renderer& TheRenderer() {
  std::string why;
  Renderer* renderer = FindRenderer("osmesa", &why);
  if (renderer == nullptr) ADD_FAILURE() << why;
  return *renderer;
}

/// The renderer names end-to-end tests run on: both back ends where both are built.
inline std::vector<std::string> RendererNames() {
  return {std::begin(kRendererNames), std::end(kRendererNames)};
}

/// A test parametrised by renderer name: renderer() is that back end; the test is skipped,
/// saying why, where the back end cannot create a context here (OSMesa must always work).
class RendererTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    std::string why;
    renderer_ = FindRenderer(GetParam(), &why);
    if (renderer_ != nullptr) return;
    if (GetParam() == "osmesa") FAIL() << why;
    std::fprintf(stderr, "skipping on %s: %s\n", GetParam().c_str(), why.c_str());
    GTEST_SKIP() << why;
  }
  Renderer& renderer() { return *renderer_; }

 private:
  Renderer* renderer_ = nullptr;
};

}  // namespace shadecheck::testing
