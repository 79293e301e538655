// Internal to reference/composed_model.cc and its tests: the evaluator of a composition
// (reference/composition.h), one vertex and one fragment stage templated over double, Interval and
// Lanes, whose parts switch the terms of reference/lighting.h in the shaders' order of operations,
// and the uniforms and varyings it reads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <glm/glm.hpp>

#include "core/result.h"
#include "core/value.h"
#include "reference/composition.h"
#include "reference/effects.h"
#include "reference/interval.h"
#include "reference/lanes.h"
#include "reference/lighting.h"
#include "reference/model.h"

namespace shadecheck::reference::composed {

using enum Effect;

/// An Evaluator's observer that ignores every term: the evaluator as the models run it.
struct NoTermObserver {
  void Note(Effect /*effect*/) const {}
};

/// A composition's uniforms as T (absent parts read as zero).
template <typename T>
struct ComposedUniforms {
  glm::mat<4, 4, T> model_view{};
  glm::mat<4, 4, T> fog_model{};
  glm::mat<3, 3, T> normal_matrix{};
  glm::vec<3, T> light_direction{};
  glm::vec<3, T> light_position{};
  glm::vec<3, T> light_color{};
  glm::vec<3, T> eye_direction{};
  glm::vec<3, T> half_vector{};
  glm::vec<4, T> ambient{};  // a vec3 ambient in x, y, z
  T ambient_strength{};
  glm::vec<3, T> camera{};         // world space's eye position
  glm::vec<3, T> surface_color{};  // the surface colour uniform
  glm::vec<3, T> diffuse_albedo{};
  glm::vec<3, T> specular_albedo{};
  T shininess{};
  T strength{};
  T constant_attenuation{};
  T linear_attenuation{};
  T quadratic_attenuation{};
  glm::vec<3, T> cone_direction{};
  T cos_cutoff{};
  T spot_exponent{};
  T cos_outer{};
  T cos_inner{};
  int fog_enable = 1;  // an int uniform, compared exactly
  glm::vec<4, T> fog_color{};
  T fog_start{};
  T fog_end{};
  T fog_density{};
  glm::mat<4, 4, T> clip{};  // gl_Position's transform (the fog's clip coordinate)
};

/// The uniforms in another scalar type, each converted by `convert` (a double, a glm vector or a
/// matrix in; the same shape in T out).
template <typename T, typename Convert>
ComposedUniforms<T> Converted(const ComposedUniforms<double>& u, Convert convert) {
  return {
      .model_view = convert(u.model_view),
      .fog_model = convert(u.fog_model),
      .normal_matrix = convert(u.normal_matrix),
      .light_direction = convert(u.light_direction),
      .light_position = convert(u.light_position),
      .light_color = convert(u.light_color),
      .eye_direction = convert(u.eye_direction),
      .half_vector = convert(u.half_vector),
      .ambient = convert(u.ambient),
      .ambient_strength = convert(u.ambient_strength),
      .camera = convert(u.camera),
      .surface_color = convert(u.surface_color),
      .diffuse_albedo = convert(u.diffuse_albedo),
      .specular_albedo = convert(u.specular_albedo),
      .shininess = convert(u.shininess),
      .strength = convert(u.strength),
      .constant_attenuation = convert(u.constant_attenuation),
      .linear_attenuation = convert(u.linear_attenuation),
      .quadratic_attenuation = convert(u.quadratic_attenuation),
      .cone_direction = convert(u.cone_direction),
      .cos_cutoff = convert(u.cos_cutoff),
      .spot_exponent = convert(u.spot_exponent),
      .cos_outer = convert(u.cos_outer),
      .cos_inner = convert(u.cos_inner),
      .fog_enable = u.fog_enable,
      .fog_color = convert(u.fog_color),
      .fog_start = convert(u.fog_start),
      .fog_end = convert(u.fog_end),
      .fog_density = convert(u.fog_density),
      .clip = convert(u.clip),
  };
}

/// The uniforms as interval points.
inline ComposedUniforms<Interval> AsInterval(const ComposedUniforms<double>& u) {
  return Converted<Interval>(u, [](const auto& x) { return reference::AsInterval(x); });
}

/// A uniform's value (a double, a vector or a matrix) in every lane.
template <typename V>
auto InEveryLane(const V& value) {
  if constexpr (std::is_same_v<V, double>) {
    return Lanes(value);
  } else {
    return EachComponent<Lanes>(value, [](double x) { return Lanes(x); });
  }
}

/// The uniforms in every lane.
inline ComposedUniforms<Lanes> AsLanes(const ComposedUniforms<double>& u) {
  return Converted<Lanes>(u, [](const auto& x) { return InEveryLane(x); });
}

/// Whether a part reads model_view (the eye-space position, or mat3 of it for the normal).
inline bool ReadsModelView(const Composition& c) {
  const bool lit = c.lit();
  return c.mvp.empty() || c.space == Space::kWorld || (c.fog && c.fog->space == FogSpace::kEye) ||
         (lit && ((c.light.kind == LightVector::kPoint && c.light.surface == Surface::kEye) ||
                  c.light.eye == EyeVector::kView || c.normal.transform != NormalMatrix::kUniform));
}

/// Where each varying sits (-1: absent), in the order the former per-shader models wrote them.
struct VaryingLayout {
  int color = -1;         // 4: the colour attribute
  int lit = -1;           // 3: the lit colour of vertex-stage lighting
  int normal = -1;        // 3: the transformed normal
  int position = -1;      // 4: the eye-space position, for vectors taken per fragment
  int direction = -1;     // 3: the unit light vector of a vertex stage that normalises it
  int half_vector = -1;   // 3: its half vector
  int attenuation = -1;   // 1: its attenuation
  int to_light = -1;      // 3: light_position - P, normalised per fragment
  int to_eye = -1;        // 3: -P, normalised per fragment
  int fog_position = -1;  // 4: the fog's coordinate
  int count = 0;

