// Procedural shapes: well formed, outward, closed where they should be.
#include <gtest/gtest.h>

#include "scene/shapes.h"
#include "unit/mesh_checks.h"

namespace shadelab {
namespace {

TEST(Shapes, AreWellFormedAndFaceOutward) {
  test::expectWellFormed(createPlane({.halfSize = 2.0f, .subdivisions = 3}), "plane");
  test::expectWellFormed(createSphere(), "sphere");
  test::expectWellFormed(createCube(), "cube");
  test::expectWellFormed(createTorus(), "torus");
}

TEST(Shapes, NormalsPointAwayFromTheCenter) {
  for (const Mesh& m : {createSphere(), createCube()})
    for (size_t i = 0; i < m.positions.size(); ++i)
      EXPECT_GT(glm::dot(m.normals[i], m.positions[i]), 0.0f);
  Mesh plane = createPlane();
  for (glm::vec3 n : plane.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

TEST(Shapes, ClosedShapesAreWatertight) {
  for (auto [name, mesh] : {std::pair{"sphere", createSphere()}, std::pair{"cube", createCube()},
                            std::pair{"torus", createTorus()}}) {
    std::vector<glm::vec3> welded;
    auto edges = test::weldedEdges(mesh, 1e-5f, welded);
    int open = 0;
    for (auto& [edge, count] : edges) open += count != 2;
    EXPECT_EQ(open, 0) << name;
  }
}

TEST(Shapes, BoundsMatchTheirDescriptions) {
  Bounds s = computeBounds(createSphere({.radius = 2.0f}));
  EXPECT_NEAR(s.max.y, 2.0f, 1e-5f);
  EXPECT_NEAR(s.min.y, -2.0f, 1e-5f);
  Bounds t = computeBounds(createTorus({.majorRadius = 1.0f, .minorRadius = 0.25f}));
  EXPECT_NEAR(t.max.y, 0.25f, 1e-5f);
  EXPECT_NEAR(t.max.z, 1.25f, 1e-5f);
  Bounds p = computeBounds(createPlane({.halfSize = 3.0f}));
  EXPECT_EQ(p.min, glm::vec3(-3, 0, -3));
  EXPECT_EQ(p.max, glm::vec3(3, 0, 3));
}

TEST(Mesh, TransformKeepsNormalsUnitAndFlipsWindingWhenMirrored) {
  Mesh cube = createCube();
  Mesh mirrored = cube;
  transformMesh(mirrored, glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 2, 0, 0),
                                    glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1)));
  test::expectWellFormed(mirrored, "mirrored, stretched cube");
}

TEST(Mesh, ComputedNormalsMatchAnalyticOnes) {
  Mesh sphere = createSphere({.slices = 64, .stacks = 32});
  Mesh recomputed = sphere;
  computeNormals(recomputed);
  for (size_t i = 0; i < sphere.normals.size(); ++i)
    if (std::abs(sphere.positions[i].y) < 0.99f) {  // the poles' seam vertices average differently
      EXPECT_GT(glm::dot(sphere.normals[i], recomputed.normals[i]), 0.99f) << i;
    }
}

}  // namespace
}  // namespace shadelab
