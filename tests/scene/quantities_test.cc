#include "harness/scene/quantities.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

Scene OneQuadScene() {
  Scene scene;
  scene.objects.push_back(Object{});
  scene.lights.push_back(Light{});
  return scene;
}

TEST(Quantities, CatalogueIsSortedAndFindable) {
  const auto& catalogue = QuantityCatalogue();
  for (size_t i = 1; i < catalogue.size(); ++i) EXPECT_LT(catalogue[i - 1].name, catalogue[i].name);
  ASSERT_NE(FindQuantity("normal_matrix"), nullptr);
  EXPECT_EQ(FindQuantity("normal_matrix")->type, ValueType::kMat3);
  EXPECT_EQ(FindQuantity("no_such_quantity"), nullptr);
}

TEST(Quantities, EveryComputedQuantityIsCatalogued) {
  const Scene scene = OneQuadScene();
  for (const auto& [name, value] : ComputeQuantities(scene, scene.objects[0])) {
    const QuantityInfo* info = FindQuantity(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_EQ(info->type, value.type) << name;
  }
}

TEST(Quantities, NormalMatrixIsInverseTransposeUnderNonUniformScale) {
  Scene scene = OneQuadScene();
  scene.objects[0].model.scale = {1.0, 3.0, 1.0};
  const ValueMap q = ComputeQuantities(scene, scene.objects[0]);
  // The camera looks down -z from +z with +y up: view is a translation, so the normal matrix
  // is diag(1, 1/3, 1).
  const glm::dmat3 n = q.at("normal_matrix").AsMat3();
  EXPECT_NEAR(n[0][0], 1.0, 1e-12);
  EXPECT_NEAR(n[1][1], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(n[2][2], 1.0, 1e-12);
  EXPECT_NEAR(n[0][1], 0.0, 1e-12);
}

TEST(Quantities, LightDirectionIsInEyeSpace) {
  Scene scene = OneQuadScene();
  // Camera on +x looking at the origin: world +x is eye +z.
  scene.camera.eye = {3.0, 0.0, 0.0};
  scene.lights[0].direction = {1.0, 0.0, 0.0};
  const ValueMap q = ComputeQuantities(scene, scene.objects[0]);
  const glm::dvec3 l = q.at("light.direction_eye").AsVec3();
  EXPECT_NEAR(l.x, 0.0, 1e-12);
  EXPECT_NEAR(l.y, 0.0, 1e-12);
  EXPECT_NEAR(l.z, 1.0, 1e-12);
  // Light along the view direction: the half vector is the same direction.
  EXPECT_NEAR(q.at("light.half_vector_eye").AsVec3().z, 1.0, 1e-12);
}

TEST(Quantities, HalfVectorBisectsLightAndEye) {
  Scene scene = OneQuadScene();
  scene.lights[0].direction = {0.0, 1.0, 0.0};
  const ValueMap q = ComputeQuantities(scene, scene.objects[0]);
  const glm::dvec3 h = q.at("light.half_vector_eye").AsVec3();
  EXPECT_NEAR(h.y, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(h.z, std::sqrt(0.5), 1e-12);
}

TEST(Quantities, NoLightMeansABlackLight) {
  Scene scene = OneQuadScene();
  scene.lights.clear();
  const ValueMap q = ComputeQuantities(scene, scene.objects[0]);
  EXPECT_EQ(q.at("light.color").AsVec3(), glm::dvec3(0.0));
  EXPECT_EQ(q.at("light.constant_attenuation").v[0], 1.0);
  EXPECT_EQ(q.count("light.direction_eye"), 1u);
}

TEST(Quantities, FogEnabledFollowsTheScene) {
  Scene scene = OneQuadScene();
  EXPECT_EQ(ComputeQuantities(scene, scene.objects[0]).at("fog.enabled").v[0], 0);
  scene.fog = true;
  EXPECT_EQ(ComputeQuantities(scene, scene.objects[0]).at("fog.enabled").v[0], 1);
}

TEST(Quantities, MvpMapsTheQuadCornerToClipSpace) {
  Scene scene = OneQuadScene();
  scene.width = 100;
  scene.height = 50;  // aspect 2
  scene.camera.half_height = 1.0;
  const ValueMap q = ComputeQuantities(scene, scene.objects[0]);
  const glm::dvec4 clip = q.at("mvp").AsMat4() * glm::dvec4(1.0, 1.0, 0.0, 1.0);
  EXPECT_NEAR(clip.x / clip.w, 0.5, 1e-12);  // x spans [-2, 2] in world units
  EXPECT_NEAR(clip.y / clip.w, 1.0, 1e-12);
}

}  // namespace
}  // namespace shadecheck
