// One glslang process and one OSMesa context per test binary, as in a real run.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "harness/compile/compiler.h"
#include "harness/render/renderer.h"

namespace shadecheck::testing {

/// The binary's compiler.
inline const Compiler& TheCompiler() {
  static const Compiler compiler;
  return compiler;
}

/// The binary's renderer; a failure to create it fails the test that asked first.
inline Renderer& TheRenderer() {
  static std::unique_ptr<Renderer> renderer = [] {
    auto created = CreateOsMesaRenderer();
    if (!created) ADD_FAILURE() << created.error().message;
    return created ? std::move(*created) : nullptr;
  }();
  return *renderer;
}

}  // namespace shadecheck::testing
