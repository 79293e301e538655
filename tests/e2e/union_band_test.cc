// An ambiguous pixel's band is the union of its branches' bands, not their hull (docs/numerics.md):
// at the terminator, where `diffuse == 0.0` may go either way, a shader whose specular is half of
// either branch's lies strictly between them, which no conforming GPU produces, and fails; the
// lecture's shader, in one branch or the other at each pixel, passes.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Quote;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
/// Every pixel of it is ambiguous: the light lies in the quad's plane.
constexpr std::string_view kTerminator = "point/hard/terminator";

testing::Outcome RunTerminator(const TempFolder& scratch, const fs::path& shaders) {
  return testing::RunShadecheck(scratch.root(), "run --filter '" + std::string(kTerminator) +
                                                    "' --shaders " + Quote(shaders.string()) +
                                                    " --report-dir " +
                                                    Quote((scratch.root() / "report").string()));
}

TEST(UnionBand, TheLecturesShaderPassesAtTheTerminator) {
  const TempFolder scratch;
  const testing::Outcome o = RunTerminator(scratch, kProject / "shaders");
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_THAT(o.out, HasSubstr("PASS"));
}

TEST(UnionBand, HalfTheSpecularLiesBetweenTheBranchesAndFails) {
  const TempFolder scratch;
  std::string frag = Slurp(kProject / "shaders" / "point.frag");
  const std::string from = "specular = pow(specular, Shininess) * Strength;";
  const std::size_t at = frag.find(from);
  ASSERT_NE(at, std::string::npos);
  frag.replace(at, from.size(), "specular = 0.5 * pow(specular, Shininess) * Strength;");
  // Half the specular where diffuse is 0 too: the gate's branches are 0 and the full specular.
  const std::string gate = "specular = 0.0;";
  const std::size_t gated = frag.find(gate);
  ASSERT_NE(gated, std::string::npos);
  frag.replace(gated, gate.size(), "specular = 0.5 * pow(specular, Shininess) * Strength;");
  scratch.Write("shaders/point.frag", frag);
  fs::copy_file(kProject / "shaders" / "point.vert", scratch.root() / "shaders" / "point.vert");
  const testing::Outcome o = RunTerminator(scratch, scratch.root() / "shaders");
  EXPECT_EQ(o.exit_code, 1) << o.out << o.err;
  EXPECT_THAT(o.out, HasSubstr("FAIL"));
}

TEST(UnionBand, ExplainShowsBothBranchesAtAnAmbiguousPixel) {
  const TempFolder scratch;
  const testing::Outcome o = testing::RunShadecheck(
      scratch.root(), "explain '" + std::string(kTerminator) + "' --pixel 32,32");
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_THAT(o.out, HasSubstr("the band is the union of 2 branch combinations"));
  EXPECT_THAT(o.out, HasSubstr("comparison 1 true:"));
  EXPECT_THAT(o.out, HasSubstr("comparison 1 false:"));
  EXPECT_THAT(o.out, HasSubstr("pixel verdict: inside the union"));
}

}  // namespace
}  // namespace shadecheck
