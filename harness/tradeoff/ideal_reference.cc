#include "harness/tradeoff/ideal_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harness/scene/mesh_builder.h"
#include "harness/scene/quantities.h"

namespace shadecheck::tradeoff {
namespace {

glm::dvec4 ShadePoint(const PointLighting& l, const glm::dvec3& position,
                      const glm::dvec3& normal) {
  glm::dvec3 to_light = l.light_position - position;
  const double distance = glm::length(to_light);
  to_light /= distance;
  const double attenuation =
      1.0 / (l.attenuation.x + l.attenuation.y * distance + l.attenuation.z * distance * distance);
  const glm::dvec3 half_vector = glm::normalize(to_light + l.eye_direction);
  const double diffuse = std::max(0.0, glm::dot(normal, to_light));
  double specular = std::max(0.0, glm::dot(normal, half_vector));
  specular = diffuse == 0.0 ? 0.0 : std::pow(specular, l.shininess) * l.strength;
  const glm::dvec3 scattered = l.ambient + l.light_color * diffuse * attenuation;
  const glm::dvec3 reflected = l.light_color * specular * attenuation;
  const glm::dvec3 rgb = glm::min(glm::dvec3(l.color) * scattered + reflected, glm::dvec3(1.0));
  return {rgb, l.color.a};
}

glm::dvec4 ShadeSuperBible(const SuperBibleLighting& l, const glm::dvec3& position,
                           const glm::dvec3& normal) {
  const glm::dvec3 to_light = glm::normalize(l.light_position - position);
  const glm::dvec3 to_eye = glm::normalize(-position);
  const glm::dvec3 reflected = glm::reflect(-to_light, normal);
  const glm::dvec3 diffuse = std::max(glm::dot(normal, to_light), 0.0) * l.diffuse_albedo;
  const glm::dvec3 specular =
      std::pow(std::max(glm::dot(reflected, to_eye), 0.0), l.specular_power) * l.specular_albedo;
  return {l.ambient + diffuse + specular, 1.0};
}

bool IsCurvedCap(const Quad& quad) {
  return quad.normal_field == NormalField::kCap && quad.curved && quad.amplitude > 0.0 &&
         quad.amplitude < 1.0;
}

// Accumulates squared and largest channel errors over covered pixels.
class ErrorAccumulator {
 public:
  void Add(const glm::dvec3& error) {
    const double worst = std::max({error.r, error.g, error.b});
    max_abs_ = std::max(max_abs_, worst);
    sum_squares_ += glm::dot(error, error);
    over_ += worst > kOneStep ? 1 : 0;
    ++pixels_;
  }
  ErrorStats Stats() const {
    ErrorStats stats;
    stats.pixels = pixels_;
    if (pixels_ == 0) return stats;
    stats.max_abs = max_abs_;
    stats.rmse = std::sqrt(sum_squares_ / (3.0 * static_cast<double>(pixels_)));
    stats.psnr =
        stats.rmse > 0.0 ? -20.0 * std::log10(stats.rmse) : std::numeric_limits<double>::infinity();
    stats.fraction_over = static_cast<double>(over_) / static_cast<double>(pixels_);
    return stats;
  }

 private:
  double max_abs_ = 0.0;
  double sum_squares_ = 0.0;
  std::int64_t over_ = 0;
  std::int64_t pixels_ = 0;
};

}  // namespace

std::string_view FormulaName(const Lighting& lighting) {
  return std::holds_alternative<PointLighting>(lighting) ? "point-light formula"
                                                         : "SuperBible formula";
}

glm::dvec4 Shade(const Lighting& lighting, const glm::dvec3& position, const glm::dvec3& normal) {
  if (const auto* point = std::get_if<PointLighting>(&lighting)) {
    return ShadePoint(*point, position, normal);
  }
  return ShadeSuperBible(std::get<SuperBibleLighting>(lighting), position, normal);
}

SurfacePoint CapSurfacePoint(const Quad& quad, const glm::dmat4& model_view, double x, double y) {
  const double radius = CapRadius(quad);
  const double z = CapHeight(x, y, radius);
  const glm::dvec3 normal = glm::dvec3(x, y, z + radius) / radius;
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(model_view)));
  return {glm::dvec3(model_view * glm::dvec4(x, y, z, 1.0)),
          glm::normalize(normal_matrix * normal)};
}

