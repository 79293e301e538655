// A lighting formula as data: the parts a binding file's [model] table names (docs/models.md),
// each mapped onto the terms of reference/lighting.h. One evaluator (composed_model.cc) runs
// every composition, in double for the value and in intervals for the band; the lecture's ten
// shaders are compositions too (LectureComposition).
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

/// A shader stage.
enum class Stage : std::uint8_t { kVertex, kFragment };

/// Where the normal is normalised: after the normal transform in the vertex stage, after
/// interpolation in the fragment stage, both, or nowhere.
enum class NormalizeAt : std::uint8_t { kNone, kVertex, kFragment, kBoth };

/// The normal transform.
enum class NormalMatrix : std::uint8_t {
  kUniform,           // a mat3 uniform (NormalMatrix)
  kModelView,         // mat3(model_view) of the model-view uniform
  kInverseTranspose,  // transpose(inverse(mat3(model_view))): the scene's normal matrix
};

/// The light.
enum class LightKind : std::uint8_t { kNone, kDirectional, kPoint };

/// The surface point a point light's vector starts from.
enum class Surface : std::uint8_t {
  kEye,     // model_view * position
  kObject,  // vec3(position), object space (the lecture's point_vertex.vert)
};

/// The direction toward the eye.
enum class EyeVector : std::uint8_t {
  kNone,
  kUniform,       // a vec3 uniform, used as given (EyeDirection)
  kView,          // -P of the eye-space position, normalised where the light vector is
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

/// One lighting formula. Uniform fields hold the shader's uniform names; an empty name is an
/// absent part. Defaults are the absent parts (an unlit, white-less shader writing alpha 1).
struct Composition {
  std::string name;  // the model's name in messages (the shader's, or a lecture model's)

  // Transforms: gl_Position = mvp * position, or projection * (model_view * position).
  std::string mvp;         // mat4
  std::string model_view;  // mat4: the eye-space position P
  std::string projection;  // mat4

  // The surface colour, the stage that lights, and the output.
  bool color_attribute = false;  // the colour attribute modulates the scattered light
  Interpolation interpolation = Interpolation::kSmooth;
  Stage lighting = Stage::kFragment;  // kVertex: Gouraud, the lit colour is interpolated
  bool saturate = false;              // min(rgb, 1)
  Alpha alpha = Alpha::kOne;

  // The normal.
  NormalMatrix normal_transform = NormalMatrix::kUniform;
  std::string normal_matrix;  // mat3, for NormalMatrix::kUniform
  NormalizeAt normalize_normal = NormalizeAt::kVertex;

  // The light.
  LightKind light = LightKind::kNone;
  std::string light_direction;  // vec3 toward the light, eye space (directional)
  std::string light_position;   // vec3, eye space (point)
  std::string light_color;      // vec3; empty: the albedos alone colour the light
  bool light_reversed = false;  // the light vector points away from the light
  Surface surface = Surface::kEye;
  Stage subtract_in = Stage::kFragment;   // where light_position - P is computed
  Stage normalize_in = Stage::kFragment;  // where it is normalised (and the attenuation taken)
  EyeVector eye = EyeVector::kNone;
  std::string eye_direction;  // vec3, for EyeVector::kUniform
  std::string half_vector;    // vec3 uniform; empty: normalize(L + eye), where L is normalised

  // The terms.
  AmbientSource ambient_source = AmbientSource::kNone;
  std::string ambient;  // vec3 (vec4 with Alpha::kTimesAmbient)
  DiffuseForm diffuse = DiffuseForm::kNone;
  std::string diffuse_albedo;  // vec3, multiplies the diffuse term
  SpecularForm specular = SpecularForm::kNone;
  std::string shininess;  // float
  std::string strength;   // float; empty: none
  StrengthOn strength_on = StrengthOn::kReflected;
  std::string specular_albedo;       // vec3, multiplies the specular term
  bool gate_specular = false;        // no specular where the diffuse factor is 0
  std::string constant_attenuation;  // floats; all three empty: no distance attenuation
  std::string linear_attenuation;
  std::string quadratic_attenuation;
  ConeEdge cone = ConeEdge::kNone;
  std::string cone_direction;  // vec3, the axis from the light outward
  std::string cos_cutoff;      // floats: kCutoff's
  std::string spot_exponent;
  std::string cos_outer;  // floats: kSmoothstep's
  std::string cos_inner;

  // Fog, applied last.
  bool fog = false;
  std::string fog_enable;  // int uniform; fog where it is 1 (empty: always)
  std::string fog_color;   // vec4
  FogSpace fog_space = FogSpace::kClip;
  std::string fog_model;  // mat4, the world transform FogSpace::kEye takes the height from
  FogKind fog_kind = FogKind::kLecture;
  std::string fog_start;  // floats: kLinear's distances
  std::string fog_end;
  std::string fog_density;  // float: kExp's and kExp2's

  bool operator==(const Composition&) const = default;

  /// Whether the formula has a distance attenuation.
  bool attenuated() const { return !constant_attenuation.empty(); }

  /// Whether a light shades it: a diffuse or a specular term.
  bool lit() const { return diffuse != DiffuseForm::kNone || specular != SpecularForm::kNone; }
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

/// The lecture's ten shaders' formulas by name ("directional"), as shaders/NAME.toml's [model]
/// tables write them; nothing for another name.
std::optional<Composition> LectureComposition(std::string_view name);

/// The names LectureComposition knows, sorted.
std::vector<std::string_view> LectureCompositionNames();

}  // namespace shadecheck::reference
