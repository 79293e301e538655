#include "harness/cases/case_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <span>
#include <system_error>

#include <toml++/toml.h>

#include "harness/cases/expectations.h"
#include "harness/cases/sweep_table.h"
#include "harness/cases/toml_fields.h"

namespace shadecheck {
namespace {

constexpr int kMaxImageSize = 4096;     // pixels per side; larger only slows the comparison
constexpr int kMaxTessellation = 1024;  // cells per side: at most two million triangles
constexpr double kMinUpSine = 1e-9;     // |view x up| / |up| below this counts as parallel

constexpr std::string_view kTopKeys[] = {"shader", "description", "ambient",   "image",  "camera",
                                         "model",  "quad",        "object",    "light",  "material",
                                         "depth",  "raster",      "reference", "expect", "uniforms",
                                         "sweep",  "fog",         "points",    "golden"};
constexpr std::string_view kImageKeys[] = {"width", "height", "clear_color"};
constexpr std::string_view kCameraKeys[] = {"projection", "eye",         "target", "up",
                                            "fov_y",      "half_height", "near",   "far"};
constexpr std::string_view kModelKeys[] = {"translate", "rotate", "scale"};
constexpr std::string_view kQuadKeys[] = {"size",  "tessellation", "normals", "amplitude",
                                          "color", "color_a",      "color_b"};
constexpr std::string_view kObjectKeys[] = {"model", "quad"};
constexpr std::string_view kLightKeys[] = {"kind",           "space",  "direction", "elevation",
                                           "azimuth",        "color",  "position",  "attenuation",
                                           "cone_direction", "cutoff", "exponent"};
constexpr std::string_view kMaterialKeys[] = {"shininess", "strength"};
constexpr std::string_view kDepthKeys[] = {"test", "clear"};
constexpr std::string_view kRasterKeys[] = {"provoking_vertex"};
constexpr std::string_view kExpectKeys[] = {"status", "reason", "pixels"};
constexpr std::string_view kGoldenKeys[] = {"abs", "rel", "rmse", "share_over"};

// The sweepable tables of a case file and their keys; [uniforms] takes its keys from the
// binding, [[object]] holds [model] and [quad] per object, [reference] and [expect] are per file.
struct SectionSchema {
  std::string_view name;
  std::span<const std::string_view> keys;
};
constexpr SectionSchema kSections[] = {
    {"image", kImageKeys}, {"camera", kCameraKeys}, {"model", kModelKeys},
    {"quad", kQuadKeys},   {"light", kLightKeys},   {"material", kMaterialKeys},
    {"depth", kDepthKeys}, {"raster", kRasterKeys}, {"golden", kGoldenKeys}};
// The tables of one [[object]], each like its top-level namesake.
constexpr SectionSchema kObjectSections[] = {{"model", kModelKeys}, {"quad", kQuadKeys}};

constexpr Choice<Projection> kProjections[] = {{"orthographic", Projection::kOrthographic},
                                               {"perspective", Projection::kPerspective}};
constexpr Choice<NormalField> kNormalFields[] = {{"flat", NormalField::kFlat},
                                                 {"cap", NormalField::kCap}};
constexpr Choice<ColorField> kColorFields[] = {{"constant", ColorField::kConstant},
                                               {"gradient", ColorField::kGradient},
                                               {"checker", ColorField::kChecker}};
constexpr Choice<LightKind> kLightKinds[] = {{"directional", LightKind::kDirectional},
                                             {"point", LightKind::kPoint},
                                             {"spot", LightKind::kSpot}};
constexpr Choice<LightSpace> kLightSpaces[] = {
    {"world", LightSpace::kWorld}, {"object", LightSpace::kObject}, {"eye", LightSpace::kEye}};
constexpr Choice<ProvokingVertex> kProvokingVertices[] = {{"last", ProvokingVertex::kLast},
                                                          {"first", ProvokingVertex::kFirst}};
// What [expect] status a case has: judged by its formula, expected to fail, or golden.
enum class ExpectStatus { kPass, kXfail, kGolden };
constexpr Choice<ExpectStatus> kExpectStatuses[] = {{"pass", ExpectStatus::kPass},
                                                    {"xfail", ExpectStatus::kXfail},
                                                    {"golden", ExpectStatus::kGolden}};
constexpr Choice<PixelExpectation> kPixelExpectations[] = {
    {"any", PixelExpectation::kAny},
    {"defined", PixelExpectation::kDefined},
    {"ambiguous", PixelExpectation::kAmbiguous},
    {"undefined", PixelExpectation::kUndefined}};

std::string Quote(std::string_view s) { return "'" + std::string(s) + "'"; }

Result<void> ReadImage(const Section& s, Scene* scene) {
  SHADECHECK_RETURN_IF_ERROR(ReadInt(s, "width", 1, kMaxImageSize, &scene->width));
  SHADECHECK_RETURN_IF_ERROR(ReadInt(s, "height", 1, kMaxImageSize, &scene->height));
  return ReadVector<4>(s, "clear_color", kUnitInterval, &scene->clear_color);
}

Result<void> ReadCamera(const Section& s, Camera* c) {
  SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "projection", kProjections, &c->projection));
  SHADECHECK_RETURN_IF_ERROR(ReadVector<3>(s, "eye", kAnyLength, &c->eye));
  SHADECHECK_RETURN_IF_ERROR(ReadVector<3>(s, "target", kAnyLength, &c->target));
  SHADECHECK_RETURN_IF_ERROR(ReadVector<3>(s, "up", kAnyLength, &c->up));
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(
      s, "fov_y", {.lo = 0.0, .hi = 180.0, .lo_open = true, .hi_open = true}, &c->fov_y_degrees));
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "half_height", kPositiveLength, &c->half_height));
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "near", kAnyLength, &c->near));
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "far", kAnyLength, &c->far));
  if (c->projection == Projection::kPerspective && !(c->near > 0.0)) {
    return Fail(
        At(s.PosOf({"near", "projection"}),
           "camera.near must be positive for a perspective camera, got " + FormatNumber(c->near)));
  }
  if (!(c->far > c->near)) {
    return Fail(At(s.PosOf({"far", "near"}), "camera.far (" + FormatNumber(c->far) +
                                                 ") must be greater than camera.near (" +
                                                 FormatNumber(c->near) + ")"));
  }
  const glm::dvec3 view = c->target - c->eye;
  if (view == glm::dvec3(0.0)) {
    return Fail(At(s.PosOf({"target", "eye"}), "camera.target must differ from camera.eye"));
  }
  if (!(glm::length(glm::cross(glm::normalize(view), c->up)) > kMinUpSine * glm::length(c->up))) {
    return Fail(At(s.PosOf({"up", "target", "eye"}),
                   "camera.up must not be zero or parallel to the view direction"));
  }
  return {};
}

