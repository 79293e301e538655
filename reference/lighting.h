// Lighting terms, each written once over the scalar type T so that the same formula evaluates in
// double now and in an interval type later. Only +, -, *, / and unqualified sqrt, pow, min, max
// are used on T (std:: for double, found by argument-dependent lookup for another type); glm's
// own dot/normalize are avoided because they accept IEEE types only.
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

/// min(x, 1) per component: the shaders' "saturate at white"; there is no lower clamp.
template <glm::length_t L, typename T>
glm::vec<L, T> Saturate(const glm::vec<L, T>& x) {
  using std::min;
  glm::vec<L, T> out = x;
  for (glm::length_t i = 0; i < L; ++i) out[i] = min(x[i], T(1));
  return out;
}

}  // namespace shadecheck::reference
