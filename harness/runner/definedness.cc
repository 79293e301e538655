#include "harness/runner/definedness.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <optional>
#include <thread>

namespace shadecheck {
namespace {

// Where a case with no defined pixel is blamed: the [uniforms] value without which it has one
// (tried in file order), else line 1 of its file.
SourcePos Culprit(const ShaderBinding& binding, const ShaderInterface& interface,
                  const CaseSpec& spec) {
  std::vector<std::pair<std::string, SourcePos>> overrides;
  for (const auto& [name, value] : spec.overrides) overrides.emplace_back(name, value.where);
  std::sort(overrides.begin(), overrides.end(), [](const auto& a, const auto& b) {
    return std::pair(a.second.line, a.second.column) < std::pair(b.second.line, b.second.column);
  });
  for (const auto& [name, where] : overrides) {
    CaseSpec without = spec;
    without.overrides.erase(name);
    auto built = BuildCaseReference(binding, interface, without);
    if (!built) continue;
    if (auto defined = CaseIsDefined(*built, without); defined && *defined) return where;
  }
  return SourcePos{spec.path, 1, 1};
}

// The error for one case, if it has one.
std::optional<std::string> CheckCase(const ShaderBinding& binding,
                                     const Result<CompiledProgram>& program, const CaseSpec& spec) {
  // A case whose reference cannot be built is the run's to report (an error of that case).
  // A golden case's band is its recorded image's: defined wherever it is.
  if (spec.informational || spec.golden || !program) return std::nullopt;
  auto built = BuildCaseReference(binding, program->interface, spec);
  if (!built) return std::nullopt;
  auto defined = CaseIsDefined(*built, spec);
  if (!defined || *defined) return std::nullopt;
  return At(Culprit(binding, program->interface, spec), kNoDefinedPixel);
}

}  // namespace

bool IsDefinedPixel(const reference::ReferenceImage& image, std::size_t i) {
  if (i >= image.bands.size() || image.coverage[i] != reference::Coverage::kCovered) return false;
  const reference::PixelBand& band = image.bands[i];
  if (band.undefined) return false;
  for (std::size_t c = 0; c < 3; ++c) {  // the colour; alpha alone is no lighting
    if (std::isfinite(band.lo[c]) && std::isfinite(band.hi[c])) return true;
  }
  return false;
}

bool HasDefinedPixel(const reference::ReferenceImage& image, int grid) {
  const auto step = static_cast<std::size_t>(std::max(grid, 1));
  const auto width = static_cast<std::size_t>(image.width);
  const auto height = static_cast<std::size_t>(image.height);
  if (image.bands.size() != width * height) return false;
  for (std::size_t y = 0; y < height; y += step) {
    for (std::size_t x = 0; x < width; x += step) {
      if (IsDefinedPixel(image, y * width + x)) return true;
    }
  }
  return false;
}

Result<bool> CaseIsDefined(const CaseReference& case_reference, const CaseSpec& spec) {
  const int side = std::max(spec.scene.width, spec.scene.height);
  const int grid = std::max(1, side / kDefinednessGridSide);
  CaseDrawOptions on_grid;  // bands, every one computed
  for (const int step : {grid, 1}) {
    on_grid.query.grid = step;
    auto image = DrawCaseReference(case_reference, spec, on_grid);
    if (!image) return std::unexpected(image.error());
    if (HasDefinedPixel(*image, step)) return true;
    if (step == 1) break;
  }
  return false;
}

OwnPrograms CompileOwnPrograms(const Suite& suite, const Compiler& compiler,
                               const std::vector<CaseSpec>& cases) {
  OwnPrograms programs;
  for (const CaseSpec& spec : cases) {
    const auto binding = suite.bindings.find(spec.shader);
    if (programs.contains(spec.shader) || binding == suite.bindings.end()) continue;
    const std::filesystem::path own = std::filesystem::path(binding->second.path).parent_path();
    const auto vertex = ReadStage((own / binding->second.vertex_file).string());
    const auto fragment = ReadStage((own / binding->second.fragment_file).string());
    if (!vertex) {
      programs.emplace(spec.shader, std::unexpected(vertex.error()));
    } else if (!fragment) {
      programs.emplace(spec.shader, std::unexpected(fragment.error()));
    } else {
      programs.emplace(spec.shader, compiler.Compile(*vertex, *fragment));
    }
  }
  return programs;
}

Result<void> CheckCasesDefined(const Suite& suite, const Compiler& compiler,
                               const std::vector<CaseSpec>& cases, int threads) {
  return CheckCasesDefined(suite, CompileOwnPrograms(suite, compiler, cases), cases, threads);
}

Result<void> CheckCasesDefined(const Suite& suite, const OwnPrograms& programs,
                               const std::vector<CaseSpec>& cases, int threads) {
  std::vector<std::optional<std::string>> errors(cases.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      const CaseSpec& spec = cases[i];
      const auto program = programs.find(spec.shader);
      if (program == programs.end()) continue;
      errors[i] = CheckCase(suite.bindings.at(spec.shader), program->second, spec);
    }
  };
  {
    std::vector<std::jthread> workers;
    for (int t = 1; t < threads; ++t) workers.emplace_back(work);
    work();
  }
  for (const std::optional<std::string>& error : errors) {
    if (error) return Fail(*error);
  }
  return {};
}

}  // namespace shadecheck
