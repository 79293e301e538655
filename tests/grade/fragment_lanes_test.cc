// The composed models' fragment stage over several pixels at once (ShaderModel::FragmentLanes,
// reference/lanes.h) against their one-pixel Fragment(): every lecture case's models, each also
// with every altered term of the feedback it takes, give the same doubles bit for bit at the
// case's own vertex varyings, at points across its triangles, and at inputs no draw gives (zero,
// negative, huge, infinite and NaN varyings), in every lane position.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness/cases/case_file.h"
#include "harness/grade/formulas.h"
#include "harness/runner/case_reference.h"
#include "reference/lanes.h"
#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

/// Points to shade for `model` on `mesh`, varying_count() values each: its vertices' varyings,
/// random points of its triangles (perspective or not, the weights are convex either way), and
/// some of those with one component replaced by a value no draw gives.
std::vector<double> PointsOf(const reference::ShaderModel& model, const Mesh& mesh,
                             std::mt19937& random) {
  const std::size_t count = model.varyings().size();
  std::vector<double> at_vertices(mesh.vertices.size() * count);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    model.Vertex(mesh.vertices[v], at_vertices.data() + v * count);
  }
  std::vector<double> points;
  constexpr std::size_t kVertices = 24;
  for (std::size_t v = 0; v < std::min(kVertices, mesh.vertices.size()); ++v) {
    points.insert(points.end(), at_vertices.begin() + static_cast<std::ptrdiff_t>(v * count),
                  at_vertices.begin() + static_cast<std::ptrdiff_t>((v + 1) * count));
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> triangle(0, mesh.indices.size() / 3 - 1);
  constexpr int kInside = 40;
  for (int i = 0; i < kInside; ++i) {
    const std::size_t t = triangle(random);
    double w[3] = {unit(random), unit(random), unit(random)};
    const double sum = w[0] + w[1] + w[2];
    for (std::size_t k = 0; k < count; ++k) {
      double value = 0;
      for (int corner = 0; corner < 3; ++corner) {
        value += w[corner] / sum * at_vertices[mesh.indices[3 * t + corner] * count + k];
      }
      points.push_back(value);
    }
  }
  const double kHostile[] = {0.0, -0.0, -1.0, 1e300, -1e300, INFINITY, -INFINITY, NAN};
  const std::size_t inside = points.size() / count;
  for (const double odd : kHostile) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t from = (k * 7) % inside;
      const std::size_t at = points.size();
      points.insert(points.end(), points.begin() + static_cast<std::ptrdiff_t>(from * count),
                    points.begin() + static_cast<std::ptrdiff_t>((from + 1) * count));
      points[at + k] = odd;
    }
  }
  // Every component zero: a zero normal and light vector, normalize(0).
  points.insert(points.end(), count, 0.0);
  return points;
}

/// Whether `a` and `b` hold the same doubles, a NaN matching any NaN (IEEE leaves a NaN's sign
/// and payload open, and the compiler orders an operation's operands as it likes: where both
/// are NaN, which one comes out differs; nothing reads a NaN's sign).
bool Same(const glm::dvec4& a, const glm::dvec4& b) {
  for (int c = 0; c < 4; ++c) {
    if (std::isnan(a[c]) && std::isnan(b[c])) continue;
    if (std::memcmp(&a[c], &b[c], sizeof(double)) != 0) return false;
  }
  return true;
}

/// The first point where FragmentLanes and Fragment differ, described; empty if none. The
/// points go through FragmentLanes from each start in the first lanes, so that each one is
/// evaluated in every lane position and in a last, partial pass.
std::string FirstDifference(const reference::ShaderModel& model,
                            const std::vector<double>& points) {
  const std::size_t count = model.varyings().size();
  const std::size_t n = points.size() / count;
  std::vector<glm::dvec4> lanes(n);
  for (std::size_t start = 0; start < reference::kLanes && start < n; ++start) {
    model.FragmentLanes(points.data() + start * count, count, n - start, lanes.data());
    for (std::size_t i = start; i < n; ++i) {
      const glm::dvec4 one = model.Fragment(points.data() + i * count);
      if (!Same(one, lanes[i - start])) {
        return "point " + std::to_string(i) + " from start " + std::to_string(start) + ": (" +
               std::to_string(one.r) + ", " + std::to_string(one.g) + ", " + std::to_string(one.b) +
               ", " + std::to_string(one.a) + ") against (" + std::to_string(lanes[i - start].r) +
               ", " + std::to_string(lanes[i - start].g) + ", " +
               std::to_string(lanes[i - start].b) + ", " + std::to_string(lanes[i - start].a) + ")";
      }
    }
  }
  return "";
}

TEST(FragmentLanes, EveryCaseAndFormulaGivesFragmentsDoublesBitForBit) {
  auto bindings = LoadBindings(kProject / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCases(kProject / "cases", *bindings);
  ASSERT_TRUE(cases) << cases.error().message;
  std::mt19937 random(2026);
  int lecture = 0, fixed = 0;
  for (const CaseSpec& spec : *cases) {
    if (spec.golden) continue;
    SCOPED_TRACE(spec.id);
    const ShaderBinding& binding = bindings->at(spec.shader);
    auto program = testing::BindingProgram(binding);
    ASSERT_TRUE(program) << program.error().message;
    for (const CaseFormula& formula : FormulasFor(spec, binding, DefaultFormulas())) {
      auto built = BuildCaseReference(binding, (*program)->interface, formula.spec);
      ASSERT_TRUE(built) << built.error().message;
      for (std::size_t i = 0; i < built->models.size(); ++i) {
        SCOPED_TRACE(formula.name);
        const std::vector<double> points = PointsOf(*built->models[i], built->meshes[i], random);
        EXPECT_EQ(FirstDifference(*built->models[i], points), "");
        ++(formula.name == kAsWrittenFormula ? lecture : fixed);
      }
    }
  }
  EXPECT_GE(lecture, 300);
  EXPECT_GE(fixed, 100);
}

}  // namespace
}  // namespace shadecheck
