#include "harness/scene/mesh_builder.h"

#include <algorithm>
#include <cmath>

namespace shadecheck {
namespace {

// Normal of a sphere through the quad's corners' tilt: at offset (x, y) from the centre of a
// sphere of radius r, n = (x, y, sqrt(r^2 - x^2 - y^2)) / r.
glm::dvec3 CapNormal(double x, double y, double radius) {
  const double z2 = std::max(0.0, radius * radius - x * x - y * y);
  return glm::normalize(glm::dvec3(x, y, std::sqrt(z2)));
}

glm::dvec4 VertexColor(const Quad& quad, int i, int j, double u) {
  switch (quad.color_field) {
    case ColorField::kConstant:
      return quad.color_a;
    case ColorField::kGradient:
      return glm::mix(quad.color_a, quad.color_b, u);
    case ColorField::kChecker:
      return ((i + j) % 2 == 0) ? quad.color_a : quad.color_b;
  }
  return quad.color_a;
}

}  // namespace

double CapRadius(const Quad& quad) {
  return quad.amplitude > 0.0 ? glm::length(quad.size * 0.5) / quad.amplitude : 0.0;
}

double CapHeight(double x, double y, double radius) {
  return std::sqrt(std::max(0.0, radius * radius - x * x - y * y)) - radius;
}

Mesh BuildMesh(const Quad& quad) {
  const int nx = std::max(1, quad.tessellation_x);
  const int ny = std::max(1, quad.tessellation_y);
  const double radius = CapRadius(quad);
  const bool cap = quad.normal_field == NormalField::kCap && quad.amplitude > 0.0;

  Mesh mesh;
  mesh.vertices.reserve(static_cast<size_t>((nx + 1) * (ny + 1)));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double u = static_cast<double>(i) / nx;
      const double v = static_cast<double>(j) / ny;
      const double x = (u - 0.5) * quad.size.x;
      const double y = (v - 0.5) * quad.size.y;
      const glm::dvec3 normal = cap ? CapNormal(x, y, radius) : glm::dvec3(0.0, 0.0, 1.0);
      const double z = cap && quad.curved ? CapHeight(x, y, radius) : 0.0;
      // Checker colours are per cell; a vertex takes the colour of the cell to its upper right.
      const glm::dvec4 color = VertexColor(quad, std::min(i, nx - 1), std::min(j, ny - 1), u);
      mesh.vertices.push_back(
          Vertex{glm::vec4(glm::dvec4(x, y, z, 1.0)), glm::vec3(normal), glm::vec4(color)});
    }
  }
  mesh.indices.reserve(static_cast<size_t>(nx * ny * 6));
  const auto index = [nx](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                          d = index(i, j + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

}  // namespace shadecheck
