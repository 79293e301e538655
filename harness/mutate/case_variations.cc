#include "harness/mutate/case_variations.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string_view>

#include <glm/gtc/matrix_transform.hpp>

#include "harness/scene/quantities.h"

namespace shadecheck {
namespace {

// The steps of the variations: small enough that a scene's object stays in view, large enough
// that every quantity they feed moves by far more than a float's rounding; each axis by a
// different amount, so that no direction stays as it was by symmetry.
constexpr double kCameraTurnDegrees = 7.0;          // the view direction, about up and right
constexpr glm::dvec3 kCameraStep{0.3, 0.2, 0.25};   // world units, eye and target alike
constexpr double kZoom = 0.85;                      // fov_y and half_height scaled by it
constexpr glm::dvec3 kObjectStep{0.2, -0.15, 0.1};  // world units added to translate
constexpr glm::dvec3 kObjectTurnDegrees{12.0, -18.0, 8.0};  // added to rotate
constexpr glm::dvec3 kObjectStretch{1.25, 0.8, 1.1};        // scale multiplied by it: non-uniform
constexpr glm::dvec3 kLightStep{0.4, -0.3, 0.5};            // position, in the light's space
constexpr glm::dvec3 kLightTurn{0.2, -0.15, 0.1};           // added to a direction, then normalised
constexpr glm::dvec3 kColorScale{0.9, 0.75, 0.6};           // light colour and ambient multiplied
constexpr glm::dvec3 kAttenuationStep{0.1, 0.05, 0.02};     // constant, linear, quadratic added
constexpr double kCutoffStepDegrees = 5.0;                  // the spot's half-angle, toward 45
constexpr double kExponentStep = 1.0;                       // the spot's fall-off exponent
// A number's variation: x * kValueScale + kValueStep (shininess 32 -> 24.1, colour 1 -> 0.85).
constexpr double kValueScale = 0.75;
constexpr double kValueStep = 0.1;
constexpr double kAmplitude = 0.5;  // a flat quad's normals become a cap of this amplitude

double Varied(double x) { return x * kValueScale + kValueStep; }

bool HasPointLight(const Scene& scene) {
  return std::any_of(scene.lights.begin(), scene.lights.end(),
                     [](const Light& l) { return l.kind != LightKind::kDirectional; });
}

bool TurnCamera(Scene& s) {
  Camera& c = s.camera;
  const glm::dvec3 forward = c.target - c.eye;
  const glm::dvec3 right = glm::normalize(glm::cross(forward, c.up));
  glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(kCameraTurnDegrees), c.up);
  turn = glm::rotate(turn, glm::radians(kCameraTurnDegrees), right);
  c.target = c.eye + glm::dvec3(turn * glm::dvec4(forward, 0.0));
  return true;
}

bool MoveCamera(Scene& s) {
  s.camera.eye += kCameraStep;
  s.camera.target += kCameraStep;
  return true;
}

bool Zoom(Scene& s) {
  s.camera.fov_y_degrees *= kZoom;
  s.camera.half_height *= kZoom;
  return true;
}

bool MoveObject(Scene& s) {
  for (Object& o : s.objects) o.model.translate += kObjectStep;
  return !s.objects.empty();
}

bool TurnObject(Scene& s) {
  for (Object& o : s.objects) o.model.rotate_degrees += kObjectTurnDegrees;
  return !s.objects.empty();
}

bool StretchObject(Scene& s) {
  for (Object& o : s.objects) o.model.scale *= kObjectStretch;
  return !s.objects.empty();
}

bool MoveLight(Scene& s) {
  for (Light& l : s.lights) {
    if (l.kind == LightKind::kDirectional) {
      l.direction = glm::normalize(l.direction + kLightTurn);
    } else {
      l.position += kLightStep;
    }
  }
  return !s.lights.empty();
}

bool RecolorLight(Scene& s) {
  for (Light& l : s.lights) l.color *= kColorScale;
  return !s.lights.empty();
}

bool Attenuate(Scene& s) {
  for (Light& l : s.lights) l.attenuation += kAttenuationStep;
  return HasPointLight(s);
}

bool ChangeCone(Scene& s) {
  bool spot = false;
  for (Light& l : s.lights) {
    if (l.kind != LightKind::kSpot) continue;
    spot = true;
    l.cutoff_degrees += l.cutoff_degrees < 45.0 ? kCutoffStepDegrees : -kCutoffStepDegrees;
    l.exponent += kExponentStep;
    l.cone_direction = glm::normalize(l.cone_direction + kLightTurn);
  }
  return spot;
}

bool RecolorAmbient(Scene& s) {
  s.ambient = glm::dvec4(glm::dvec3(s.ambient) * kColorScale, s.ambient.a);
  return true;
}

bool ChangeShininess(Scene& s) {
  s.material.shininess = Varied(s.material.shininess);
  return true;
}

bool ChangeStrength(Scene& s) {
  s.material.strength = Varied(s.material.strength);
  return true;
}

bool ToggleFog(Scene& s) {
  s.fog = !s.fog;
  return true;
}

bool BendNormals(Scene& s) {
  for (Object& o : s.objects) {
    if (o.quad.normal_field == NormalField::kFlat) {
      o.quad.normal_field = NormalField::kCap;
      o.quad.amplitude = kAmplitude;
    } else {
      o.quad.amplitude = Varied(o.quad.amplitude);
    }
  }
  return !s.objects.empty();
}

bool RecolorVertices(Scene& s) {
  for (Object& o : s.objects) {
    if (o.quad.color_field == ColorField::kConstant) o.quad.color_field = ColorField::kGradient;
    o.quad.color_b = glm::dvec4(glm::dvec3(o.quad.color_b) * kColorScale, o.quad.color_b.a);
  }
  return !s.objects.empty();
}

// One scene variation: what it changes in case-file terms, and the change (false: the scene has
// nothing it changes). `attribute`: the mesh attribute it changes, for the vertex inputs that
// take it; none: it changes uniforms' quantities.
struct SceneVariation {
  std::string_view what;
  bool (*apply)(Scene&);
  std::optional<Attribute> attribute = std::nullopt;
};

// Narrow before broad: turning the camera changes its view alone, moving it the position too.
constexpr SceneVariation kSceneVariations[] = {
    {"the camera turned ([camera] target)", TurnCamera},
    {"the camera moved ([camera] eye and target)", MoveCamera},
    {"the camera zoomed ([camera] fov_y, half_height)", Zoom},
    {"the object moved ([model] translate)", MoveObject},
    {"the object turned ([model] rotate)", TurnObject},
    {"the object stretched unevenly ([model] scale)", StretchObject},
    {"the light moved ([[light]] position or direction)", MoveLight},
    {"the light's colour changed ([[light]] color)", RecolorLight},
    {"the light's attenuation changed ([[light]] attenuation)", Attenuate},
    {"the spot's cone changed ([[light]] cutoff, exponent, cone_direction)", ChangeCone},
    {"the ambient light changed (ambient)", RecolorAmbient},
    {"the shininess changed ([material] shininess)", ChangeShininess},
    {"the specular strength changed ([material] strength)", ChangeStrength},
    {"fog switched (fog)", ToggleFog},
    {"the normals bent otherwise ([quad] normals, amplitude)", BendNormals, Attribute::kNormal},
    {"the vertex colours changed ([quad] color, color_b)", RecolorVertices, Attribute::kColor},
};

// The case's own value for the uniform bound to `quantity` in `scene`'s first object.
std::optional<Value> QuantityValue(const Scene& scene, std::string_view quantity) {
  if (scene.objects.empty()) return std::nullopt;
  const ValueMap quantities = ComputeQuantities(scene, scene.objects.front());
  const auto found = quantities.find(quantity);
  if (found == quantities.end()) return std::nullopt;
  return found->second.RoundedToFloat();
}

// Every object's quantities, as the GPU gets them.
std::vector<ValueMap> ObjectQuantities(const Scene& scene) {
  std::vector<ValueMap> out;
  for (const Object& object : scene.objects) {
    out.push_back(ComputeQuantities(scene, object));
    for (auto& [name, value] : out.back()) value = value.RoundedToFloat();
  }
  return out;
}

// Whether any object's `quantity` differs between `a` and `b` (ObjectQuantities of two scenes).
bool QuantityChanged(const std::vector<ValueMap>& a, const std::vector<ValueMap>& b,
                     std::string_view quantity) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const auto fa = a[i].find(quantity);
    const auto fb = b[i].find(quantity);
    if (fa == a[i].end() || fb == b[i].end()) {
      if ((fa == a[i].end()) != (fb == b[i].end())) return true;
      continue;
    }
    if (fa->second != fb->second) return true;
  }
  return false;
}

