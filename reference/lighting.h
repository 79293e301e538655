// Lighting terms, each written once over the scalar type T so that the same formula evaluates in
// double for the value and in Interval (reference/interval.h) for the band GLSL allows. Only +, -,
// *, / (and unary -), Less and Equal with Select for the shaders' branches, and unqualified sqrt,
// pow, exp, min, max, abs are used on T (std:: for double, found by argument-dependent lookup for
// another type); glm's own dot/normalize are avoided because they accept IEEE types only. For an
// Interval, interval.h's Dot, Normalize, Length and Smoothstep (non-templates) are chosen over the
// templates below, as better matches.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <glm/glm.hpp>

#include "reference/effects.h"
#include "reference/interval.h"

namespace shadecheck::reference {

// ---- Branches -----------------------------------------------------------------------------------
// The shaders' `if`s on a computed value are written Select(Less(a, b), x, y) so that the same
// template takes both branches of an undecided interval comparison; in double they are the plain
// comparison and choice (both branches are evaluated, only the chosen one counts).

/// a < b in double.
inline bool Less(double a, double b) { return a < b; }

/// a == b in double (-0 equals 0).
inline bool Equal(double a, double b) { return a == b; }

/// `if_true` where `condition`, else `if_false`, in double.
inline double Select(bool condition, double if_true, double if_false) {
  return condition ? if_true : if_false;
}

/// Select for a scalar whose comparisons decide (double, or another type whose Select takes a
/// bool): nothing to force or count, so `log` is not used. The interval overload takes it.
template <typename T>
T Select(bool condition, const T& if_true, const T& if_false, SelectLog* /*log*/) {
  return Select(condition, if_true, if_false);
}

// ---- Uniforms and attributes as intervals -------------------------------------------------------
// The GPU receives uniforms and vertex attributes as floats, exactly: each becomes an
// Interval::Exact point (a double that is not a float is enclosed by the floats either side).

/// `v` in the scalar type T, `convert` (double to T) applied to each component.
template <typename T, glm::length_t L, typename U, typename Convert>
glm::vec<L, T> EachComponent(const glm::vec<L, U>& v, Convert convert) {
  glm::vec<L, T> out;
  for (glm::length_t i = 0; i < L; ++i) out[i] = convert(static_cast<double>(v[i]));
  return out;
}

/// `m` in the scalar type T, `convert` applied to each element.
template <typename T, glm::length_t C, glm::length_t R, typename Convert>
glm::mat<C, R, T> EachComponent(const glm::mat<C, R, double>& m, Convert convert) {
  glm::mat<C, R, T> out;
  for (glm::length_t i = 0; i < C; ++i) out[i] = EachComponent<T>(m[i], convert);
  return out;
}

/// `value` as an interval point.
inline Interval AsInterval(double value) { return Interval::Exact(value); }

/// `v` per component as interval points.
template <glm::length_t L, typename U>
glm::vec<L, Interval> AsInterval(const glm::vec<L, U>& v) {
  return EachComponent<Interval>(v, [](double x) { return Interval::Exact(x); });
}

/// `m` per element as interval points.
template <glm::length_t C, glm::length_t R>
glm::mat<C, R, Interval> AsInterval(const glm::mat<C, R, double>& m) {
  return EachComponent<Interval>(m, [](double x) { return Interval::Exact(x); });
}

// ---- Matrix times vector ------------------------------------------------------------------------

/// p + q + r + s in every order GLSL may sum them: the union over the 15 summation trees (12 chains
/// ((a + b) + c) + d, 3 pairs (a + b) + (c + d)).
inline Interval SumInAnyOrder(const Interval& p, const Interval& q, const Interval& r,
                              const Interval& s) {
  const Interval t[4] = {p, q, r, s};
  // The pairs {i, j} and their complements {k, l}.
  constexpr int kPairs[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  Interval out = (t[0] + t[1]) + (t[2] + t[3]);
  for (const auto& pair : kPairs) {
    const Interval first = t[pair[0]] + t[pair[1]];
    out = Hull(out, (first + t[pair[2]]) + t[pair[3]]);
    out = Hull(out, (first + t[pair[3]]) + t[pair[2]]);
    if (pair[0] == 0) out = Hull(out, first + (t[pair[2]] + t[pair[3]]));
  }
  return out;
}

/// GLSL mat * vec for a square matrix (column-major, m[column][row]): in double glm's product
/// (its order of operations, unchanged); for an interval each component is the row's dot product
/// with `v` summed in every order, as GLSL does not fix the order.
template <glm::length_t N, typename T>
glm::vec<N, T> MatVec(const glm::mat<N, N, T>& m, const glm::vec<N, T>& v) {
  if constexpr (std::is_floating_point_v<T>) {
    return m * v;
  } else {
    static_assert(N == 3 || N == 4, "GLSL mat3 * vec3 or mat4 * vec4");
    glm::vec<N, T> out;
    for (glm::length_t row = 0; row < N; ++row) {
      if constexpr (N == 3) {
        out[row] = SumInAnyOrder(m[0][row] * v[0], m[1][row] * v[1], m[2][row] * v[2]);
      } else {
        out[row] =
            SumInAnyOrder(m[0][row] * v[0], m[1][row] * v[1], m[2][row] * v[2], m[3][row] * v[3]);
      }
    }
    return out;
  }
}

// ---- Lighting terms -----------------------------------------------------------------------------

/// GLSL dot: the sum of products, in x, y, z order.
template <typename T>
T Dot(const glm::vec<3, T>& a, const glm::vec<3, T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

/// GLSL normalize, v / sqrt(dot(v, v)); undefined for v = 0.
template <typename T>
glm::vec<3, T> Normalize(const glm::vec<3, T>& v) {
  using std::sqrt;
  const T length = sqrt(Dot(v, v));
  return glm::vec<3, T>(v.x / length, v.y / length, v.z / length);
}

/// v / length where `length` is Length(v) of the same v, as the point shaders write
/// `lightDirection / lightDistance`; for an interval, Normalize's correlated form.
template <typename T>
glm::vec<3, T> DivideByOwnLength(const glm::vec<3, T>& v, const T& length) {
  return v / length;
}

/// GLSL length of a vec3, sqrt(dot(v, v)).
template <typename T>
T Length(const glm::vec<3, T>& v) {
  using std::sqrt;
  return sqrt(Dot(v, v));
}

/// GLSL reflect(I, N) = I - 2·dot(N, I)·N: `incident` mirrored about the plane of unit `normal`.
template <typename T>
glm::vec<3, T> Reflect(const glm::vec<3, T>& incident, const glm::vec<3, T>& normal) {
  const T twice_cosine = T(2) * Dot(normal, incident);
  return glm::vec<3, T>(incident.x - twice_cosine * normal.x, incident.y - twice_cosine * normal.y,
                        incident.z - twice_cosine * normal.z);
}

/// dot(a, unit) where `unit` = Normalize(source) (or DivideByOwnLength) of the same `source`:
/// in double the plain dot; for an interval, interval.h's DotWithUnit sees the correlation.
template <typename T>
T DotWithUnit(const glm::vec<3, T>& a, const glm::vec<3, T>& /*source*/,
              const glm::vec<3, T>& unit) {
  return Dot(a, unit);
}

/// max(0, a·b): the cosine between two unit directions, clamped at the horizon.
template <typename T>
T ClampedCosine(const glm::vec<3, T>& a, const glm::vec<3, T>& b) {
  using std::max;
  return max(T(0), Dot(a, b));
}

/// PhongSpecular with `to_eye` = Normalize(source) of the same `source` (DotWithUnit).
template <typename T>
T PhongSpecularOfUnit(const glm::vec<3, T>& reflected, const glm::vec<3, T>& source,
                      const glm::vec<3, T>& to_eye, const T& shininess) {
  using std::max;
  using std::pow;
  return pow(max(T(0), DotWithUnit(reflected, source, to_eye)), shininess);
}

/// Surface colour modulated by light, per component (`Color * Ambient` in the ambient shader).
template <glm::length_t L, typename T>
glm::vec<L, T> Modulate(const glm::vec<L, T>& color, const glm::vec<L, T>& light) {
  glm::vec<L, T> out = color;
  for (glm::length_t i = 0; i < L; ++i) out[i] = color[i] * light[i];
  return out;
}

/// Lambert's diffuse factor max(0, N·L); `to_light` points from the surface toward the light.
template <typename T>
T LambertDiffuse(const glm::vec<3, T>& normal, const glm::vec<3, T>& to_light) {
  return ClampedCosine(normal, to_light);
}

/// LambertDiffuse with `to_light` = Normalize(source) of the same `source` (DotWithUnit).
template <typename T>
T LambertDiffuseOfUnit(const glm::vec<3, T>& normal, const glm::vec<3, T>& source,
                       const glm::vec<3, T>& to_light) {
  using std::max;
  return max(T(0), DotWithUnit(normal, source, to_light));
}

/// Blinn-Phong's specular factor max(0, N·H)^shininess. pow(0, s) is 0 for s > 0; pow(0, 0) is
/// undefined in GLSL (llvmpipe gives 0) and std::pow gives 1.
template <typename T>
T BlinnPhongSpecular(const glm::vec<3, T>& normal, const glm::vec<3, T>& half_vector,
                     const T& shininess) {
  using std::pow;
  return pow(ClampedCosine(normal, half_vector), shininess);
}

/// BlinnPhongSpecular with `half_vector` = Normalize(source) of the same `source`.
template <typename T>
T BlinnPhongSpecularOfUnit(const glm::vec<3, T>& normal, const glm::vec<3, T>& source,
                           const glm::vec<3, T>& half_vector, const T& shininess) {
  using std::max;
  using std::pow;
  return pow(max(T(0), DotWithUnit(normal, source, half_vector)), shininess);
}

/// Phong's specular factor max(R·V, 0)^shininess, R the light direction reflected about the
/// normal and V the unit direction toward the eye; pow(0, 0) as for BlinnPhongSpecular.
template <typename T>
T PhongSpecular(const glm::vec<3, T>& reflected, const glm::vec<3, T>& to_eye, const T& shininess) {
  using std::pow;
  return pow(ClampedCosine(reflected, to_eye), shininess);
}

/// The point shaders' "no specular where there is no diffuse": 0 where diffuse == 0, else
/// `specular`. The caller computes `specular` whatever the diffuse (the shader only where it is
/// not 0); only the selected one counts: an interval decided equal to 0 gives exactly 0, the
/// specular's band (an undefined pow(0, 0) included) does not enter it. `log`: the evaluation's
/// (SelectLog), if its undecided selects are to be counted and forced.
template <typename T>
T GateSpecular(const T& diffuse, const T& specular, SelectLog* log = nullptr) {
  return Select(Equal(diffuse, T(0)), T(0), specular, log);
}

/// Distance attenuation 1 / (constant + linear·d + quadratic·d·d), `distance` d to the light.
template <typename T>
T DistanceAttenuation(const T& constant, const T& linear, const T& quadratic, const T& distance) {
  return T(1) / (constant + linear * distance + quadratic * distance * distance);
}

/// The spot cone: 0 outside (spot_cos < cos_cutoff), else attenuation · spot_cos^exponent;
/// `spot_cos` is the cosine between the cone's axis and the direction from the light. The pow
/// is computed either way; only the selected branch counts (outside, decided, gives exactly 0).
/// The lit branch runs only where spot_cos >= cos_cutoff, so its pow sees max(spot_cos, cutoff):
/// the same value in double, and for an interval the part of spot_cos the branch can see (an
/// undecided edge must not make the pixel undefined through a pow of values that branch never
/// gets). `log` as for GateSpecular.
template <typename T>
T SpotAttenuation(const T& attenuation, const T& spot_cos, const T& cos_cutoff, const T& exponent,
                  SelectLog* log = nullptr) {
  using std::max;
  using std::pow;
  return Select(Less(spot_cos, cos_cutoff), T(0),
                attenuation * pow(max(spot_cos, cos_cutoff), exponent), log);
}

/// GLSL smoothstep: t = clamp((x - edge0) / (edge1 - edge0), 0, 1), then t·t·(3 - 2·t);
/// undefined for edge0 >= edge1.
template <typename T>
T Smoothstep(const T& edge0, const T& edge1, const T& x) {
  using std::max;
  using std::min;
  const T t = min(max((x - edge0) / (edge1 - edge0), T(0)), T(1));
  return t * t * (T(3) - T(2) * t);
}

/// fog.frag's fog(c), all four channels: c·exp(-z·de) + fog_color·(1 - exp(-z·di)) with
/// densities de = 25·smoothstep(0, 6, 1 - y) and di = 45·smoothstep(0, 4, 2 - y), `distance` z
/// and `height` y (the shader's |ptloc.z| and ptloc.y).
template <typename T>
glm::vec<4, T> Fog(const glm::vec<4, T>& color, const glm::vec<4, T>& fog_color, const T& distance,
                   const T& height) {
  using std::exp;
  const T extinction_density = T(25) * Smoothstep(T(0), T(6), T(1) - height);
  const T inscattering_density = T(45) * Smoothstep(T(0), T(4), T(2) - height);
  const T extinction = exp(-distance * extinction_density);
  const T inscattering = exp(-distance * inscattering_density);
  glm::vec<4, T> out = color;
  for (glm::length_t i = 0; i < 4; ++i) {
    out[i] = color[i] * extinction + fog_color[i] * (T(1) - inscattering);
  }
  return out;
}

/// The classic fog factors (the fraction of the surface's colour kept, 1 at the eye): linear
/// clamp((end - z) / (end - start), 0, 1), undefined for end == start; exponential exp(-d·z);
/// squared exponential exp(-(d·z)²).
template <typename T>
T LinearFogFactor(const T& start, const T& end, const T& distance) {
  using std::max;
  using std::min;
  return min(max((end - distance) / (end - start), T(0)), T(1));
}

template <typename T>
T ExpFogFactor(const T& density, const T& distance) {
  using std::exp;
  return exp(-(density * distance));
}

template <typename T>
T Exp2FogFactor(const T& density, const T& distance) {
  using std::exp;
  const T scaled = density * distance;
  return exp(-(scaled * scaled));
}

/// mix(fog_color, color, factor) on r, g, b (GLSL's x·(1 - a) + y·a); alpha passes through.
template <typename T>
glm::vec<4, T> ClassicFog(const glm::vec<4, T>& color, const glm::vec<4, T>& fog_color,
                          const T& factor) {
  glm::vec<4, T> out = color;
  for (glm::length_t i = 0; i < 3; ++i) {
    out[i] = fog_color[i] * (T(1) - factor) + color[i] * factor;
  }
  return out;
}

/// Adds `term` to `sum` as the shader does (`sum + term`), or starts the sum with it when
/// `*started` is false: an absent effect's term is never evaluated, and under its set-up the
/// GPU's is exactly 0, which leaves its sum unchanged.
template <typename V>
void AddTerm(V& sum, bool& started, const V& term) {
  sum = started ? sum + term : term;
  started = true;
}

/// min(x, 1) per component: the shaders' "saturate at white"; there is no lower clamp.
template <glm::length_t L, typename T>
glm::vec<L, T> Saturate(const glm::vec<L, T>& x) {
  using std::min;
  glm::vec<L, T> out = x;
  for (glm::length_t i = 0; i < L; ++i) out[i] = min(x[i], T(1));
  return out;
}

}  // namespace shadecheck::reference
