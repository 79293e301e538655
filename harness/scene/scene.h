// A scene in physical terms, as a case file describes it; plain data, no behaviour.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace shadecheck {

/// How the camera projects.
enum class Projection { kOrthographic, kPerspective };

/// A look-at camera.
struct Camera {
  Projection projection = Projection::kOrthographic;
  glm::dvec3 eye{0.0, 0.0, 3.0};     // world space
  glm::dvec3 target{0.0, 0.0, 0.0};  // world space
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_degrees = 45.0;  // perspective only, full vertical angle
  double half_height = 1.2;     // orthographic only, world units from centre to top edge
  double near = 0.1;
  double far = 100.0;
};

/// Model transform applied as translate * rotate (Z after Y after X) * scale.
struct Transform {
  glm::dvec3 translate{0.0};
  glm::dvec3 rotate_degrees{0.0};  // about X, then Y, then Z
  glm::dvec3 scale{1.0};
};

/// Normal field over the quad.
enum class NormalField {
  kFlat,  // (0, 0, 1) everywhere
  kCap,   // normals of a spherical cap; `amplitude` is the sine of the tilt at the corners
};

/// Per-vertex colour over the quad.
enum class ColorField {
  kConstant,  // color_a everywhere
  kGradient,  // color_a at the left edge to color_b at the right edge, linear in x
  kChecker,   // alternating color_a / color_b per tessellation cell
};

/// A planar quad in the object's z = 0 plane, centred at the origin, facing +z.
struct Quad {
  glm::dvec2 size{2.0, 2.0};  // object-space width and height
  int tessellation_x = 1;     // cells along x (>= 1)
  int tessellation_y = 1;     // cells along y (>= 1)
  NormalField normal_field = NormalField::kFlat;
  double amplitude = 0.0;  // kCap only, in [0, 1)
  bool curved = false;     // kCap only: vertices on the cap's sphere (CapHeight), not at z = 0
  ColorField color_field = ColorField::kConstant;
  glm::dvec4 color_a{1.0};
  glm::dvec4 color_b{1.0};
};

/// One drawn object: a quad under its own model transform.
struct Object {
  Transform model;
  Quad quad;
};

/// What kind of light.
enum class LightKind { kDirectional, kPoint, kSpot };

/// The space a light's position and directions are given in ("Light Position and Transforms").
enum class LightSpace {
  kObject,  // the first object's model space: the light moves with the object
  kWorld,   // the scene: fixed while the camera moves
  kEye,     // the camera's: moves with the camera
};

/// A light source; the ambient term is the scene's, not a light's.
struct Light {
  LightKind kind = LightKind::kDirectional;
  LightSpace space = LightSpace::kWorld;
  glm::dvec3 direction{0.0, 0.0, 1.0};  // directional: from the surface towards the light
  glm::dvec3 position{0.0, 0.0, 5.0};   // point and spot
  glm::dvec3 color{1.0};
  glm::dvec3 attenuation{1.0, 0.0, 0.0};  // constant, linear, quadratic coefficients
  glm::dvec3 cone_direction{0.0, 0.0, -1.0};  // spot: the cone's axis, from the light outwards
  double cutoff_degrees = 30.0;  // spot: half-angle of the cone
  double exponent = 1.0;         // spot: fall-off exponent inside the cone
};

/// Which vertex of a triangle gives a flat varying its value (glProvokingVertex).
enum class ProvokingVertex { kLast, kFirst };

/// Surface material.
struct Material {
  double shininess = 32.0;  // specular exponent
  double strength = 1.0;    // specular multiplier
};

/// Everything a case renders.
struct Scene {
  int width = 64;   // pixels
  int height = 64;  // pixels
  glm::dvec4 clear_color{0.0, 0.0, 0.0, 0.0};
  Camera camera;
  std::vector<Object> objects;
  std::vector<Light> lights;
  glm::dvec4 ambient{0.2, 0.2, 0.2, 1.0};  // ambient light, RGBA
  Material material;
  bool default_light = false;  // lights holds the default light: the case file has no [[light]]
  bool fog = false;          // the fog shader's fog (its enable_fog uniform)
  bool depth_test = false;   // GL_DEPTH_TEST with GL_LESS and a 24-bit depth buffer
  double clear_depth = 1.0;  // glClearDepth, in [0, 1]
  ProvokingVertex provoking_vertex = ProvokingVertex::kLast;  // GL's default is the last
};

}  // namespace shadecheck
