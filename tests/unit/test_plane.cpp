// Planes for mirrors: a flat mesh's plane, moved by transforms, and the reflection about it.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "scene/plane.h"
#include "scene/shapes.h"

namespace shadelab {
namespace {

TEST(Plane, OfAFlatMeshFacesAlongItsNormals) {
  auto plane = meshPlane(createPlane({.halfSize = 3.0f, .subdivisions = 4}));
  ASSERT_TRUE(plane) << plane.error().message;
  EXPECT_LT(glm::distance(plane->normal, glm::vec3(0, 1, 0)), 1e-6f);
  EXPECT_NEAR(plane->offset, 0.0f, 1e-6f);

  Mesh moved = createPlane();
  glm::mat4 m = glm::translate(glm::mat4(1.0f), {0, 0, -2}) *
                glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {1, 0, 0});
  transformMesh(moved, m);
  auto wall = meshPlane(moved);
  ASSERT_TRUE(wall);
  EXPECT_LT(glm::distance(wall->normal, glm::vec3(0, 0, 1)), 1e-5f);
  EXPECT_NEAR(wall->offset, -2.0f, 1e-5f);
  // The same plane from transforming the flat one.
  Plane t = transformPlane(*plane, m);
  EXPECT_LT(glm::distance(t.normal, wall->normal), 1e-5f);
  EXPECT_NEAR(t.offset, wall->offset, 1e-5f);
}

TEST(Plane, NonUniformScaleKeepsTheNormalPerpendicular) {
  Plane tilted{.normal = glm::normalize(glm::vec3(1, 1, 0)), .offset = 1.0f};
  glm::mat4 m = glm::scale(glm::mat4(1.0f), {3, 1, 1});
  Plane t = transformPlane(tilted, m);
  // Points on the plane, moved, stay on the moved plane.
  for (glm::vec3 p : {glm::vec3(0.7071f, 0.7071f, 0), glm::vec3(1.4142f, 0, 5)}) {
    ASSERT_NEAR(tilted.signedDistance(p), 0.0f, 1e-4f);
    EXPECT_NEAR(t.signedDistance(glm::vec3(m * glm::vec4(p, 1))), 0.0f, 1e-4f);
  }
}

TEST(Plane, CurvedOrEmptyMeshesAreNotMirrors) {
  auto sphere = meshPlane(createSphere());
  ASSERT_FALSE(sphere);
  EXPECT_NE(sphere.error().message.find("must be flat"), std::string::npos);
  EXPECT_FALSE(meshPlane(Mesh{}));
}

// Slide 40's mirrored copy: a reflection is its own inverse, flips handedness, fixes the plane
// and moves every point straight through it to the same distance behind.
TEST(Plane, ReflectionMatrix) {
  Plane p{.normal = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)), .offset = 0.7f};
  glm::mat4 r = reflectionMatrix(p);
  glm::mat4 rr = r * r;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(rr[c][k], c == k ? 1.0f : 0.0f, 1e-5f);
  EXPECT_NEAR(glm::determinant(glm::mat3(r)), -1.0f, 1e-5f);
  for (glm::vec3 x : {glm::vec3(1, 2, 3), glm::vec3(-4, 0.5f, 2), glm::vec3(0)}) {
    glm::vec3 y = glm::vec3(r * glm::vec4(x, 1));
    EXPECT_NEAR(p.signedDistance(y), -p.signedDistance(x), 1e-5f);
    EXPECT_LT(glm::length(glm::cross(y - x, p.normal)), 1e-4f);
  }
  glm::vec3 on = p.normal * p.offset;
  EXPECT_LT(glm::distance(glm::vec3(r * glm::vec4(on, 1)), on), 1e-6f);
}

}  // namespace
}  // namespace shadelab
