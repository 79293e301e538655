// Lighting terms, each written once over the scalar type T so that the same formula evaluates in
// double now and in an interval type later. Only +, -, *, / (and unary -), the comparisons < and ==
// of the shaders' branches, and unqualified sqrt, pow, exp, min, max, abs are used on T (std:: for
// double, found by argument-dependent lookup for another type); glm's own dot/normalize are avoided
// because they accept IEEE types only.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace shadecheck::reference {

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

/// max(0, a·b): the cosine between two unit directions, clamped at the horizon.
template <typename T>
T ClampedCosine(const glm::vec<3, T>& a, const glm::vec<3, T>& b) {
  using std::max;
  return max(T(0), Dot(a, b));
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

/// Blinn-Phong's specular factor max(0, N·H)^shininess. pow(0, s) is 0 for s > 0; pow(0, 0) is
/// undefined in GLSL (llvmpipe gives 0) and std::pow gives 1.
template <typename T>
T BlinnPhongSpecular(const glm::vec<3, T>& normal, const glm::vec<3, T>& half_vector,
                     const T& shininess) {
  using std::pow;
  return pow(ClampedCosine(normal, half_vector), shininess);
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
/// not 0); the value is the same, only the selected one counts.
template <typename T>
T GateSpecular(const T& diffuse, const T& specular) {
  if (diffuse == T(0)) return T(0);
  return specular;
}

/// Distance attenuation 1 / (constant + linear·d + quadratic·d·d), `distance` d to the light.
template <typename T>
T DistanceAttenuation(const T& constant, const T& linear, const T& quadratic, const T& distance) {
  return T(1) / (constant + linear * distance + quadratic * distance * distance);
}

/// The spot cone: 0 outside (spot_cos < cos_cutoff), else attenuation · spot_cos^exponent;
/// `spot_cos` is the cosine between the cone's axis and the direction from the light.
template <typename T>
T SpotAttenuation(const T& attenuation, const T& spot_cos, const T& cos_cutoff, const T& exponent) {
  using std::pow;
  if (spot_cos < cos_cutoff) return T(0);
  return attenuation * pow(spot_cos, exponent);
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

/// min(x, 1) per component: the shaders' "saturate at white"; there is no lower clamp.
template <glm::length_t L, typename T>
glm::vec<L, T> Saturate(const glm::vec<L, T>& x) {
  using std::min;
  glm::vec<L, T> out = x;
  for (glm::length_t i = 0; i < L; ++i) out[i] = min(x[i], T(1));
  return out;
}

}  // namespace shadecheck::reference
