// What the lecture's two SuperBible examples share (shaders/gouraud.*, shaders/phong.*): the
// eye-space vectors of the vertex stage, the normal transform, and Phong's reflection model with
// albedos.
#pragma once

#include <glm/glm.hpp>

#include "core/mesh.h"
#include "reference/interval.h"
#include "reference/lighting.h"
#include "tests/reference/legacy/legacy_options.h"

namespace shadecheck::reference::legacy {

using reference::AsInterval;  // lighting.h's, beside the legacy structs' own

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
  return {LambertDiffuseOfUnit(n, to_light, l) * material.diffuse_albedo,
          PhongSpecularOfUnit(reflected, to_eye, v, material.specular_power) *
              material.specular_albedo};
}

/// The vertex stage's eye-space quantities, none normalised.
template <typename T>
struct EyeSpaceVertex {
  glm::vec<4, T> position;  // P = mv_matrix · position
  glm::vec<3, T> normal;    // the normal transform · normal
  glm::vec<3, T> to_light;  // L = light_pos - P.xyz
  glm::vec<3, T> to_eye;    // V = -P.xyz
};

/// The vertex stage of both examples for `vertex`, its normal transformed by `normal_transform`
/// (vertex attributes are floats, exact in T).
template <typename T>
EyeSpaceVertex<T> ToEyeSpace(const glm::mat<4, 4, T>& model_view,
                             const glm::mat<3, 3, T>& normal_transform,
                             const glm::vec<3, T>& light_position, const Vertex& vertex) {
  const glm::vec<4, T> position = MatVec(model_view, glm::vec<4, T>(vertex.position));
  return {
      .position = position,
      .normal = MatVec(normal_transform, glm::vec<3, T>(vertex.normal)),
      .to_light = light_position - glm::vec<3, T>(position),
      .to_eye = -glm::vec<3, T>(position),
  };
}

/// The albedos as interval points.
inline AlbedoMaterial<Interval> AsInterval(const AlbedoMaterial<double>& material) {
  return {
      .diffuse_albedo = AsInterval(material.diffuse_albedo),
      .specular_albedo = AsInterval(material.specular_albedo),
      .specular_power = AsInterval(material.specular_power),
  };
}

/// The uniforms gouraud and phong transform and light with, as T.
template <typename T>
struct SuperBibleUniforms {
  glm::mat<4, 4, T> model_view;
  glm::mat<4, 4, T> projection;
  glm::mat<3, 3, T> normal_transform;
  glm::vec<3, T> light_position;
  AlbedoMaterial<T> material;
};

/// The uniforms as interval points.
inline SuperBibleUniforms<Interval> AsInterval(const SuperBibleUniforms<double>& uniforms) {
  return {
      .model_view = AsInterval(uniforms.model_view),
      .projection = AsInterval(uniforms.projection),
      .normal_transform = AsInterval(uniforms.normal_transform),
      .light_position = AsInterval(uniforms.light_position),
      .material = AsInterval(uniforms.material),
  };
}

/// The eye-space vertex under `uniforms`.
template <typename T>
EyeSpaceVertex<T> ToEyeSpace(const SuperBibleUniforms<T>& uniforms, const Vertex& vertex) {
  return ToEyeSpace(uniforms.model_view, uniforms.normal_transform, uniforms.light_position,
                    vertex);
}

/// Reads diffuse_albedo, specular_albedo (vec3) and specular_power (float).
AlbedoMaterial<double> ReadAlbedoMaterial(UniformReader& in);

/// The normal transform under option normal_transform (default first): "model_view", the
/// shaders' mat3(mv_matrix) of `model_view`, or "inverse_transpose", the uniform
/// scene.normal_matrix (mat3).
glm::dmat3 ReadNormalTransform(UniformReader& in, const glm::dmat4& model_view);

}  // namespace shadecheck::reference::legacy