Result<void> ReadModel(const Section& s, Transform* t) {
  SHADECHECK_RETURN_IF_ERROR(ReadVector<3>(s, "translate", kAnyLength, &t->translate));
  SHADECHECK_RETURN_IF_ERROR(ReadVector<3>(s, "rotate", kAnyNumber, &t->rotate_degrees));
  return ReadVector<3>(s, "scale", kNonZeroLength, &t->scale);
}

Result<void> ReadQuad(const Section& s, Quad* q) {
  SHADECHECK_RETURN_IF_ERROR(ReadVector<2>(s, "size", kPositiveLength, &q->size));
  if (const std::optional<Field> f = s.Get("tessellation")) {
    auto a = ToArray(*f, 2, "integers");
    if (!a) return std::unexpected(a.error());
    auto x = ToBoundedInt(Element(*f, 0), 1, kMaxTessellation);
    if (!x) return std::unexpected(x.error());
    auto y = ToBoundedInt(Element(*f, 1), 1, kMaxTessellation);
    if (!y) return std::unexpected(y.error());
    q->tessellation_x = *x;
    q->tessellation_y = *y;
  }
  SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "normals", kNormalFields, &q->normal_field));
  SHADECHECK_RETURN_IF_ERROR(
      ReadNumber(s, "amplitude", {.lo = 0.0, .hi = 1.0, .hi_open = true}, &q->amplitude));
  SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "color", kColorFields, &q->color_field));
  SHADECHECK_RETURN_IF_ERROR(ReadVector<4>(s, "color_a", kUnitInterval, &q->color_a));
  return ReadVector<4>(s, "color_b", kUnitInterval, &q->color_b);
}

// A direction of 3 numbers, not all zero, normalised.
Result<glm::dvec3> ToDirection(const Field& f) {
  auto d = ToVector<3>(f, kAnyLength);
  if (!d) return std::unexpected(d.error());
  if (*d == glm::dvec3(0.0)) return Fail(At(f.pos, f.name + " must not be zero"));
  return glm::normalize(*d);
}

