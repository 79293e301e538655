#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "reference/model.h"

namespace shadecheck::reference {
namespace {

TEST(ModelRegistryTest, ModelNamesAreSorted) {
  EXPECT_EQ(ModelNames(),
            (std::vector<std::string_view>{"ambient", "directional", "flat", "fog", "gouraud",
                                           "phong", "point", "point_vertex", "smooth", "spot"}));
}

TEST(ModelRegistryTest, MakeModelBuildsTheModelOfThatName) {
  const ValueMap uniforms = {
      {"MVPMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"Ambient", Value::Vec4(glm::dvec4(1.0))},
  };
  const auto model = MakeModel("ambient", uniforms);
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_EQ((*model)->name(), "ambient");
}

TEST(ModelRegistryTest, MakeModelPassesOnTheModelsError) {
  const auto model = MakeModel("ambient", ValueMap{});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'ambient' needs uniform 'MVPMatrix' (mat4)");
}

TEST(ModelRegistryTest, MakeModelPassesOnTheOptions) {
  const ValueMap uniforms = {
      {"MVPMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"Ambient", Value::Vec4(glm::dvec4(1.0))},
  };
  const auto model = MakeModel("ambient", uniforms, {{"renormalize_normal", "true"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'ambient' has no option 'renormalize_normal' (options: none)");
}

TEST(ModelRegistryTest, EveryNamedModelIsBuiltUnderItsName) {
  // Each model's own error names it, so an empty uniform map tells which model was built.
  for (const std::string_view name : ModelNames()) {
    const auto model = MakeModel(name, ValueMap{});
    ASSERT_FALSE(model) << name;
    EXPECT_TRUE(model.error().message.starts_with("reference model '" + std::string(name) +
                                                  "' needs uniform "))
        << model.error().message;
  }
}

TEST(ModelRegistryTest, UnknownModelIsAnErrorListingTheKnownNames) {
  const auto model = MakeModel("toon", ValueMap{});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "unknown reference model 'toon' (known: ambient, directional, flat, fog, gouraud, "
            "phong, point, point_vertex, smooth, spot)");
}

}  // namespace
}  // namespace shadecheck::reference