  explicit VaryingLayout(const Composition& c) {
    const bool lit_term = c.lit();
    const bool point = c.light.kind == LightVector::kPoint;
    const bool per_fragment = c.lighting == EvaluatedPer::kFragment && lit_term;
    const bool view = c.light.eye == EyeVector::kView;
    if (c.color_attribute) color = Take(4);
    if (c.lighting == EvaluatedPer::kVertex &&
        (lit_term || c.ambient.source != AmbientSource::kNone)) {
      lit = Take(3);
    }
    if (per_fragment) normal = Take(3);
    if (per_fragment && c.light.subtract_in == EvaluatedPer::kFragment && (point || view))
      position = Take(4);
    if (per_fragment && point && c.light.normalize_in == EvaluatedPer::kVertex) {
      direction = Take(3);
      half_vector = Take(3);
      attenuation = Take(1);
    }
    if (per_fragment && c.light.subtract_in == EvaluatedPer::kVertex &&
        c.light.normalize_in == EvaluatedPer::kFragment) {
      if (point) to_light = Take(3);
      if (view) to_eye = Take(3);
    }
    if (c.fog) fog_position = Take(4);
  }

 private:
  int Take(int n) {
    const int at = count;
    count += n;
    return at;
  }
};

/// The three components at `varyings[offset]`.
template <typename T>
glm::vec<3, T> Vec3At(const T* varyings, int offset) {
  return {varyings[offset], varyings[offset + 1], varyings[offset + 2]};
}

/// The four components at `varyings[offset]`.
template <typename T>
glm::vec<4, T> Vec4At(const T* varyings, int offset) {
  return {varyings[offset], varyings[offset + 1], varyings[offset + 2], varyings[offset + 3]};
}

/// Writes `v` to `varyings[offset]`.
template <glm::length_t L, typename T>
void Put(T* varyings, int offset, const glm::vec<L, T>& v) {
  for (glm::length_t i = 0; i < L; ++i) varyings[offset + i] = v[i];
}

/// The light and eye as the lighting stage sees them.
template <typename T>
struct Vectors {
  glm::vec<3, T> direction{};    // toward the light
  glm::vec<3, T> half_vector{};  // unit
  T attenuation = T(1);
  glm::vec<3, T> to_eye{};  // toward the eye, unit (Phong's R·V)
  // With normalized_here, direction = Normalize(to_light), half_vector = Normalize(half_source)
  // and to_eye = Normalize(eye_source), computed in this stage (DotWithUnit may use the
  // correlation); without, the sources are unused.
  bool normalized_here = false;
  glm::vec<3, T> to_light{};
  glm::vec<3, T> half_source{};
  glm::vec<3, T> eye_source{};
};

/// Evaluates one composition; T is double, Interval or Lanes (the double value of kLanes pixels).
/// Each term it evaluates (an effect's) is told to `Observer` (Note(effect), once per evaluation
/// of that term; NoTermObserver ignores it).
template <typename T, typename Observer = NoTermObserver>
class Evaluator {
 public:
  Evaluator(const Composition& c, const ComposedUniforms<T>& u, const VaryingLayout& layout,
            EffectSet effects, Observer observer = {})
      : observer_(observer),
        c_(c),
        u_(u),
        layout_(layout),
        effects_(effects),
        passes_color_(c.ambient.source == AmbientSource::kNone && !c.lit()),
        needs_eye_position_(ReadsModelView(c)),
        has_light_color_(!c.light.color.empty()),
        has_diffuse_albedo_(!c.diffuse.albedo.empty()),
        has_specular_albedo_(!c.specular.albedo.empty()),
        has_strength_(c.specular.strength.given()),
        has_ambient_strength_(c.ambient.strength.given()),
        world_(c.space == Space::kWorld),
        has_half_vector_(!c.specular.half_vector.empty()),
        // Multiplied in where it was computed, where it arrives as a varying, and under a cone.
        attenuated_((c.attenuated() && (effects.Has(kAttenuation) || layout.attenuation >= 0)) ||
                    c.cone.edge != ConeEdge::kNone) {}

