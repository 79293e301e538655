// Tessellates a scene object's quad into the triangles both the GPU and the reference draw.
#pragma once

#include "core/mesh.h"
#include "harness/scene/scene.h"

namespace shadecheck {

/// (tessellation_x + 1) * (tessellation_y + 1) vertices on a grid, two triangles per cell,
/// counter-clockwise seen from +z. Normals and colours follow the quad's fields.
Mesh BuildMesh(const Quad& quad);

/// Radius of the sphere whose normals kCap gives: half the quad's diagonal over its amplitude.
double CapRadius(const Quad& quad);

/// z of a curved cap at (x, y): on the sphere of CapRadius centred at (0, 0, -radius), so the
/// quad's centre stays at the origin and the corners bend back to z < 0.
double CapHeight(double x, double y, double radius);

}  // namespace shadecheck
