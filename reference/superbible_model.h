// What the lecture's two SuperBible examples share (shaders/gouraud.*, shaders/phong.*): the
// eye-space vectors of the vertex stage, the normal transform, and Phong's reflection model with
// albedos.
#pragma once

#include <glm/glm.hpp>

#include "harness/core/mesh.h"
#include "reference/lighting.h"
#include "reference/uniform_reader.h"

namespace shadecheck::reference {

/// The examples' material, uniforms the shaders initialise.
template <typename T>
struct AlbedoMaterial {
  glm::vec<3, T> diffuse_albedo;
  glm::vec<3, T> specular_albedo;
  T specular_power;
};

/// The diffuse and specular colours of Phong's reflection model.
template <typename T>
struct PhongTerms {
  glm::vec<3, T> diffuse;
  glm::vec<3, T> specular;
};

/// The examples' lighting, in their order of operations: N, L and V normalised, R = reflect(-L,
/// N), diffuse max(N·L, 0)·diffuse_albedo, specular max(R·V, 0)^specular_power·specular_albedo.
template <typename T>
PhongTerms<T> PhongReflection(const AlbedoMaterial<T>& material, const glm::vec<3, T>& normal,
                              const glm::vec<3, T>& to_light, const glm::vec<3, T>& to_eye) {
  const glm::vec<3, T> n = Normalize(normal);
  const glm::vec<3, T> l = Normalize(to_light);
  const glm::vec<3, T> v = Normalize(to_eye);
  const glm::vec<3, T> reflected = Reflect(-l, n);
  return {LambertDiffuse(n, l) * material.diffuse_albedo,
          PhongSpecular(reflected, v, material.specular_power) * material.specular_albedo};
}

/// The vertex stage's eye-space quantities, none normalised.
struct EyeSpaceVertex {
  glm::dvec4 position;  // P = mv_matrix · position
  glm::dvec3 normal;    // the normal transform · normal
  glm::dvec3 to_light;  // L = light_pos - P.xyz
  glm::dvec3 to_eye;    // V = -P.xyz
};

/// The vertex stage of both examples for `vertex`, its normal transformed by `normal_transform`.
EyeSpaceVertex ToEyeSpace(const glm::dmat4& model_view, const glm::dmat3& normal_transform,
                          const glm::dvec3& light_position, const Vertex& vertex);

/// Reads diffuse_albedo, specular_albedo (vec3) and specular_power (float).
AlbedoMaterial<double> ReadAlbedoMaterial(UniformReader& in);

/// The normal transform under option normal_transform (default first): "model_view", the
/// shaders' mat3(mv_matrix) of `model_view`, or "inverse_transpose", the uniform
/// scene.normal_matrix (mat3).
glm::dmat3 ReadNormalTransform(UniformReader& in, const glm::dmat4& model_view);

}  // namespace shadecheck::reference