  /// The vertex stage: writes the varyings, returns the eye-space position (meaningful when
  /// model_view is given).
  glm::vec<4, T> Vertex(const shadecheck::Vertex& in, T* out) const {
    const glm::vec<4, T> position(in.position);
    glm::vec<4, T> eye_position(T(0));
    if (needs_eye_position_) eye_position = MatVec(u_.model_view, position);
    if (layout_.color >= 0) {
      for (int i = 0; i < 4; ++i) out[layout_.color + i] = T(in.color[i]);
    }
    const bool lit_term = c_.lit();
    glm::vec<3, T> normal(T(0));
    if (lit_term) {
      const glm::vec<3, T> transformed = MatVec(u_.normal_matrix, glm::vec<3, T>(in.normal));
      normal =
          c_.normal.normalize == NormalizeAt::kVertex || c_.normal.normalize == NormalizeAt::kBoth
              ? Normalize(transformed)
              : transformed;
    }
    if (layout_.normal >= 0) Put(out, layout_.normal, normal);
    if (layout_.position >= 0) Put(out, layout_.position, eye_position);
    const glm::vec<3, T> surface =
        c_.light.surface == Surface::kEye ? glm::vec<3, T>(eye_position) : glm::vec<3, T>(position);
    if (layout_.direction >= 0) {
      const Vectors<T> v = NormalizedVectors(ToLight(surface), glm::vec<3, T>(T(0)));
      Put(out, layout_.direction, v.direction);
      Put(out, layout_.half_vector, v.half_vector);
      out[layout_.attenuation] = v.attenuation;
    }
    if (layout_.to_light >= 0) Put(out, layout_.to_light, ToLight(surface));
    if (layout_.to_eye >= 0) Put(out, layout_.to_eye, ToEye(glm::vec<3, T>(eye_position)));
    if (layout_.lit >= 0) {
      glm::vec<4, T> color(T(1));
      if (layout_.color >= 0) {
        color = glm::vec<4, T>(T(in.color[0]), T(in.color[1]), T(in.color[2]), T(in.color[3]));
      }
      Vectors<T> v;
      if (c_.light.kind == LightVector::kPoint) {
        v = NormalizedVectors(ToLight(surface), ToEye(glm::vec<3, T>(eye_position)));
      } else if (c_.light.kind == LightVector::kDirectional) {
        v = DirectionalVectors(ToEye(glm::vec<3, T>(eye_position)));
      }
      Put(out, layout_.lit, Shade(color, normal, v, nullptr, nullptr));
    }
    if (layout_.fog_position >= 0) {
      const glm::vec<4, T> fog_position =
          c_.fog->space == FogSpace::kEye
              ? glm::vec<4, T>(glm::vec<3, T>(eye_position), MatVec(u_.fog_model, position).y)
              : ClipPosition(in);
      Put(out, layout_.fog_position, fog_position);
    }
    return eye_position;
  }

