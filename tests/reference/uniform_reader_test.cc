#include "reference/uniform_reader.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::reference {
namespace {

TEST(UniformReaderTest, ReadsAUniformByNameAndType) {
  const ValueMap uniforms = {{"LightColor", Value::Vec3({0.25, 0.5, 0.75})}};
  UniformReader in("directional", uniforms);
  EXPECT_EQ(in.Vec3("LightColor"), glm::dvec3(0.25, 0.5, 0.75));
  EXPECT_FALSE(in.error());
}

TEST(UniformReaderTest, ReadsMatricesColumnMajor) {
  glm::dmat3 m(1.0);
  m[2][0] = 5.0;  // column 2, row 0
  const ValueMap uniforms = {{"NormalMatrix", Value::Mat3(m)}};
  UniformReader in("directional", uniforms);
  EXPECT_EQ(in.Mat3("NormalMatrix")[2][0], 5.0);
}

TEST(UniformReaderTest, MissingUniformIsAnErrorAndReadsAsZero) {
  const ValueMap uniforms;
  UniformReader in("directional", uniforms);
  EXPECT_EQ(in.Float("Shininess"), 0.0);
  ASSERT_TRUE(in.error());
  EXPECT_EQ(in.error()->message, "reference model 'directional' needs uniform 'Shininess' (float)");
}

TEST(UniformReaderTest, UniformOfTheWrongTypeIsAnError) {
  const ValueMap uniforms = {{"Shininess", Value::Int(16)}};
  UniformReader in("directional", uniforms);
  in.Float("Shininess");
  ASSERT_TRUE(in.error());
  EXPECT_EQ(in.error()->message, "reference model 'directional' needs uniform 'Shininess' (float)");
}

TEST(UniformReaderTest, KeepsTheFirstError) {
  const ValueMap uniforms;
  UniformReader in("ambient", uniforms);
  in.Mat4("MVPMatrix");
  in.Vec4("Ambient");
  ASSERT_TRUE(in.error());
  EXPECT_EQ(in.error()->message, "reference model 'ambient' needs uniform 'MVPMatrix' (mat4)");
}

TEST(UniformReaderTest, ReadsAnInt) {
  const ValueMap uniforms = {{"enable_fog", Value::Int(1)}};
  UniformReader in("fog", uniforms);
  EXPECT_EQ(in.Int("enable_fog"), 1);
  EXPECT_FALSE(in.error());
}

TEST(UniformReaderTest, FloatForAnIntIsAnError) {
  const ValueMap uniforms = {{"enable_fog", Value::Float(1.0)}};
  UniformReader in("fog", uniforms);
  EXPECT_EQ(in.Int("enable_fog"), 0);
  ASSERT_TRUE(in.error());
  EXPECT_EQ(in.error()->message, "reference model 'fog' needs uniform 'enable_fog' (int)");
}

}  // namespace
}  // namespace shadecheck::reference
