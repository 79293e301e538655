// MakeModel and ModelNames: the models by name.
#include <algorithm>
#include <array>
#include <string>

#include "reference/ambient_model.h"
#include "reference/directional_model.h"
#include "reference/flat_model.h"
#include "reference/fog_model.h"
#include "reference/gouraud_model.h"
#include "reference/model.h"
#include "reference/phong_model.h"
#include "reference/point_model.h"
#include "reference/point_vertex_model.h"
#include "reference/smooth_model.h"
#include "reference/spot_model.h"

namespace shadecheck::reference {
namespace {

/// One model MakeModel can build.
struct ModelEntry {
  std::string_view name;
  Result<std::unique_ptr<ShaderModel>> (*make)(const ValueMap& uniforms,
                                               const ModelOptions& options);
};

/// Every model, sorted by name.
constexpr std::array kModels = {
    ModelEntry{kAmbientModelName, &MakeAmbientModel},
    ModelEntry{kDirectionalModelName, &MakeDirectionalModel},
    ModelEntry{kFlatModelName, &MakeFlatModel},
    ModelEntry{kFogModelName, &MakeFogModel},
    ModelEntry{kGouraudModelName, &MakeGouraudModel},
    ModelEntry{kPhongModelName, &MakePhongModel},
    ModelEntry{kPointModelName, &MakePointModel},
    ModelEntry{kPointVertexModelName, &MakePointVertexModel},
    ModelEntry{kSmoothModelName, &MakeSmoothModel},
    ModelEntry{kSpotModelName, &MakeSpotModel},
};

}  // namespace

Result<std::unique_ptr<ShaderModel>> MakeModel(std::string_view name, const ValueMap& uniforms,
                                               const ModelOptions& options) {
  for (const ModelEntry& entry : kModels) {
    if (entry.name == name) return entry.make(uniforms, options);
  }
  std::string known;
  for (const std::string_view model : ModelNames()) {
    if (!known.empty()) known += ", ";
    known += model;
  }
  return Fail("unknown reference model '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string_view> ModelNames() {
  std::vector<std::string_view> names;
  for (const ModelEntry& entry : kModels) names.push_back(entry.name);
  std::ranges::sort(names);
  return names;
}

}  // namespace shadecheck::reference
