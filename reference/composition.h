// A lighting formula as data: the parts a binding file's [model] table names (docs/models.md),
// each mapped onto the terms of reference/lighting.h. One evaluator (composed_evaluator.h) runs
// every composition, in double for the value and in intervals for the band; the lecture's shaders
// are compositions too, written as tables in shaders/*.toml.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "reference/effects.h"

namespace shadecheck::reference {

/// How a varying component is interpolated across a triangle (GLSL qualifiers).
enum class Interpolation { kSmooth, kFlat, kNoPerspective };

/// Where a step of the formula is computed: once per vertex (its result interpolated) or once
/// per fragment.
enum class EvaluatedPer : std::uint8_t { kVertex, kFragment };

/// The space the formula lights in: the eye's (model_view takes positions there, the eye is at
/// the origin) or the world's (model does, the camera sits at a uniform position).
enum class Space : std::uint8_t { kEye, kWorld };

/// A float a part reads: a uniform's name, or a constant the shader writes (`0.5 * spec`), held as
/// the float the GPU holds. Neither: the part has none.
struct FloatOperand {
  std::string uniform;
  std::optional<double> constant;

  /// Whether the part has this float.
  bool given() const { return !uniform.empty() || constant.has_value(); }

  bool operator==(const FloatOperand&) const = default;
};

/// Where the normal is normalised: after the normal transform in the vertex stage, after
/// interpolation in the fragment stage, both, or nowhere.
enum class NormalizeAt : std::uint8_t { kNone, kVertex, kFragment, kBoth };

/// The normal transform.
enum class NormalMatrix : std::uint8_t {
  kUniform,           // a mat3 uniform (NormalMatrix)
  kModelView,         // mat3 of the position transform: mat3(model_view), or mat3(model) in world space
  kInverseTranspose,  // its transpose(inverse(...)): the scene's normal matrix of that space
};

/// How the formula finds the light vector: none (an unlit formula), one direction for every
/// point, or from a light position to the surface point.
enum class LightVector : std::uint8_t { kNone, kDirectional, kPoint };

/// The surface point a point light's vector starts from.
enum class Surface : std::uint8_t {
  kEye,     // model_view * position
  kObject,  // vec3(position), object space (the lecture's point_vertex.vert)
};

/// The direction toward the eye.
enum class EyeVector : std::uint8_t {
  kNone,
  kUniform,       // a vec3 uniform, used as given (EyeDirection)
  kView,          // -P of the eye-space position (camera - P in world space), normalised where
                  // the light vector is
  kMirroredHalf,  // the light vector mirrored about a uniform half vector, 2(H·L)H - L
};

/// The diffuse factor.
enum class DiffuseForm : std::uint8_t {
  kNone,
  kLambert,    // max(0, N·L)
  kUnclamped,  // N·L
  kAbs,        // abs(N·L)
};

/// The specular factor.
enum class SpecularForm : std::uint8_t {
  kNone,
  kBlinn,  // max(0, N·H)^shininess
  kPhong,  // max(0, R·V)^shininess, R = reflect(-L, N)
};

/// What the specular strength multiplies.
enum class StrengthOn : std::uint8_t {
  kFactor,     // the factor, before the light colour: pow(...) * Strength
  kReflected,  // the reflected colour: LightColor * specular * Strength
};

/// The spot cone's edge.
enum class ConeEdge : std::uint8_t {
  kNone,
  kCutoff,      // 0 outside cos_cutoff, spot_cos^exponent inside
  kSmoothstep,  // smoothstep(cos_outer, cos_inner, spot_cos)
};

/// Where the ambient colour comes from.
enum class AmbientSource : std::uint8_t {
  kNone,
  kLight,     // a light's uniform the scene sets (switched off by a scene without ambient light)
  kMaterial,  // the shader's own constant (an initialiser): always there
  kLightColor,  // the light's colour (times the strength): there wherever the light is
};

/// What the surface colour multiplies.
enum class ColorOn : std::uint8_t {
  kScattered,  // the ambient and diffuse terms: Color * (ambient + diffuse) + specular (the lecture's)
  kSum,        // every term: (ambient + diffuse + specular) * Color (the tutorials')
};

/// The fog's coordinate.
enum class FogSpace : std::uint8_t {
  kClip,  // |gl_Position.z| and gl_Position.y
  kEye,   // length of the eye-space position, and the world height
};

/// The fog's formula.
enum class FogKind : std::uint8_t {
  kLecture,  // fog.frag's: exponential extinction and in-scattering by height
  kLinear,   // mix(fog_color, c, clamp((end - z) / (end - start), 0, 1)), rgb
  kExp,      // mix(fog_color, c, exp(-density·z)), rgb
  kExp2,     // mix(fog_color, c, exp(-(density·z)²)), rgb
};

/// The written alpha.
enum class Alpha : std::uint8_t {
  kOne,           // 1
  kColor,         // the surface colour's
  kTimesAmbient,  // the surface colour's times the ambient's (a vec4 ambient modulating all four)
};

/// The normal part: the transform and where the normal is normalised.
struct NormalPart {
  NormalMatrix transform = NormalMatrix::kUniform;
  std::string matrix;  // mat3 uniform, for NormalMatrix::kUniform
  NormalizeAt normalize = NormalizeAt::kVertex;