Result<void> ReadLight(const Section& s, Light* light) {
  SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "kind", kLightKinds, &light->kind));
  SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "space", kLightSpaces, &light->space));
  const std::optional<Field> direction = s.Get("direction");
  const std::optional<Field> elevation = s.Get("elevation");
  const std::optional<Field> azimuth = s.Get("azimuth");
  if (direction) {
    if (elevation || azimuth) {
      return Fail(At(s.PosOf({"elevation", "azimuth"}),
                     "give light.direction or light.elevation and light.azimuth, not both"));
    }
    auto d = ToDirection(*direction);
    if (!d) return std::unexpected(d.error());
    light->direction = *d;
  } else if (elevation || azimuth) {
    if (!elevation) return Fail(At(azimuth->pos, "light.azimuth needs light.elevation"));
    double el = 0.0;
    double az = 0.0;
    SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "elevation", {.lo = -90.0, .hi = 90.0}, &el));
    SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "azimuth", kAnyNumber, &az));
    light->direction = DirectionFromAngles(el, az);
  }
  SHADECHECK_RETURN_IF_ERROR(ReadVector<3>(s, "color", kNonNegative, &light->color));
  SHADECHECK_RETURN_IF_ERROR(ReadVector<3>(s, "position", kAnyLength, &light->position));
  // Any coefficients: the defect cases need a negative linear term or all three zero.
  SHADECHECK_RETURN_IF_ERROR(ReadVector<3>(s, "attenuation", kAnyNumber, &light->attenuation));
  if (const std::optional<Field> cone = s.Get("cone_direction")) {
    auto d = ToDirection(*cone);
    if (!d) return std::unexpected(d.error());
    light->cone_direction = *d;
  }
  SHADECHECK_RETURN_IF_ERROR(
      ReadNumber(s, "cutoff", {.lo = 0.0, .hi = 180.0}, &light->cutoff_degrees));
  return ReadNumber(s, "exponent", kNonNegative, &light->exponent);
}

Result<void> ReadMaterial(const Section& s, Material* m) {
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "shininess", kNonNegative, &m->shininess));
  return ReadNumber(s, "strength", kNonNegative, &m->strength);
}

Result<void> ReadDepth(const Section& s, Scene* scene) {
  SHADECHECK_RETURN_IF_ERROR(ReadBool(s, "test", &scene->depth_test));
  return ReadNumber(s, "clear", kUnitInterval, &scene->clear_depth);
}

// [golden]: a golden case's tolerance; only golden cases have one.
Result<void> ReadGolden(const Section& s, CaseSpec* spec) {
  GoldenTolerance& t = spec->golden_tolerance;
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "abs", kNonNegative, &t.abs));
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "rel", kNonNegative, &t.rel));
  double rmse = -1.0;
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "rmse", kNonNegative, &rmse));
  if (rmse >= 0.0) t.rmse = rmse;
  SHADECHECK_RETURN_IF_ERROR(ReadNumber(s, "share_over", kUnitInterval, &t.share_over));
  if (!spec->golden) {
    for (std::string_view key : kGoldenKeys) {
      if (const std::optional<Field> f = s.Get(key)) {
        return Fail(
            At(f->pos, "golden." + std::string(key) +
                           " needs expect.status = \"golden\" (docs/cases.md#golden-images)"));
      }
    }
  }
  return {};
}

Result<void> ReadRaster(const Section& s, Scene* scene) {
  return ReadChoice(s, "provoking_vertex", kProvokingVertices, &scene->provoking_vertex);
}

std::string BoundUniforms(const ShaderBinding& binding) {
  if (binding.uniforms.empty()) return "it binds no uniforms";
  std::string out = "bound: ";
  bool first = true;
  for (const auto& [name, quantity] : binding.uniforms) {
    out += (first ? "" : ", ") + name;
    first = false;
  }
  return out;
}

// One [[object]] of a case file.
struct ObjectInput {
  SourcePos pos;                                          // its [[object]] table
  std::map<std::string_view, const toml::table*> tables;  // its present [model] and [quad]
};

// Everything of one case file that does not depend on the sweep.
struct CaseInput {
  std::string path;
  const toml::table* root = nullptr;
  const ShaderBinding* binding = nullptr;
  std::map<std::string_view, const toml::table*> tables;  // present sections by name
  std::vector<ObjectInput> objects;    // [[object]] in file order; empty: top-level [model], [quad]
  const toml::node* lights = nullptr;  // the `light` array, or nullptr
};

SourcePos FileStart(const std::string& path) { return SourcePos{path, 1, 1}; }

// "object.N", object N's name in messages and sweeps (object.N.model.scale).
std::string ObjectName(std::size_t n) { return "object." + std::to_string(n); }

Section SectionOf(const CaseInput& in, std::string_view name, const Overrides& overrides) {
  const auto it = in.tables.find(name);
  const toml::table* table = it == in.tables.end() ? nullptr : it->second;
  return Section(std::string(name), table,
                 table != nullptr ? PosIn(in.path, table->source()) : FileStart(in.path),
                 &overrides);
}

