// The named quantities a scene defines for one of its objects; binding files map uniforms onto them.
#pragma once

#include <string_view>
#include <vector>

#include "core/result.h"
#include "core/value.h"
#include "harness/scene/scene.h"

namespace shadecheck {

/// A quantity a binding file may name, with its type and meaning (for docs and validation).
struct QuantityInfo {
  std::string_view name;  // "normal_matrix"
  ValueType type;
  std::string_view meaning;
};

/// Every quantity name, sorted; the catalogue docs/cases.md documents.
const std::vector<QuantityInfo>& QuantityCatalogue();

/// The catalogue entry for `name`, or nullptr.
const QuantityInfo* FindQuantity(std::string_view name);

/// Matrices of the camera and `object`, light and material quantities, all in double.
/// Light quantities are present only when the scene has a light.
ValueMap ComputeQuantities(const Scene& scene, const Object& object);

/// The view matrix (world to eye) of `camera`.
glm::dmat4 ViewMatrix(const Camera& camera);
/// The projection matrix of `camera` for an image of `aspect` = width / height.
glm::dmat4 ProjectionMatrix(const Camera& camera, double aspect);
/// The model matrix of `transform`.
glm::dmat4 ModelMatrix(const Transform& transform);

}  // namespace shadecheck
