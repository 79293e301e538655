// The ideal image of a curved cap: its lighting formula evaluated, in double, at the true surface
// point and normal under every pixel centre (ray-cast), independent of any tessellation.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "harness/scene/scene.h"

namespace shadecheck::tradeoff {

/// The lecture's point-light formula (point, point_vertex, and flat's per-vertex colours):
/// color * (ambient + light * diffuse * att) + light * specular * att, Blinn-Phong half vector
/// toward a constant eye direction, specular gated by diffuse, clamped at 1.
struct PointLighting {
  glm::dvec3 ambient{0.0};
  glm::dvec3 light_color{1.0};
  glm::dvec3 light_position{0.0};  // eye space
  glm::dvec3 eye_direction{0.0, 0.0, 1.0};
  double shininess = 1.0;
  double strength = 1.0;
  glm::dvec3 attenuation{1.0, 0.0, 0.0};  // constant, linear, quadratic
  glm::dvec4 color{1.0};                  // the surface colour
};

/// The SuperBible's Phong formula (phong, gouraud): ambient + diffuse + specular with
/// R = reflect(-L, N) and V = -P, no attenuation, no clamp; alpha 1.
struct SuperBibleLighting {
  glm::dvec3 light_position{0.0};  // eye space
  glm::dvec3 diffuse_albedo{0.0};
  glm::dvec3 specular_albedo{0.0};
  double specular_power = 1.0;
  glm::dvec3 ambient{0.0};  // gouraud's; phong has none (0)
};

/// One of the lighting formulas the tradeoff's shading models approximate.
using Lighting = std::variant<PointLighting, SuperBibleLighting>;

/// The formula's name for tables and the plot: "point-light formula" or "SuperBible formula".
std::string_view FormulaName(const Lighting& lighting);

/// The formula at eye-space `position` with unit eye-space `normal`, RGBA.
glm::dvec4 Shade(const Lighting& lighting, const glm::dvec3& position, const glm::dvec3& normal);

/// A point of the analytic surface, in eye space.
struct SurfacePoint {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0};  // unit length
};

/// The analytic surface of a curved cap (Quad::curved) at object-space (x, y) inside the quad,
/// transformed to eye space by `model_view` (normals by its inverse transpose).
SurfacePoint CapSurfacePoint(const Quad& quad, const glm::dmat4& model_view, double x, double y);

/// Where the ray through the centre of pixel (x, y) (row 0 at the bottom) first meets the scene's
/// first object, a curved cap; nullopt where it misses the quad.
std::optional<SurfacePoint> CastPixel(const Scene& scene, int x, int y);

/// An ideal image; row 0 at the bottom.
struct IdealImage {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec4> rgba;       // width * height: Shade at the surface, else clear colour
  std::vector<std::uint8_t> covered;  // width * height: 1 where the surface is
};

/// The ideal image of `scene` (one object, a curved cap) under `lighting`. Fails unless the
/// scene's only object is a curved cap (NormalField::kCap, amplitude in (0, 1), curved).
Result<IdealImage> RenderIdeal(const Scene& scene, const Lighting& lighting);

/// How far an image is from the ideal, over the ideal's covered pixels and RGB channels.
struct ErrorStats {
  double max_abs = 0.0;        // largest channel error
  double rmse = 0.0;           // root mean square channel error
  double psnr = 0.0;           // 20 log10(1 / rmse), dB; +inf for rmse 0
  double fraction_over = 0.0;  // pixels with some channel off by more than kOneStep
  std::int64_t pixels = 0;     // covered pixels compared
};

/// One step of an 8-bit framebuffer: the error a viewer of an 8-bit display may notice.
inline constexpr double kOneStep = 1.0 / 255.0;

/// `actual` (width * height * 4 floats, as Renderer::Render returns) against `ideal`.
ErrorStats ErrorAgainstIdeal(const IdealImage& ideal, std::span<const float> actual);

/// `actual` (width * height colours, as the reference computes them) against `ideal`.
ErrorStats ErrorAgainstIdeal(const IdealImage& ideal, std::span<const glm::dvec4> actual);

}  // namespace shadecheck::tradeoff
