#include "harness/cli/dump_command.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "harness/cases/binding.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/runner/case_reference.h"
#include "reference/rasterizer.h"

namespace shadecheck {
namespace {

using Json = nlohmann::ordered_json;

// A probe's band must be at most this wide on every channel: a wider band (a sharp highlight,
// an ill-conditioned pow) has no single expected value for a fixed-tolerance probe.
constexpr float kMaxProbeBand = 1.0f / 1024.0f;

// The values of `value` as the shader_test `uniform` command takes them (GL's column order).
Json Components(const Value& value) {
  Json out = Json::array();
  for (int i = 0; i < ComponentCount(value.type); ++i) out.push_back(value.v[i]);
  return out;
}

// Why a case cannot be written as one shader_test draw, or empty.
std::string Unsupported(const CaseSpec& spec) {
  if (spec.scene.objects.size() != 1) return "more than one object";
  if (spec.scene.depth_test) return "depth test";
  if (spec.scene.provoking_vertex == ProvokingVertex::kFirst) return "first provoking vertex";
  return "";
}

Result<Json> DumpCase(const Suite& suite, const CaseSpec& spec, const Compiler& compiler,
                      int probes) {
  if (spec.golden) return Fail("error: " + spec.id + " is a golden case: it has no reference");
  Json out;
  out["id"] = spec.id;
  out["shader"] = spec.shader;
  const ShaderBinding& binding = suite.bindings.at(spec.shader);
  auto vertex = ReadStage(FindSource(suite, binding, binding.vertex_file).string());
  if (!vertex) return std::unexpected(vertex.error());
  auto fragment = ReadStage(FindSource(suite, binding, binding.fragment_file).string());
  if (!fragment) return std::unexpected(fragment.error());
  out["vertex_source"] = vertex->text;
  out["fragment_source"] = fragment->text;
  const std::string unsupported = Unsupported(spec);
  out["unsupported"] = unsupported;
  if (!unsupported.empty()) return out;

  auto compiled = compiler.Compile(*vertex, *fragment);
  if (!compiled) return std::unexpected(compiled.error());
  // The draw `run` judges the case by, effects included. The program is the binding's own
  // shader, so its initialisers are the ones the cases test.
  const ShaderInterface& interface = compiled->interface;
  const auto attributes = BindAttributes(binding, interface);
  if (!attributes) return std::unexpected(attributes.error());
  auto built = BuildCaseReference(binding, interface, spec);
  if (!built) return std::unexpected(built.error());
  auto drawn = DrawCaseReference(*built, spec);
  if (!drawn) return std::unexpected(drawn.error());
  const reference::ReferenceImage& image = *drawn;
  const Scene& scene = spec.scene;
  const Mesh& mesh = built->meshes.front();

  out["width"] = scene.width;
  out["height"] = scene.height;
  out["clear_color"] = {scene.clear_color.r, scene.clear_color.g, scene.clear_color.b,
                        scene.clear_color.a};
  Json program_uniforms = Json::array();
  for (const auto& [name, value] : built->program_uniforms.front()) {
    program_uniforms.push_back({{"name", name},
                                {"type", std::string(TypeName(value.type))},
                                {"values", Components(value)}});
  }
  out["uniforms"] = std::move(program_uniforms);
  Json attribute_list = Json::array();
  for (std::size_t i = 0; i < attributes->size(); ++i) {
    attribute_list.push_back({{"name", interface.inputs[i].name},
                              {"attribute", AttributeName((*attributes)[i].attribute)}});
  }
  out["attributes"] = std::move(attribute_list);
  // GL_TRIANGLES without indices: the vertices in index order.
  Json vertices = Json::array();
  for (std::uint32_t index : mesh.indices) {
    const Vertex& v = mesh.vertices[index];
    vertices.push_back({{"position", {v.position.x, v.position.y, v.position.z, v.position.w}},
                        {"normal", {v.normal.x, v.normal.y, v.normal.z}},
                        {"color", {v.color.r, v.color.g, v.color.b, v.color.a}}});
  }
  out["vertices"] = std::move(vertices);

  // Probes on an n x n grid of the image, each moved to the next pixel whose band is decided.
  Json probe_list = Json::array();
  const int n = std::max(1, static_cast<int>(std::lround(std::sqrt(std::max(probes, 1)))));
  const std::size_t pixels = static_cast<std::size_t>(scene.width) * scene.height;
  for (int gy = 0; gy < n; ++gy) {
    for (int gx = 0; gx < n; ++gx) {
      const int x0 = (2 * gx + 1) * scene.width / (2 * n);
      const int y0 = (2 * gy + 1) * scene.height / (2 * n);
      for (std::size_t step = 0; step < pixels; ++step) {
        const std::size_t i = (static_cast<std::size_t>(y0) * scene.width + x0 + step) % pixels;
        const reference::PixelBand& band = image.bands[i];
        bool narrow = image.coverage[i] != reference::Coverage::kUncertain && !band.undefined &&
                      !band.ambiguous && !band.may_be_nan;
        for (int c = 0; c < 4 && narrow; ++c) narrow = band.hi[c] - band.lo[c] <= kMaxProbeBand;
        if (!narrow) continue;
        const glm::dvec4 rgba = image.rgba[i];
        probe_list.push_back({{"x", static_cast<int>(i % scene.width)},
                              {"y", static_cast<int>(i / scene.width)},
                              {"rgba", {rgba.r, rgba.g, rgba.b, rgba.a}}});
        break;
      }
    }
  }
  out["probes"] = std::move(probe_list);
  return out;
}

}  // namespace

void AddDumpCommand(CLI::App& app, DumpArgs& args) {
  CLI::App* dump = app.add_subcommand("dump", "");  // hidden: bench/piglit/README.md
  dump->group("");
  dump->add_option("case_ids", args.case_ids, "Case ids")->required();
  AddSuiteOptions(*dump, args.suite);
  dump->add_option("--probes", args.probes, "Probe pixels per case")->check(CLI::Range(1, 4096));
}

int RunDumpCommand(const DumpArgs& args) {
  auto suite = LoadSuite(WithSuiteVariable(args.suite), {});
  if (!suite) return PrintError(suite.error());
  const Compiler compiler;
  for (const std::string& id : args.case_ids) {
    const auto found = std::find_if(suite->cases.begin(), suite->cases.end(),
                                    [&id](const CaseSpec& spec) { return spec.id == id; });
    if (found == suite->cases.end()) return PrintError(Error{"error: no case '" + id + "'"});
    auto dumped = DumpCase(*suite, *found, compiler, args.probes);
    if (!dumped) return PrintError(dumped.error());
    std::cout << dumped->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  }
  return kExitPass;
}

}  // namespace shadecheck