// `value` changed: every component by Varied, an int 0 <-> 1 (a switch), a matrix turned.
Value VariedValue(const Value& value) {
  Value out = value;
  switch (value.type) {
    case ValueType::kInt:
      out.v[0] = value.v[0] == 0.0 ? 1.0 : 0.0;
      break;
    case ValueType::kMat3:
      out = Value::Mat3(glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(kCameraTurnDegrees),
                                               glm::dvec3(0.0, 1.0, 0.0))) *
                        value.AsMat3());
      break;
    case ValueType::kMat4:
      out = Value::Mat4(glm::rotate(glm::dmat4(1.0), glm::radians(kCameraTurnDegrees),
                                    glm::dvec3(0.0, 1.0, 0.0)) *
                        value.AsMat4());
      break;
    default:
      for (int i = 0; i < ComponentCount(value.type); ++i) {
        out.v[static_cast<std::size_t>(i)] = Varied(value.v[static_cast<std::size_t>(i)]);
      }
  }
  return out;
}

}  // namespace

std::optional<Value> CaseUniformValue(const ShaderBinding& binding, const CaseSpec& spec,
                                      std::string_view uniform) {
  if (const auto over = spec.overrides.find(uniform); over != spec.overrides.end()) {
    return over->second.value.RoundedToFloat();
  }
  const auto bound = binding.uniforms.find(uniform);
  if (bound == binding.uniforms.end() || bound->second == kInitializer) return std::nullopt;
  if (bound->second == kBindingValue) return binding.values.find(uniform)->second.RoundedToFloat();
  return QuantityValue(spec.scene, bound->second);
}