  /// The fragment stage on interpolated varyings.
  /// The fragment stage on interpolated varyings; `regions` (null: none) gathers the Region bits
  /// of the double evaluation.
  glm::vec<4, T> Fragment(const T* in, SelectLog* log, std::uint8_t* regions = nullptr) const {
    glm::vec<4, T> color(T(1));
    if (layout_.color >= 0) color = Vec4At(in, layout_.color);
    glm::vec<4, T> out;
    if (c_.alpha == Alpha::kTimesAmbient) {
      observer_.Note(kAmbient);
      out = Saturated(Modulate(color, u_.ambient), regions);
    } else {
      glm::vec<3, T> rgb(T(0));
      if (passes_color_) {
        rgb = c_.color.empty() ? glm::vec<3, T>(color) : u_.surface_color;
      } else if (layout_.lit >= 0) {
        rgb = Vec3At(in, layout_.lit);
      } else if (c_.lighting == EvaluatedPer::kFragment) {
        glm::vec<3, T> normal(T(0));
        if (c_.lit()) {
          normal = Vec3At(in, layout_.normal);
          if (c_.normal.normalize == NormalizeAt::kFragment ||
              c_.normal.normalize == NormalizeAt::kBoth) {
            normal = Normalize(normal);
          }
        }
        const Vectors<T> v = c_.lit() ? FragmentVectors(in) : Vectors<T>{};
        rgb = Shade(color, normal, v, log, regions);
      }
      out = glm::vec<4, T>(rgb, c_.alpha == Alpha::kColor ? color.w : T(1));
    }
    if (c_.fog) out = Fogged(out, Vec4At(in, layout_.fog_position));
    return out;
  }

 private:
  /// gl_Position in T (the fog's clip coordinate).
  glm::vec<4, T> ClipPosition(const shadecheck::Vertex& in) const {
    return MatVec(u_.clip, glm::vec<4, T>(in.position));
  }

  /// The vector from `position` toward the eye: -P in eye space, camera - P in world space.
  glm::vec<3, T> ToEye(const glm::vec<3, T>& position) const {
    return world_ ? u_.camera - position : -position;
  }

  /// light_position - surface, or its reverse.
  glm::vec<3, T> ToLight(const glm::vec<3, T>& surface) const {
    return c_.light.reversed ? surface - u_.light_position : u_.light_position - surface;
  }

  /// The eye vector before normalisation: the uniform, or `view` (-P).
  glm::vec<3, T> EyeSource(const glm::vec<3, T>& view) const {
    return c_.light.eye == EyeVector::kView ? view : u_.eye_direction;
  }

  /// A point light's vectors normalised in this stage from `to_light` (and `view`, -P): the
  /// distance's attenuation, the half vector normalize(L + E), the unit view vector. Without
  /// the diffuse effect nothing is computed, without the specular no half vector, without the
  /// attenuation none.
  Vectors<T> NormalizedVectors(const glm::vec<3, T>& to_light, const glm::vec<3, T>& view) const {
    Vectors<T> v;
    if (!effects_.Has(kDiffuse)) return v;
    const T distance = Length(to_light);
    v.direction = DivideByOwnLength(to_light, distance);
    v.normalized_here = true;
    v.to_light = to_light;
    if (c_.attenuated() && effects_.Has(kAttenuation)) {
      observer_.Note(kAttenuation);
      v.attenuation = DistanceAttenuation(u_.constant_attenuation, u_.linear_attenuation,
                                          u_.quadratic_attenuation, distance);
    }
    EyeAndHalf(v, view);
    return v;
  }

