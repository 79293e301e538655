#include "harness/scene/quantities.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace shadecheck {
namespace {

// The eye-space direction towards an infinitely distant viewer, as the lecture's shaders assume.
constexpr glm::dvec3 kEyeDirection{0.0, 0.0, 1.0};

}  // namespace

const std::vector<QuantityInfo>& QuantityCatalogue() {
  static const std::vector<QuantityInfo> catalogue = [] {
    std::vector<QuantityInfo> q = {
        {"mvp", ValueType::kMat4, "projection * view * model"},
        {"model", ValueType::kMat4, "the object's model matrix (object to world)"},
        {"view", ValueType::kMat4, "the camera's view matrix (world to eye)"},
        {"projection", ValueType::kMat4, "the camera's projection matrix (eye to clip)"},
        {"model_view", ValueType::kMat4, "view * model (object to eye)"},
        {"view_projection", ValueType::kMat4, "projection * view (world to clip)"},
        {"normal_matrix", ValueType::kMat3,
         "inverse-transpose of the upper 3x3 of view * model (object normals to eye space)"},
        {"normal_matrix_world", ValueType::kMat3,
         "inverse-transpose of the upper 3x3 of model (object normals to world space)"},
        {"camera.position", ValueType::kVec3, "the camera's position in world space (its eye)"},
        {"ambient", ValueType::kVec4, "the scene's ambient light, RGBA"},
        {"ambient.rgb", ValueType::kVec3, "the scene's ambient light, RGB"},
        {"eye_direction", ValueType::kVec3,
         "eye-space direction towards a distant viewer, (0, 0, 1)"},
        {"fog.enabled", ValueType::kInt, "1 where the scene declares fog = true, else 0"},
        {"light.color", ValueType::kVec3, "the first light's colour (black without a light)"},
        {"light.direction_eye", ValueType::kVec3,
         "unit eye-space direction from the surface towards the first light"},
        {"light.half_vector_eye", ValueType::kVec3,
         "normalize(light.direction_eye + eye_direction)"},
        {"light.direction_world", ValueType::kVec3,
         "unit world-space direction from the surface towards the first light"},
        {"light.position_eye", ValueType::kVec3, "the first light's position in eye space"},
        {"light.position_world", ValueType::kVec3, "the first light's position in world space"},
        {"light.position_object", ValueType::kVec3,
         "the first light's position in the object's model space"},
        {"light.constant_attenuation", ValueType::kFloat, "the first light's constant coefficient"},
        {"light.linear_attenuation", ValueType::kFloat, "the first light's linear coefficient"},
        {"light.quadratic_attenuation", ValueType::kFloat,
         "the first light's quadratic coefficient"},
        {"light.cone_direction_eye", ValueType::kVec3,
         "unit eye-space axis of the first light's spot cone, from the light outwards"},
        {"light.spot_cos_cutoff", ValueType::kFloat, "cosine of the spot cone's half-angle"},
        {"light.spot_exponent", ValueType::kFloat, "the spot's fall-off exponent"},
        {"material.shininess", ValueType::kFloat, "the specular exponent"},
        {"material.strength", ValueType::kFloat, "the specular multiplier"},
    };
    std::sort(q.begin(), q.end(),
              [](const QuantityInfo& a, const QuantityInfo& b) { return a.name < b.name; });
    return q;
  }();
  return catalogue;
}

const QuantityInfo* FindQuantity(std::string_view name) {
  for (const QuantityInfo& info : QuantityCatalogue()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

glm::dmat4 ViewMatrix(const Camera& camera) {
  return glm::lookAt(camera.eye, camera.target, camera.up);
}

glm::dmat4 ProjectionMatrix(const Camera& camera, double aspect) {
  if (camera.projection == Projection::kPerspective) {
    return glm::perspective(glm::radians(camera.fov_y_degrees), aspect, camera.near, camera.far);
  }
  const double h = camera.half_height;
  return glm::ortho(-h * aspect, h * aspect, -h, h, camera.near, camera.far);
}

glm::dmat4 ModelMatrix(const Transform& transform) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), transform.translate);
  m = glm::rotate(m, glm::radians(transform.rotate_degrees.z), glm::dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(transform.rotate_degrees.y), glm::dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(transform.rotate_degrees.x), glm::dvec3(1, 0, 0));
  return glm::scale(m, transform.scale);
}