// The scene and overrides of one expanded case.
Result<void> ReadCase(const CaseInput& in, const Overrides& overrides, CaseSpec* out) {
  const Section top("", in.root, FileStart(in.path), &overrides);
  Scene& scene = out->scene;
  SHADECHECK_RETURN_IF_ERROR(ReadVector<4>(top, "ambient", kNonNegative, &scene.ambient));
  SHADECHECK_RETURN_IF_ERROR(ReadBool(top, "fog", &scene.fog));
  SHADECHECK_RETURN_IF_ERROR(ReadImage(SectionOf(in, "image", overrides), &scene));
  SHADECHECK_RETURN_IF_ERROR(ReadCamera(SectionOf(in, "camera", overrides), &scene.camera));
  if (in.objects.empty()) {
    Object object;
    SHADECHECK_RETURN_IF_ERROR(ReadModel(SectionOf(in, "model", overrides), &object.model));
    SHADECHECK_RETURN_IF_ERROR(ReadQuad(SectionOf(in, "quad", overrides), &object.quad));
    scene.objects.push_back(object);
  }
  for (std::size_t i = 0; i < in.objects.size(); ++i) {
    const ObjectInput& input = in.objects[i];
    // Named object.N.model and object.N.quad, as messages and sweeps call them.
    const auto section = [&](std::string_view name) {
      const auto it = input.tables.find(name);
      const toml::table* table = it == input.tables.end() ? nullptr : it->second;
      return Section(ObjectName(i) + "." + std::string(name), table,
                     table != nullptr ? PosIn(in.path, table->source()) : input.pos, &overrides);
    };
    Object object;
    SHADECHECK_RETURN_IF_ERROR(ReadModel(section("model"), &object.model));
    SHADECHECK_RETURN_IF_ERROR(ReadQuad(section("quad"), &object.quad));
    scene.objects.push_back(object);
  }
  SHADECHECK_RETURN_IF_ERROR(ReadMaterial(SectionOf(in, "material", overrides), &scene.material));
  SHADECHECK_RETURN_IF_ERROR(ReadDepth(SectionOf(in, "depth", overrides), &scene));
  SHADECHECK_RETURN_IF_ERROR(ReadRaster(SectionOf(in, "raster", overrides), &scene));
  SHADECHECK_RETURN_IF_ERROR(ReadGolden(SectionOf(in, "golden", overrides), out));

  if (in.lights == nullptr) {
    Light light;
    SHADECHECK_RETURN_IF_ERROR(
        ReadLight(Section("light", nullptr, FileStart(in.path), &overrides), &light));
    scene.lights.push_back(light);
    scene.default_light = true;
  } else {
    const toml::array& lights = *in.lights->as_array();
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const toml::table& table = *lights[i].as_table();
      Light light;
      SHADECHECK_RETURN_IF_ERROR(ReadLight(
          Section("light", &table, PosIn(in.path, table.source()), i == 0 ? &overrides : nullptr),
          &light));
      scene.lights.push_back(light);
    }
  }

  const Section uniforms = SectionOf(in, "uniforms", overrides);
  std::set<std::string, std::less<>> names;
  if (auto it = in.tables.find("uniforms"); it != in.tables.end()) {
    for (const auto& [key, node] : *it->second) names.emplace(key.str());
  }
  for (const auto& [path, field] : overrides) {
    if (path.starts_with("uniforms.")) {
      names.insert(path.substr(std::string_view("uniforms.").size()));
    }
  }
  for (const std::string& name : names) {
    const Field f = *uniforms.Get(name);
    auto value = ToUniformValue(f);
    if (!value) return std::unexpected(value.error());
    out->overrides[name] = UniformOverride{*value, f.pos};
  }

  if (scene.lights.empty()) {
    for (const auto& [uniform, quantity] : in.binding->uniforms) {
      if (!quantity.starts_with("light.") || out->overrides.contains(uniform)) continue;
      return Fail(At(PosIn(in.path, in.lights->source()),
                     "shader '" + in.binding->name + "' binds " + uniform + " to " + quantity +
                         ", which needs a [[light]]"));
    }
  }
  return {};
}

// True when `path` is SECTION.KEY for a KEY of one of `schemas`.
bool InSchemas(std::string_view path, std::span<const SectionSchema> schemas) {
  const std::size_t dot = path.find('.');
  if (dot == std::string_view::npos) return false;
  const std::string_view section = path.substr(0, dot);
  const std::string_view key = path.substr(dot + 1);
  for (const SectionSchema& schema : schemas) {
    if (schema.name == section) {
      return std::find(schema.keys.begin(), schema.keys.end(), key) != schema.keys.end();
    }
  }
  return false;
}

// For a path "object.N.REST" (N in decimal without leading zeros): N and REST.
std::optional<std::pair<std::size_t, std::string_view>> SplitObjectPath(std::string_view path) {
  constexpr std::string_view kPrefix = "object.";
  if (!path.starts_with(kPrefix)) return std::nullopt;
  const std::string_view rest = path.substr(kPrefix.size());
  const std::size_t dot = rest.find('.');
  if (dot == std::string_view::npos || dot == 0 || (rest[0] == '0' && dot > 1)) return std::nullopt;
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + dot, n);
  if (ec != std::errc() || end != rest.data() + dot) return std::nullopt;
  return std::pair{n, rest.substr(dot + 1)};
}

