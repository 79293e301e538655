// The effects a reference can simulate. A case's scene decides which effects are simulated
// (harness/runner/effects.h derives the set); a model evaluates the terms of those effects only,
// not "multiplied by zero": not at all (the composed evaluator tells each term it evaluates to its
// observer, reference/composed_evaluator.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadecheck::reference {

/// One effect of a lighting formula or of the render set-up.
enum class Effect : std::uint8_t {
  kAmbient,      // the scene's ambient light
  kDiffuse,      // Lambert's max(0, N.L) from a light
  kSpecular,     // a specular highlight (half vector or reflection, as the shader writes it)
  kAttenuation,  // distance attenuation of a point or spot light
  kSpotCone,     // a spot light's cone and fall-off
  kFog,          // fog
  kSaturation,   // the shader's min(colour, 1)
  kDepthTest,    // a depth buffer and GL_DEPTH_TEST
  kFlat,         // flat-interpolated varyings
  kSmooth,       // smooth (perspective-correct) varyings
};

/// Number of Effect values.
inline constexpr int kEffectCount = 10;

/// The effect's name in reports and messages ("spot_cone").
std::string_view EffectName(Effect effect);

/// The effect named `name`, if any.
std::optional<Effect> EffectNamed(std::string_view name);

/// A set of effects.
class EffectSet {
 public:
  constexpr EffectSet() = default;
  constexpr EffectSet(std::initializer_list<Effect> effects) {
    for (const Effect effect : effects) bits_ |= Bit(effect);
  }
  /// Every effect.
  static constexpr EffectSet All() { return EffectSet((1u << kEffectCount) - 1); }

  constexpr bool Has(Effect effect) const { return (bits_ & Bit(effect)) != 0; }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr EffectSet& Add(Effect effect) {
    bits_ |= Bit(effect);
    return *this;
  }
  constexpr EffectSet operator|(EffectSet other) const { return EffectSet(bits_ | other.bits_); }
  constexpr EffectSet operator&(EffectSet other) const { return EffectSet(bits_ & other.bits_); }
  /// The effects of this set that `other` lacks.
  constexpr EffectSet operator-(EffectSet other) const { return EffectSet(bits_ & ~other.bits_); }
  constexpr bool operator==(const EffectSet&) const = default;

  /// The names of the effects, in Effect order.
  std::vector<std::string_view> Names() const;
  /// The names joined by ", " ("none" when empty).
  std::string Describe() const;

 private:
  explicit constexpr EffectSet(std::uint32_t bits) : bits_(bits) {}
  static constexpr std::uint32_t Bit(Effect effect) {
    return 1u << static_cast<std::uint32_t>(effect);
  }
  std::uint32_t bits_ = 0;
};

}  // namespace shadecheck::reference
