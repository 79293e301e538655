// Triangles as the GPU receives them: the renderer uploads them, the reference rasterises the same.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace shadecheck {

/// Per-vertex attributes by meaning; a binding file maps shader inputs onto these names.
enum class Attribute { kPosition, kNormal, kColor };

/// One vertex, in float because that is what the vertex buffer holds.
struct Vertex {
  glm::vec4 position;  // object space, w = 1
  glm::vec3 normal;    // object space, unit length
  glm::vec4 color;     // RGBA in [0, 1]
};

/// An indexed triangle list; triangles are drawn in index order (GL_TRIANGLES).
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise from the front
};

}  // namespace shadecheck
