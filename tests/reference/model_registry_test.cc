#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "reference/model.h"

namespace shadecheck::reference {
namespace {

TEST(ModelRegistryTest, ModelNamesAreSorted) {
  EXPECT_EQ(ModelNames(), (std::vector<std::string_view>{"ambient", "directional"}));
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

TEST(ModelRegistryTest, UnknownModelIsAnErrorListingTheKnownNames) {
  const auto model = MakeModel("phong", ValueMap{});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "unknown reference model 'phong' (known: ambient, directional)");
}

}  // namespace
}  // namespace shadecheck::reference