ValueMap ComputeQuantities(const Scene& scene, const Object& object) {
  const double aspect = static_cast<double>(scene.width) / static_cast<double>(scene.height);
  const glm::dmat4 model = ModelMatrix(object.model);
  const glm::dmat4 view = ViewMatrix(scene.camera);
  const glm::dmat4 projection = ProjectionMatrix(scene.camera, aspect);
  const glm::dmat4 model_view = view * model;

  ValueMap q;
  q["model"] = Value::Mat4(model);
  q["view"] = Value::Mat4(view);
  q["projection"] = Value::Mat4(projection);
  q["model_view"] = Value::Mat4(model_view);
  q["view_projection"] = Value::Mat4(projection * view);
  q["mvp"] = Value::Mat4(projection * model_view);
  q["normal_matrix"] = Value::Mat3(glm::inverseTranspose(glm::dmat3(model_view)));
  q["normal_matrix_world"] = Value::Mat3(glm::inverseTranspose(glm::dmat3(model)));
  q["camera.position"] = Value::Vec3(scene.camera.eye);
  q["ambient"] = Value::Vec4(scene.ambient);
  q["ambient.rgb"] = Value::Vec3(glm::dvec3(scene.ambient));
  q["eye_direction"] = Value::Vec3(kEyeDirection);
  q["material.shininess"] = Value::Float(scene.material.shininess);
  q["material.strength"] = Value::Float(scene.material.strength);
  q["fog.enabled"] = Value::Int(scene.fog ? 1 : 0);
  {
    // A scene without lights is lit by a black one: its quantities exist, and the terms it feeds
    // (diffuse, specular, attenuation) are exactly 0 on the GPU, so the reference skips them.
    Light dark;
    dark.color = glm::dvec3(0.0);
    const Light& light = scene.lights.empty() ? dark : scene.lights.front();
    // The light's own space to eye space ("Light Position and Transforms"); an object-space
    // light follows the first object.
    const glm::dmat4 light_model = light.space == LightSpace::kObject && !scene.objects.empty()
                                       ? ModelMatrix(scene.objects.front().model)
                                       : glm::dmat4(1.0);
    const glm::dmat4 to_eye =
        light.space == LightSpace::kEye ? glm::dmat4(1.0) : view * light_model;
    const glm::dvec3 to_light = glm::normalize(glm::dmat3(to_eye) * light.direction);
    const glm::dvec4 position_eye = to_eye * glm::dvec4(light.position, 1.0);
    q["light.color"] = Value::Vec3(light.color);
    q["light.direction_eye"] = Value::Vec3(to_light);
    q["light.direction_world"] = Value::Vec3(glm::normalize(glm::dmat3(glm::inverse(view)) * to_light));
    q["light.half_vector_eye"] = Value::Vec3(glm::normalize(to_light + kEyeDirection));
    q["light.position_eye"] = Value::Vec3(glm::dvec3(position_eye));
    q["light.position_world"] = Value::Vec3(glm::dvec3(glm::inverse(view) * position_eye));
    q["light.position_object"] = Value::Vec3(glm::dvec3(glm::inverse(model_view) * position_eye));
    q["light.constant_attenuation"] = Value::Float(light.attenuation.x);
    q["light.linear_attenuation"] = Value::Float(light.attenuation.y);
    q["light.quadratic_attenuation"] = Value::Float(light.attenuation.z);
    q["light.cone_direction_eye"] =
        Value::Vec3(glm::normalize(glm::dmat3(to_eye) * light.cone_direction));
    q["light.spot_cos_cutoff"] = Value::Float(std::cos(glm::radians(light.cutoff_degrees)));
    q["light.spot_exponent"] = Value::Float(light.exponent);
  }
  return q;
}

}  // namespace shadecheck
