// The lecture's ten shaders as compositions (shaders/*.toml's [model] tables, reference/
// composition.h) against the per-shader C++ models they replaced (tests/reference/legacy/): on
// every case of the suite, with its options and effects, the reference image is the same bit for
// bit (values, bands and their flags, branch bands, coverage, depth). The comparison takes only
// these as input, so every verdict is the same too.
#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "harness/cases/case_file.h"
#include "harness/runner/case_reference.h"
#include "reference/composition.h"
#include "reference/rasterizer.h"
#include "tests/reference/legacy/legacy_registry.h"
#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using reference::EffectSet;
using reference::ReferenceImage;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

/// Whether `a` and `b` hold the same bits.
template <typename T>
bool SameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool SameBand(const reference::PixelBand& a, const reference::PixelBand& b) {
  return SameBits(a.lo, b.lo) && SameBits(a.hi, b.hi) && a.undefined == b.undefined &&
         a.may_be_nan == b.may_be_nan && a.ambiguous == b.ambiguous && a.cleared == b.cleared &&
         a.hulled == b.hulled && a.branches == b.branches;
}

/// The first pixel where `a` and `b` differ, described; empty if none.
std::string FirstDifference(const ReferenceImage& a, const ReferenceImage& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size() ||
      a.bands.size() != b.bands.size() || a.depth.size() != b.depth.size()) {
    return "different sizes";
  }
  if (a.depth_ties != b.depth_ties) return "different depth ties";
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const std::string at = " at pixel " + std::to_string(i % static_cast<std::size_t>(a.width)) +
                           ", " + std::to_string(i / static_cast<std::size_t>(a.width));
    if (!SameBits(a.rgba[i], b.rgba[i])) return "value" + at;
    if (a.coverage[i] != b.coverage[i]) return "coverage" + at;
    if (!a.depth.empty() &&
        (!SameBits(a.depth[i], b.depth[i]) || !SameBits(a.depth_bounds[i], b.depth_bounds[i]))) {
      return "depth" + at;
    }
    if (!a.bands.empty() && !SameBand(a.bands[i], b.bands[i])) return "band" + at;
  }
  if (a.branch_bands.size() != b.branch_bands.size()) return "different branch band counts";
  for (std::size_t i = 0; i < a.branch_bands.size(); ++i) {
    if (a.branch_bands[i].size() != b.branch_bands[i].size())
      return "branch band " + std::to_string(i);
    for (std::size_t k = 0; k < a.branch_bands[i].size(); ++k) {
      const reference::BranchBand& x = a.branch_bands[i][k];
      const reference::BranchBand& y = b.branch_bands[i][k];
      if (x.choices.choices != y.choices.choices || x.choices.count != y.choices.count ||
          !SameBand(x.band, y.band)) {
        return "branch band " + std::to_string(i) + "." + std::to_string(k);
      }
    }
  }
  return "";
}

TEST(CompositionIdentity, EveryLectureCaseDrawsTheSameBitsAsTheRetiredCppModels) {
  auto bindings = LoadBindings(kProject / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCases(kProject / "cases", *bindings);
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_GE(cases->size(), 300U);

  int compared = 0;
  for (const CaseSpec& spec : *cases) {
    SCOPED_TRACE(spec.id);
    if (spec.golden) continue;
    const ShaderBinding& binding = bindings->at(spec.shader);
    ASSERT_TRUE(binding.model);
    auto program = testing::BindingProgram(binding);
    ASSERT_TRUE(program) << program.error().message;
    auto composed = BuildCaseReference(binding, (*program)->interface, spec);
    ASSERT_TRUE(composed) << composed.error().message;
    // The C++ model of the same name on the same uniforms, corrections (as its options) and
    // effects.
    const reference::legacy::ModelOptions options = reference::legacy::OptionsOf(spec.corrections);
    EffectSet effects;
    for (const std::string& name : composed->effects) {
      if (auto effect = reference::EffectNamed(name);
          effect && *effect != reference::Effect::kDepthTest) {
        effects.Add(*effect);
      }
    }
    // The retired phong model claimed the ambient effect it has no term for, and always
    // simulated it; it reads no effects.
    auto required = reference::legacy::LegacyRequiredEffects(spec.shader);
    ASSERT_TRUE(required) << required.error().message;
    effects = effects | *required;
    CaseReference legacy;
    legacy.depth_test = composed->depth_test;
    legacy.provoking_first = composed->provoking_first;
    for (std::size_t i = 0; i < composed->models.size(); ++i) {
      auto model = reference::legacy::MakeLegacyModel(spec.shader, composed->reference_uniforms[i],
                                                      options, effects);
      ASSERT_TRUE(model) << model.error().message;
      EXPECT_EQ((*model)->varyings(), composed->models[i]->varyings());
      legacy.models.push_back(*std::move(model));
      legacy.meshes.push_back(composed->meshes[i]);
    }
    auto expected = DrawCaseReference(legacy, spec);
    auto actual = DrawCaseReference(*composed, spec);
    ASSERT_EQ(expected.has_value(), actual.has_value());
    if (!expected) {
      EXPECT_EQ(expected.error().message, actual.error().message);
      continue;
    }
    EXPECT_EQ(FirstDifference(*expected, *actual), "");
    ++compared;
  }
  EXPECT_GE(compared, 300);
}

TEST(CompositionIdentity, TheBindingFilesWriteTheLectureCompositions) {
  auto bindings = LoadBindings(kProject / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  int lecture = 0;
  for (const std::string_view name : reference::LectureCompositionNames()) {
    SCOPED_TRACE(name);
    const auto binding = bindings->find(name);
    ASSERT_NE(binding, bindings->end());
    ASSERT_TRUE(binding->second.model);
    EXPECT_TRUE(*binding->second.model == *reference::LectureComposition(name));
    ++lecture;
  }
  EXPECT_EQ(lecture, 10);
}

}  // namespace
}  // namespace shadecheck