  bool operator==(const NormalPart&) const = default;
};

/// The light part: what the light is, where its vector starts and is taken, and the eye vector.
struct LightPart {
  LightVector kind = LightVector::kNone;
  std::string direction;  // vec3 toward the light, eye space (directional)
  std::string position;   // vec3, eye space (point)
  std::string color;      // vec3; empty: the albedos alone colour the light
  bool reversed = false;  // the light vector points away from the light
  Surface surface = Surface::kEye;
  EvaluatedPer subtract_in = EvaluatedPer::kFragment;   // where position - P is computed
  EvaluatedPer normalize_in = EvaluatedPer::kFragment;  // where it is normalised, attenuation taken
  EyeVector eye = EyeVector::kNone;
  std::string eye_direction;  // vec3, for EyeVector::kUniform
  std::string camera;         // vec3, the camera's world position: kView's origin in world space

  bool operator==(const LightPart&) const = default;
};

/// The ambient part.
struct AmbientPart {
  AmbientSource source = AmbientSource::kNone;
  std::string uniform;    // vec3 (vec4 with Alpha::kTimesAmbient); none for kLightColor
  FloatOperand strength;  // multiplies it (`0.1 * lightColor`); none: 1

  bool operator==(const AmbientPart&) const = default;
};

/// The diffuse part.
struct DiffusePart {
  DiffuseForm form = DiffuseForm::kNone;
  std::string albedo;  // vec3, multiplies the diffuse term

  bool operator==(const DiffusePart&) const = default;
};

/// The specular part.
struct SpecularPart {
  SpecularForm form = SpecularForm::kNone;
  FloatOperand shininess;
  FloatOperand strength;  // none: 1
  StrengthOn strength_on = StrengthOn::kReflected;
  std::string albedo;       // vec3, multiplies the specular term
  bool gate = false;        // no specular where the diffuse factor is 0
  std::string half_vector;  // vec3 uniform; empty: normalize(L + eye), where L is normalised

  bool operator==(const SpecularPart&) const = default;
};

/// The distance attenuation: three float uniforms, all empty when there is none.
struct AttenuationPart {
  std::string constant;
  std::string linear;
  std::string quadratic;

  bool operator==(const AttenuationPart&) const = default;
};

/// The spot cone.
struct ConePart {
  ConeEdge edge = ConeEdge::kNone;
  std::string direction;   // vec3, the axis from the light outward
  std::string cos_cutoff;  // floats: kCutoff's
  std::string exponent;
  std::string cos_outer;  // floats: kSmoothstep's
  std::string cos_inner;

  bool operator==(const ConePart&) const = default;
};

/// The fog, applied last.
struct FogPart {
  FogKind kind = FogKind::kLecture;
  std::string enable;  // int uniform; fog where it is 1 (empty: always)
  std::string color;   // vec4
  FogSpace space = FogSpace::kClip;
  std::string model;  // mat4, the world transform FogSpace::kEye takes the height from
  std::string start;  // floats: kLinear's distances
  std::string end;
  std::string density;  // float: kExp's and kExp2's

  bool operator==(const FogPart&) const = default;
};

/// One lighting formula: the [model] table's top keys and its parts (docs/models.md). Uniform
/// fields hold the shader's uniform names; an empty name is an absent part. Defaults are the
/// absent parts (an unlit, white-less shader writing alpha 1).
struct Composition {
  std::string name;  // the model's name in messages (the shader's, or a lecture model's)

  // Transforms: gl_Position = mvp * position, or projection * (model_view * position); in world
  // space projection * view * (model * position).
  Space space = Space::kEye;
  std::string mvp;         // mat4
  std::string model_view;  // mat4: the eye-space position P
  std::string projection;  // mat4
  std::string model;       // mat4, world space: the world position P
  std::string view;        // mat4, world space

  // The surface colour, the stage that lights, and the output.
  bool color_attribute = false;  // the colour attribute modulates the scattered light
  std::string color;             // vec3 uniform, instead: the surface colour
  ColorOn color_on = ColorOn::kScattered;
  Interpolation interpolation = Interpolation::kSmooth;
  EvaluatedPer lighting = EvaluatedPer::kFragment;  // kVertex: Gouraud, the lit colour interpolated
  bool saturate = false;                            // min(rgb, 1)
  Alpha alpha = Alpha::kOne;

  NormalPart normal;
  LightPart light;
  AmbientPart ambient;
  DiffusePart diffuse;
  SpecularPart specular;
  AttenuationPart attenuation;
  ConePart cone;
  std::optional<FogPart> fog;

  bool operator==(const Composition&) const = default;

  /// Whether the formula has a distance attenuation.
  bool attenuated() const { return !attenuation.constant.empty(); }

  /// Whether a light shades it: a diffuse or a specular term.
  bool lit() const { return diffuse.form != DiffuseForm::kNone || specular.form != SpecularForm::kNone; }
};

/// A part's complaint: the part's key in docs/models.md's vocabulary ("specular.strength_on"),
/// and what is wrong.
struct PartError {
  std::string part;
  std::string message;
};

/// Why `composition` is not a formula the terms express (a part missing another it needs, or
/// two that exclude each other), or nothing.
std::optional<PartError> CheckComposition(const Composition& composition);

/// The effects the formula has (its terms and its interpolation).
EffectSet ComposedEffects(const Composition& composition);

/// The effects of ComposedEffects no scene can switch off: saturation and interpolation, a spot
/// cone, a material's ambient, and a diffuse or specular term no light colour or strength scales.
EffectSet RequiredComposedEffects(const Composition& composition);

}  // namespace shadecheck::reference