// True when `path` names one value a sweep may set.
bool IsSweepable(std::string_view path, const ShaderBinding& binding) {
  if (path == "ambient") return true;
  if (const auto object = SplitObjectPath(path)) return InSchemas(object->second, kObjectSections);
  if (path.starts_with("uniforms.")) {
    return binding.uniforms.contains(path.substr(std::string_view("uniforms.").size()));
  }
  return InSchemas(path, kSections);
}

// Whether the swept key `path` (written at `key_pos`) may be swept in the case file `in`.
Result<void> CheckSweepKey(const CaseInput& in, const std::string& path, const SourcePos& key_pos) {
  if (!IsSweepable(path, *in.binding)) {
    return Fail(At(key_pos, "unknown sweep key " + Quote(path)));
  }
  if (path.starts_with("light.") && in.lights != nullptr && in.lights->as_array()->empty()) {
    return Fail(At(key_pos, "sweep key " + Quote(path) + " needs a [[light]]"));
  }
  if (const auto object = SplitObjectPath(path); object && object->first >= in.objects.size()) {
    return Fail(At(key_pos, "sweep key " + Quote(path) + " needs at least " +
                                std::to_string(object->first + 1) +
                                " [[object]] tables, the file has " +
                                std::to_string(in.objects.size())));
  }
  if (!in.objects.empty() && InSchemas(path, kObjectSections)) {
    return Fail(At(key_pos, "sweep key " + Quote(path) +
                                " does not apply to a file with [[object]]; sweep " +
                                Quote("object.N." + path)));
  }
  return {};
}

// The `light` array of tables, or nullptr when absent.
Result<const toml::node*> Lights(const std::string& path, const toml::table& root) {
  const toml::node* node = root.get("light");
  if (node == nullptr) return nullptr;
  const SourcePos pos = PosIn(path, node->source());
  const toml::array* lights = node->as_array();
  if (lights == nullptr) {
    return Fail(At(
        pos, "light must be an array of tables ([[light]]), not " + std::string(Describe(*node))));
  }
  for (std::size_t i = 0; i < lights->size(); ++i) {
    const toml::node& light = (*lights)[i];
    if (!light.is_table()) {
      return Fail(At(
          PosIn(path, light.source()),
          "light[" + std::to_string(i) + "] must be a table, not " + std::string(Describe(light))));
    }
    SHADECHECK_RETURN_IF_ERROR(CheckKeys(path, *light.as_table(), kLightKeys, "[[light]]"));
  }
  return node;
}

// The `object` array of tables with each object's tables; empty when absent.
Result<std::vector<ObjectInput>> Objects(const std::string& path, const toml::table& root) {
  std::vector<ObjectInput> objects;
  const toml::node* node = root.get("object");
  if (node == nullptr) return objects;
  const SourcePos pos = PosIn(path, node->source());
  const toml::array* array = node->as_array();
  if (array == nullptr) {
    return Fail(At(pos, "object must be an array of tables ([[object]]), not " +
                            std::string(Describe(*node))));
  }
  if (array->empty()) return Fail(At(pos, "object must not be empty"));
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = (*array)[i];
    const std::string name = ObjectName(i);
    const toml::table* table = element.as_table();
    if (table == nullptr) {
      return Fail(At(PosIn(path, element.source()),
                     name + " must be a table, not " + std::string(Describe(element))));
    }
    SHADECHECK_RETURN_IF_ERROR(CheckKeys(path, *table, kObjectKeys, "[[object]]"));
    ObjectInput object{PosIn(path, table->source()), {}};
    for (const SectionSchema& schema : kObjectSections) {
      const toml::node* sub = table->get(schema.name);
      if (sub == nullptr) continue;
      const toml::table* sub_table = sub->as_table();
      if (sub_table == nullptr) {
        return Fail(At(PosIn(path, sub->source()), name + "." + std::string(schema.name) +
                                                       " must be a table, not " +
                                                       std::string(Describe(*sub))));
      }
      SHADECHECK_RETURN_IF_ERROR(
          CheckKeys(path, *sub_table, schema.keys, "[object." + std::string(schema.name) + "]"));
      object.tables.emplace(schema.name, sub_table);
    }
    objects.push_back(std::move(object));
  }
  return objects;
}

