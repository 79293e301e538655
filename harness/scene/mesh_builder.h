// Tessellates a scene object's quad into the triangles both the GPU and the reference draw.
#pragma once

#include "harness/core/mesh.h"
#include "harness/scene/scene.h"

namespace shadecheck {

/// (tessellation_x + 1) * (tessellation_y + 1) vertices on a grid, two triangles per cell,
/// counter-clockwise seen from +z. Normals and colours follow the quad's fields.
Mesh BuildMesh(const Quad& quad);

}  // namespace shadecheck