  /// A directional light's vectors: the uniform direction (reversed or not) and the eye and
  /// half vectors from `view`.
  Vectors<T> DirectionalVectors(const glm::vec<3, T>& view) const {
    Vectors<T> v;
    v.direction = c_.light.reversed ? -u_.light_direction : u_.light_direction;
    EyeAndHalf(v, view);
    return v;
  }

  /// Sets v's eye vector (Phong) and half vector (Blinn) after its light direction.
  void EyeAndHalf(Vectors<T>& v, const glm::vec<3, T>& view) const {
    if (!effects_.Has(kSpecular) || c_.specular.form == SpecularForm::kNone) return;
    glm::vec<3, T> to_eye(T(0));
    if (c_.light.eye == EyeVector::kView) {
      v.eye_source = view;
      to_eye = Normalize(view);
    } else if (c_.light.eye == EyeVector::kUniform) {
      to_eye = u_.eye_direction;
    }
    if (has_half_vector_) {
      v.half_vector = u_.half_vector;
    } else if (c_.specular.form == SpecularForm::kBlinn) {
      v.half_source = v.direction + to_eye;
      v.half_vector = Normalize(v.half_source);
    }
    if (c_.specular.form == SpecularForm::kPhong) {
      if (c_.light.eye == EyeVector::kMirroredHalf ||
          (c_.light.eye == EyeVector::kNone && has_half_vector_)) {
        // The eye direction the half vector implies: L mirrored about H.
        to_eye = v.half_vector * (T(2) * Dot(v.half_vector, v.direction)) - v.direction;
      }
      v.to_eye = to_eye;
    }
  }

  /// The lighting stage's vectors in the fragment stage.
  Vectors<T> FragmentVectors(const T* in) const {
    if (c_.light.kind == LightVector::kDirectional) {
      return DirectionalVectors(layout_.position >= 0
                                    ? ToEye(glm::vec<3, T>(Vec4At(in, layout_.position)))
                                : layout_.to_eye >= 0 ? Vec3At(in, layout_.to_eye)
                                                      : glm::vec<3, T>(T(0)));
    }
    if (layout_.direction >= 0) {  // normalised per vertex, interpolated
      Vectors<T> v;
      v.direction = Vec3At(in, layout_.direction);
      v.half_vector = Vec3At(in, layout_.half_vector);
      v.attenuation = in[layout_.attenuation];
      return v;
    }
    if (layout_.to_light >= 0) {  // subtracted per vertex, normalised here
      return NormalizedVectors(Vec3At(in, layout_.to_light), layout_.to_eye >= 0
                                                                 ? Vec3At(in, layout_.to_eye)
                                                                 : glm::vec<3, T>(T(0)));
    }
    const glm::vec<4, T> position = Vec4At(in, layout_.position);
    const glm::vec<3, T> surface(position);
    return NormalizedVectors(ToLight(surface), ToEye(surface));
  }

  /// The diffuse factor.
  T Diffuse(const glm::vec<3, T>& normal, const Vectors<T>& v) const {
    using std::abs;
    switch (c_.diffuse.form) {
      case DiffuseForm::kLambert:
        return v.normalized_here ? LambertDiffuseOfUnit(normal, v.to_light, v.direction)
                                 : LambertDiffuse(normal, v.direction);
      case DiffuseForm::kUnclamped:
        return v.normalized_here ? DotWithUnit(normal, v.to_light, v.direction)
                                 : Dot(normal, v.direction);
      case DiffuseForm::kAbs:
        return abs(v.normalized_here ? DotWithUnit(normal, v.to_light, v.direction)
                                     : Dot(normal, v.direction));
      case DiffuseForm::kNone:
        break;
    }
    return T(0);
  }