// [reference]: the provoking-vertex convention the reference assumes, and the corrections of the
// lecture's defects the case makes, each offered where the shader's model has the part it edits.
Result<void> ReadReference(const std::string& path, const toml::table& table,
                           const ShaderBinding& binding, CaseSpec* spec) {
  std::vector<std::string_view> keys(std::begin(reference::kCorrectionOptions),
                                     std::end(reference::kCorrectionOptions));
  keys.push_back(kProvokingVertexOption);
  SHADECHECK_RETURN_IF_ERROR(CheckKeys(path, table, keys, "[reference]"));
  ProvokingVertex convention = ProvokingVertex::kLast;
  SHADECHECK_RETURN_IF_ERROR(ReadChoice(Section("reference", &table, FileStart(path), nullptr),
                                        kProvokingVertexOption, kProvokingVertices, &convention));
  for (const toml::key* key : KeysInFileOrder(table)) {
    const std::string option(key->str());
    if (option == kProvokingVertexOption) {
      spec->reference_provoking_vertex = convention;
      continue;
    }
    const toml::node& node = *table.get(option);
    const Field f{&node, PosIn(path, node.source()), "reference." + option};
    std::string value;
    if (const auto* text = node.as_string()) {
      value = text->get();
    } else if (const auto* b = node.as_boolean()) {
      value = b->get() ? "true" : "false";
    } else {
      return Fail(
          At(f.pos, f.name + " must be a string or a boolean, not " + std::string(Describe(node))));
    }
    // A shader without a model has only golden cases: nothing to correct, nothing checked.
    const std::optional<std::string> mismatch =
        binding.model ? reference::CorrectionMismatch(*binding.model, option) : std::nullopt;
    if (mismatch) return Fail(At(PosIn(path, key->source()), *mismatch));
    const std::vector<std::string_view> choices = reference::CorrectionChoices(option);
    if (const std::optional<reference::Correction> c = reference::CorrectionNamed(option, value)) {
      spec->corrections.Set(*c);
    } else if (value != choices.front()) {
      return Fail(
          At(f.pos, f.name + " must be " + QuoteOptions(choices) + ", not \"" + value + "\""));
    }
  }
  return {};
}

// [expect]: whether the case is expected to fail, and why.
Result<void> ReadExpect(const Section& s, CaseSpec* spec) {
  ExpectStatus status = ExpectStatus::kPass;
  SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "status", kExpectStatuses, &status));
  spec->expect_xfail = status == ExpectStatus::kXfail;
  spec->golden = status == ExpectStatus::kGolden;
  SHADECHECK_RETURN_IF_ERROR(ReadChoice(s, "pixels", kPixelExpectations, &spec->expect_pixels));
  const std::optional<Field> reason = s.Get("reason");
  if (!spec->expect_xfail) {
    if (reason) return Fail(At(reason->pos, "expect.reason needs expect.status = \"xfail\""));
    return {};
  }
  if (!reason) {
    return Fail(At(s.PosOf({"status"}), "expect.status = \"xfail\" needs expect.reason"));
  }
  auto text = ToString(*reason);
  if (!text) return std::unexpected(text.error());
  if (text->find_first_not_of(" \t") == std::string::npos) {
    return Fail(At(reason->pos, "expect.reason must not be empty"));
  }
  if (text->find_first_of("\r\n") != std::string::npos) {
    return Fail(At(reason->pos, "expect.reason must be one line"));
  }
  spec->expect_reason = *std::move(text);
  return {};
}

// The case name: the path under `root` without ".toml", less a first folder named `shader`.
Result<std::string> CaseName(const std::filesystem::path& file, const std::filesystem::path& root,
                             std::string_view shader, const std::string& path) {
  std::filesystem::path relative =
      file.lexically_normal().lexically_relative(root.lexically_normal());
  if (relative.empty() || *relative.begin() == "..") {
    std::error_code ec;
    relative = std::filesystem::relative(file, root, ec);
  }
  if (relative.empty() || *relative.begin() == "..") relative = file.filename();
  relative.replace_extension();
  std::vector<std::string> parts;
  for (const std::filesystem::path& part : relative) parts.push_back(part.string());
  if (parts.size() >= 2 && parts.front() == shader) parts.erase(parts.begin());
  std::string name;
  for (const std::string& part : parts) name += (name.empty() ? "" : "/") + part;
  if (name.find_first_of("[],= \t") != std::string::npos) {
    return Fail(At(FileStart(path),
                   "case name " + Quote(name) + " must not contain spaces, '[', ']', ',' or '='"));
  }
  return name;
}

std::string BaseId(const std::string& id) { return id.substr(0, id.find('[')); }

}  // namespace

