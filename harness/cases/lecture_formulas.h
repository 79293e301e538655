// The lecture's ten formulas, as shaders/NAME.toml's [model] tables write them: the tables are
// built into the binary, so that a binding's `model = "NAME"` means the lecture's table wherever
// the binding lives (docs/models.md). The tables are the formulas' one source.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "reference/composition.h"

namespace shadecheck {

/// The lecture's formula `name` ("directional"): the [model] table of shaders/NAME.toml as
/// built in; nothing for another name.
std::optional<reference::Composition> LectureComposition(std::string_view name);

/// The names LectureComposition knows, sorted.
std::vector<std::string_view> LectureCompositionNames();

}  // namespace shadecheck
