#include "reference/effects.h"

#include <array>

namespace shadecheck::reference {
namespace {

constexpr std::array<std::string_view, kEffectCount> kNames = {
    "ambient", "diffuse",    "specular",   "attenuation", "spot_cone",
    "fog",     "saturation", "depth_test", "flat",        "smooth",
};

}  // namespace

std::string_view EffectName(Effect effect) { return kNames[static_cast<std::size_t>(effect)]; }

std::optional<Effect> EffectNamed(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Effect>(i);
  }
  return std::nullopt;
}

std::vector<std::string_view> EffectSet::Names() const {
  std::vector<std::string_view> names;
  for (int i = 0; i < kEffectCount; ++i) {
    if (Has(static_cast<Effect>(i))) names.push_back(kNames[static_cast<std::size_t>(i)]);
  }
  return names;
}

std::string EffectSet::Describe() const {
  std::string out;
  for (const std::string_view name : Names()) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out.empty() ? "none" : out;
}

}  // namespace shadecheck::reference