  /// The specular factor, before strength and gate.
  T Specular(const glm::vec<3, T>& normal, const Vectors<T>& v) const {
    if (c_.specular.form == SpecularForm::kPhong) {
      const glm::vec<3, T> reflected = Reflect(-v.direction, normal);
      return v.normalized_here && c_.light.eye == EyeVector::kView
                 ? PhongSpecularOfUnit(reflected, v.eye_source, v.to_eye, u_.shininess)
                 : PhongSpecular(reflected, v.to_eye, u_.shininess);
    }
    return v.normalized_here && !has_half_vector_
               ? BlinnPhongSpecularOfUnit(normal, v.half_source, v.half_vector, u_.shininess)
               : BlinnPhongSpecular(normal, v.half_vector, u_.shininess);
  }

  /// The spot cone's factor on the attenuation.
  T Cone(const Vectors<T>& v, SelectLog* log) const {
    const glm::vec<3, T> axis = -u_.cone_direction;
    const T spot_cos =
        v.normalized_here ? DotWithUnit(axis, v.to_light, v.direction) : Dot(axis, v.direction);
    if (c_.cone.edge == ConeEdge::kSmoothstep) {
      return v.attenuation * Smoothstep(u_.cos_outer, u_.cos_inner, spot_cos);
    }
    return SpotAttenuation(v.attenuation, spot_cos, u_.cos_cutoff, u_.spot_exponent, log);
  }

  /// The lit colour: [colour ×] (ambient + diffuse) + specular, saturated as the parts say.
  glm::vec<3, T> Shade(const glm::vec<4, T>& color, const glm::vec<3, T>& normal,
                       const Vectors<T>& v, SelectLog* log, std::uint8_t* regions) const {
    T attenuation = v.attenuation;
    if (c_.cone.edge != ConeEdge::kNone && effects_.Has(kSpotCone) && effects_.Has(kDiffuse)) {
      observer_.Note(kSpotCone);
      attenuation = Cone(v, log);
    }
    glm::vec<3, T> scattered(T(0));
    bool started = false;
    if (c_.ambient.source != AmbientSource::kNone && effects_.Has(kAmbient)) {
      const glm::vec<3, T> source = c_.ambient.source == AmbientSource::kLightColor
                                        ? u_.light_color
                                        : glm::vec<3, T>(u_.ambient);
      observer_.Note(kAmbient);
      AddTerm(scattered, started, has_ambient_strength_ ? u_.ambient_strength * source : source);
    }
    T diffuse = T(0);
    if (c_.diffuse.form != DiffuseForm::kNone && effects_.Has(kDiffuse)) {
      observer_.Note(kDiffuse);
      diffuse = Diffuse(normal, v);
      if constexpr (std::is_same_v<T, double>) {
        if (diffuse <= 0.0) MarkRegion(regions, kFacingAway);
        if (c_.cone.edge != ConeEdge::kNone && attenuation == 0.0)
          MarkRegion(regions, kOutsideCone);
      }
      glm::vec<3, T> lit =
          has_light_color_ ? u_.light_color * diffuse : diffuse * u_.diffuse_albedo;
      if (has_light_color_ && has_diffuse_albedo_) lit = lit * u_.diffuse_albedo;
      AddTerm(scattered, started, attenuated_ ? lit * attenuation : lit);
    }
    glm::vec<3, T> rgb = scattered;
    const bool colored = c_.color_attribute || !c_.color.empty();
    const glm::vec<3, T> surface = c_.color.empty() ? glm::vec<3, T>(color) : u_.surface_color;
    if (colored && c_.color_on == ColorOn::kScattered) {
      rgb = Modulate(surface, scattered);
      started = true;
    }
    if (c_.specular.form != SpecularForm::kNone && effects_.Has(kSpecular)) {
      observer_.Note(kSpecular);
      T factor = Specular(normal, v);
      if (has_strength_ && c_.specular.strength_on == StrengthOn::kFactor)
        factor = factor * u_.strength;
      if (c_.specular.gate) factor = GateSpecular(diffuse, factor, log);
      if constexpr (std::is_same_v<T, double>) {
        if (factor >= kHighlightFactor) MarkRegion(regions, kInHighlight);
      }
      glm::vec<3, T> reflected =
          has_light_color_ ? u_.light_color * factor : factor * u_.specular_albedo;
      if (has_light_color_ && has_specular_albedo_) reflected = reflected * u_.specular_albedo;
      if (has_strength_ && c_.specular.strength_on == StrengthOn::kReflected) {
        reflected = reflected * u_.strength;
      }
      AddTerm(rgb, started, attenuated_ ? reflected * attenuation : reflected);
    }
    if (colored && c_.color_on == ColorOn::kSum) rgb = Modulate(rgb, surface);
    if (!c_.saturate || !effects_.Has(kSaturation)) return rgb;
    MarkSaturated(rgb, regions);
    observer_.Note(kSaturation);
    return Saturate(rgb);
  }