glm::dvec3 DirectionFromAngles(double elevation_degrees, double azimuth_degrees) {
  // Exact at multiples of 90 degrees, so that axis-aligned lights stay exactly axis-aligned.
  const auto sin_cos = [](double degrees) -> std::pair<double, double> {
    const double r = std::remainder(degrees, 360.0);
    if (r == 0.0) return {0.0, 1.0};
    if (r == 90.0) return {1.0, 0.0};
    if (r == -90.0) return {-1.0, 0.0};
    if (r == 180.0 || r == -180.0) return {0.0, -1.0};
    const double radians = r * std::numbers::pi / 180.0;
    return {std::sin(radians), std::cos(radians)};
  };
  const auto [sin_el, cos_el] = sin_cos(elevation_degrees);
  const auto [sin_az, cos_az] = sin_cos(azimuth_degrees);
  return {cos_el * cos_az, cos_el * sin_az, sin_el};
}

Result<std::vector<CaseSpec>> LoadCaseFile(
    const std::filesystem::path& file, const std::filesystem::path& root,
    const std::map<std::string, ShaderBinding, std::less<>>& bindings) {
  CaseInput in;
  in.path = file.string();
  auto doc = ParseTomlFile(file);
  if (!doc) return std::unexpected(doc.error());
  in.root = &*doc;
  SHADECHECK_RETURN_IF_ERROR(CheckKeys(in.path, *doc, kTopKeys, ""));

  CaseSpec spec;
  spec.path = in.path;
  const auto shader_entry = doc->find("shader");
  if (shader_entry == doc->end()) return Fail(At(FileStart(in.path), "missing key 'shader'"));
  spec.where = PosIn(in.path, shader_entry->first.source());
  const toml::node& shader_node = shader_entry->second;
  auto shader = ToString(Field{&shader_node, PosIn(in.path, shader_node.source()), "shader"});
  if (!shader) return std::unexpected(shader.error());
  const auto binding = bindings.find(*shader);
  if (binding == bindings.end()) {
    std::string known;
    for (const auto& [name, b] : bindings) known += (known.empty() ? "" : ", ") + name;
    return Fail(At(
        PosIn(in.path, shader_node.source()),
        "unknown shader " + Quote(*shader) + " (known: " + (known.empty() ? "none" : known) + ")"));
  }
  in.binding = &binding->second;
  spec.shader = *shader;

  if (const toml::node* description = doc->get("description")) {
    auto text = ToString(Field{description, PosIn(in.path, description->source()), "description"});
    if (!text) return std::unexpected(text.error());
    spec.description = *text;
  }

  if (const auto points = doc->find("points"); points != doc->end()) {
    // Only 0: a case's points come from the rubric; 0 keeps it out of every score.
    const SourcePos where = PosIn(in.path, points->second.source());
    auto value = ToNumber(Field{&points->second, where, "points"});
    if (!value) return std::unexpected(value.error());
    if (*value != 0.0) {
      return Fail(At(where,
                     "points may only be 0 (an informational case, in no score); a "
                     "case's points come from the rubric (docs/grading.md)"));
    }
    spec.informational = true;
    spec.informational_where = PosIn(in.path, points->first.source());
  }

  for (const SectionSchema& schema : kSections) {
    if (schema.name == "light") continue;
    auto table = OptionalTable(in.path, *doc, schema.name);
    if (!table) return std::unexpected(table.error());
    if (*table == nullptr) continue;
    SHADECHECK_RETURN_IF_ERROR(
        CheckKeys(in.path, **table, schema.keys, "[" + std::string(schema.name) + "]"));
    in.tables.emplace(schema.name, *table);
  }
  auto uniforms = OptionalTable(in.path, *doc, "uniforms");
  if (!uniforms) return std::unexpected(uniforms.error());
  if (*uniforms != nullptr) {
    for (const toml::key* key : KeysInFileOrder(**uniforms)) {
      if (in.binding->uniforms.contains(key->str())) continue;
      return Fail(At(PosIn(in.path, key->source()), "unknown uniform " + Quote(key->str()) +
                                                        " for shader " + Quote(spec.shader) + " (" +
                                                        BoundUniforms(*in.binding) + ")"));
    }
    in.tables.emplace("uniforms", *uniforms);
  }
  auto objects = Objects(in.path, *doc);
  if (!objects) return std::unexpected(objects.error());
  in.objects = *std::move(objects);
  if (!in.objects.empty()) {
    for (const SectionSchema& schema : kObjectSections) {
      const auto it = in.tables.find(schema.name);
      if (it == in.tables.end()) continue;
      const std::string name(schema.name);
      const std::string message = "top-level [" + name +
                                  "] and [[object]] exclude each other; give each [[object]] its "
                                  "own [object." +
                                  name + "]";
      return Fail(At(PosIn(in.path, it->second->source()), message));
    }
  }
  auto lights = Lights(in.path, *doc);
  if (!lights) return std::unexpected(lights.error());
  in.lights = *lights;

  auto reference = OptionalTable(in.path, *doc, "reference");
  if (!reference) return std::unexpected(reference.error());
  if (*reference != nullptr) {
    SHADECHECK_RETURN_IF_ERROR(ReadReference(in.path, **reference, *in.binding, &spec));
  }
  auto expect = OptionalTable(in.path, *doc, "expect");
  if (!expect) return std::unexpected(expect.error());
  if (*expect != nullptr) {
    SHADECHECK_RETURN_IF_ERROR(CheckKeys(in.path, **expect, kExpectKeys, "[expect]"));
  }
  SHADECHECK_RETURN_IF_ERROR(ReadExpect(
      Section("expect", *expect,
              *expect != nullptr ? PosIn(in.path, (*expect)->source()) : FileStart(in.path),
              nullptr),
      &spec));
  if (!in.binding->model && !spec.golden) {
    return Fail(At(spec.where, "shader '" + spec.shader +
                                   "' has no model in its binding file: its cases must be golden "
                                   "([expect] status = \"golden\", docs/cases.md#golden-images)"));
  }

  auto name = CaseName(file, root, spec.shader, in.path);
  if (!name) return std::unexpected(name.error());
  const std::string base_id = spec.shader + "/" + *name;

  std::vector<std::unique_ptr<toml::node>> owned;
  std::vector<SweepAxis> axes;
  auto sweep = OptionalTable(in.path, *doc, "sweep");
  if (!sweep) return std::unexpected(sweep.error());
  if (*sweep != nullptr) {
    const SweepKeyCheck check = [&in](const std::string& path, const SourcePos& key_pos) {
      return CheckSweepKey(in, path, key_pos);
    };
    auto read = ReadSweep(in.path, **sweep, check, &owned);
    if (!read) return std::unexpected(read.error());
    axes = *std::move(read);
  }

  std::vector<CaseSpec> cases;
  for (const SweepPoint& point : ExpandSweep(axes)) {
    CaseSpec expanded = spec;
    expanded.params = point.params;
    std::string params;
    for (std::size_t a = 0; a < point.params.size(); ++a) {
      params += (a > 0 ? "," : "") + point.params[a].first + "=" + point.params[a].second;
    }
    expanded.id = axes.empty() ? base_id : base_id + "[" + params + "]";
    SHADECHECK_RETURN_IF_ERROR(ReadCase(in, point.overrides, &expanded));
    cases.push_back(std::move(expanded));
  }
  return cases;
}