std::vector<CaseVariation> CaseVariations(const ShaderBinding& binding, const CaseSpec& spec) {
  std::vector<CaseVariation> out;
  const std::vector<ValueMap> before = ObjectQuantities(spec.scene);
  for (const SceneVariation& variation : kSceneVariations) {
    CaseVariation varied{std::string(variation.what), spec, {}, {}};
    if (!variation.apply(varied.spec.scene)) continue;
    if (variation.attribute) {
      for (const auto& [input, attribute] : binding.attributes) {
        if (attribute == *variation.attribute) varied.inputs.push_back(input);
      }
    }
    const std::vector<ValueMap> after = ObjectQuantities(varied.spec.scene);
    for (const auto& [uniform, quantity] : binding.uniforms) {
      if (quantity == kInitializer || quantity == kBindingValue) continue;
      if (spec.overrides.contains(uniform)) continue;  // the case's value, whatever the scene
      if (!QuantityChanged(before, after, quantity)) continue;
      if (const auto value = after.front().find(quantity); value != after.front().end()) {
        varied.uniforms[uniform] = value->second;
      }
    }
    if (!varied.uniforms.empty() || !varied.inputs.empty()) out.push_back(std::move(varied));
  }
  // The values written for a uniform, the binding's or the case's: each changed alone.
  std::set<std::string, std::less<>> written;
  for (const auto& [uniform, quantity] : binding.uniforms) {
    if (quantity == kBindingValue) written.insert(uniform);
  }
  for (const auto& [uniform, value] : spec.overrides) written.insert(uniform);
  for (const std::string& uniform : written) {
    const std::optional<Value> value = CaseUniformValue(binding, spec, uniform);
    if (!value) continue;
    CaseVariation varied{"[uniforms] " + uniform + " set otherwise", spec, {}, {}};
    const Value changed = VariedValue(*value).RoundedToFloat();
    if (changed == *value) continue;
    varied.spec.overrides[uniform] = UniformOverride{changed, spec.where};
    varied.uniforms[uniform] = changed;
    out.push_back(std::move(varied));
  }
  return out;
}

std::string HintSpelling(const Value& value) {
  if (value == Value::Mat4(glm::dmat4(1.0)) || value == Value::Mat3(glm::dmat3(1.0))) {
    return "the identity";
  }
  return GlslSpelling(value);
}

}  // namespace shadecheck