  /// Marks kSaturated where min(…, 1.0) clamps a channel of `x` (in double).
  template <glm::length_t L>
  static void MarkSaturated(const glm::vec<L, T>& x, std::uint8_t* regions) {
    if constexpr (std::is_same_v<T, double>) {
      if (regions == nullptr) return;  // not gathering: nothing to look at per pixel
      for (glm::length_t i = 0; i < L; ++i) {
        if (x[i] > 1.0) MarkRegion(regions, kSaturated);
      }
    }
  }

  /// Saturate over all four channels, as the saturation effect says.
  glm::vec<4, T> Saturated(const glm::vec<4, T>& rgba, std::uint8_t* regions) const {
    if (!c_.saturate || !effects_.Has(kSaturation)) return rgba;
    MarkSaturated(rgba, regions);
    observer_.Note(kSaturation);
    return Saturate(rgba);
  }

  /// fog.frag's blend where the enable uniform is 1 (and the fog simulated); `fog_position` as
  /// the vertex stage wrote it.
  glm::vec<4, T> Fogged(const glm::vec<4, T>& color, const glm::vec<4, T>& fog_position) const {
    using std::abs;
    if (!effects_.Has(kFog) || u_.fog_enable != 1) return color;
    observer_.Note(kFog);
    const bool eye = c_.fog->space == FogSpace::kEye;
    const T distance = eye ? Length(glm::vec<3, T>(fog_position)) : abs(fog_position.z);
    switch (c_.fog->kind) {
      case FogKind::kLinear:
        return ClassicFog(color, u_.fog_color, LinearFogFactor(u_.fog_start, u_.fog_end, distance));
      case FogKind::kExp:
        return ClassicFog(color, u_.fog_color, ExpFogFactor(u_.fog_density, distance));
      case FogKind::kExp2:
        return ClassicFog(color, u_.fog_color, Exp2FogFactor(u_.fog_density, distance));
      case FogKind::kLecture:
        break;
    }
    const T height = eye ? fog_position.w : fog_position.y;
    return Fog(color, u_.fog_color, distance, height);
  }

  [[no_unique_address]] Observer observer_;
  const Composition& c_;
  const ComposedUniforms<T>& u_;
  const VaryingLayout& layout_;
  EffectSet effects_;
  bool passes_color_;        // no term at all: the colour attribute is the output
  bool needs_eye_position_;  // some part reads model_view * position
  // Which of the parts' uniforms are given (the strings not looked at per pixel).
  bool has_light_color_;
  bool has_diffuse_albedo_;
  bool has_specular_albedo_;
  bool has_strength_;
  bool has_ambient_strength_;
  bool world_;  // lit in world space: the eye vector starts at the camera uniform
  bool has_half_vector_;
  bool attenuated_;  // the terms are multiplied by the attenuation
};

/// What a composed model reads before it evaluates: the composition checked, its transforms and
/// its uniforms.
struct ComposedInputs {
  Composition composition;
  glm::dmat4 mvp{1.0};         // gl_Position's transform when the composition names one
  glm::dmat4 projection{1.0};  // else: the eye (or world) position to clip space
  ComposedUniforms<double> uniforms;
};

/// The inputs of `composition` from `uniforms`. Fails naming the uniform a part needs, or the part
/// the composition cannot express.
Result<ComposedInputs> ReadComposedInputs(const Composition& composition, const ValueMap& uniforms);

}  // namespace shadecheck::reference::composed