std::filesystem::path GoldenImagePath(const CaseSpec& spec) {
  std::filesystem::path file = spec.path;
  std::string name = file.stem().string();
  const std::size_t bracket = spec.id.find('[');
  if (bracket != std::string::npos) name += spec.id.substr(bracket);
  return file.parent_path() / (name + ".golden.exr");
}

std::set<std::string, std::less<>> InformationalIds(const std::vector<CaseSpec>& cases) {
  std::set<std::string, std::less<>> ids;
  for (const CaseSpec& spec : cases) {
    if (spec.informational) ids.insert(spec.id);
  }
  return ids;
}

Result<std::vector<CaseSpec>> LoadCases(
    const std::filesystem::path& dir,
    const std::map<std::string, ShaderBinding, std::less<>>& bindings) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return Fail(dir.string() + ": no such folder");
  std::vector<std::filesystem::path> files;
  for (std::filesystem::recursive_directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    // The rubric beside the cases (`shadecheck grade`, docs/grading.md) is not a case file.
    if (it->path() == dir / kRubricFile) continue;
    // The expectations file sits beside the cases but is not one (harness/cases/expectations.h).
    if (it->path() == dir / kExpectationsFileName) continue;
    auto toml = IsTomlFile(*it);
    if (!toml) return std::unexpected(toml.error());
    if (*toml) files.push_back(it->path());
  }
  if (ec) return Fail(dir.string() + ": cannot list folder: " + ec.message());
  std::sort(files.begin(), files.end());

  std::vector<CaseSpec> cases;
  std::map<std::string, std::string, std::less<>> file_of_id;
  for (const std::filesystem::path& file : files) {
    auto loaded = LoadCaseFile(file, dir, bindings);
    if (!loaded) return std::unexpected(loaded.error());
    for (CaseSpec& spec : *loaded) {
      const auto [it, inserted] = file_of_id.emplace(spec.id, spec.path);
      if (!inserted) {
        return Fail(
            At(spec.where, "case id " + Quote(spec.id) + " is also the id of " + it->second));
      }
      cases.push_back(std::move(spec));
    }
  }
  std::stable_sort(cases.begin(), cases.end(), [](const CaseSpec& a, const CaseSpec& b) {
    return BaseId(a.id) < BaseId(b.id);
  });
  return cases;
}

}  // namespace shadecheck