std::optional<SurfacePoint> CastPixel(const Scene& scene, int x, int y) {
  const Object& object = scene.objects.front();
  const glm::dmat4 model_view = ViewMatrix(scene.camera) * ModelMatrix(object.model);
  const glm::dmat4 clip_to_object = glm::inverse(
      ProjectionMatrix(scene.camera, static_cast<double>(scene.width) / scene.height) * model_view);
  const glm::dvec2 ndc((x + 0.5) / scene.width * 2.0 - 1.0, (y + 0.5) / scene.height * 2.0 - 1.0);
  const glm::dvec4 near = clip_to_object * glm::dvec4(ndc, -1.0, 1.0);
  const glm::dvec4 far = clip_to_object * glm::dvec4(ndc, 1.0, 1.0);
  const glm::dvec3 origin = glm::dvec3(near) / near.w;
  const glm::dvec3 direction = glm::dvec3(far) / far.w - origin;

  const Quad& quad = object.quad;
  const double radius = CapRadius(quad);
  const glm::dvec3 from_centre = origin - glm::dvec3(0.0, 0.0, -radius);
  // |origin + t·direction - centre|² = radius²: a t² + 2 b t + c = 0.
  const double a = glm::dot(direction, direction);
  const double b = glm::dot(direction, from_centre);
  const double c = glm::dot(from_centre, from_centre) - radius * radius;
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0) return std::nullopt;
  const double root = std::sqrt(discriminant);
  for (const double t : {(-b - root) / a, (-b + root) / a}) {
    if (t < 0.0 || t > 1.0) continue;  // before the near or beyond the far plane
    const glm::dvec3 hit = origin + t * direction;
    const bool on_cap = hit.z > -radius && std::abs(hit.x) <= quad.size.x * 0.5 &&
                        std::abs(hit.y) <= quad.size.y * 0.5;
    if (on_cap) return CapSurfacePoint(quad, model_view, hit.x, hit.y);
  }
  return std::nullopt;
}

Result<IdealImage> RenderIdeal(const Scene& scene, const Lighting& lighting) {
  if (scene.objects.size() != 1 || !IsCurvedCap(scene.objects.front().quad)) {
    return Fail(
        "ideal reference: the scene must hold one curved cap (normal_field cap, "
        "amplitude in (0, 1), curved)");
  }
  if (scene.width <= 0 || scene.height <= 0) return Fail("ideal reference: empty image");
  IdealImage image;
  image.width = scene.width;
  image.height = scene.height;
  const std::size_t count = static_cast<std::size_t>(scene.width) * scene.height;
  image.rgba.assign(count, scene.clear_color);
  image.covered.assign(count, 0);
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const auto point = CastPixel(scene, x, y);
      if (!point) continue;
      const std::size_t i = static_cast<std::size_t>(y) * scene.width + x;
      image.rgba[i] = Shade(lighting, point->position, point->normal);
      image.covered[i] = 1;
    }
  }
  return image;
}

ErrorStats ErrorAgainstIdeal(const IdealImage& ideal, std::span<const float> actual) {
  ErrorAccumulator errors;
  for (std::size_t i = 0; i < ideal.covered.size() && i * 4 + 3 < actual.size(); ++i) {
    if (ideal.covered[i] == 0) continue;
    const glm::dvec3 value(actual[i * 4], actual[i * 4 + 1], actual[i * 4 + 2]);
    errors.Add(glm::abs(value - glm::dvec3(ideal.rgba[i])));
  }
  return errors.Stats();
}

ErrorStats ErrorAgainstIdeal(const IdealImage& ideal, std::span<const glm::dvec4> actual) {
  ErrorAccumulator errors;
  for (std::size_t i = 0; i < ideal.covered.size() && i < actual.size(); ++i) {
    if (ideal.covered[i] == 0) continue;
    errors.Add(glm::abs(glm::dvec3(actual[i]) - glm::dvec3(ideal.rgba[i])));
  }
  return errors.Stats();
}

}  // namespace shadecheck::tradeoff
