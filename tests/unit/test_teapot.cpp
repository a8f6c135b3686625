// Newell's teapot: 32 patches, no NaN, unit outward normals, expected bounds, closed where it is.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/teapot.h"
#include "scene/teapot_data.h"
#include "unit/mesh_checks.h"

namespace shadelab {
namespace {

TEST(Teapot, HasNewellsPatches) {
  EXPECT_EQ(teapot_data::kPatchCount, 32);
  EXPECT_EQ(teapot_data::kVertexCount, 306);
  for (const auto& patch : teapot_data::kPatches)
    for (unsigned short index : patch) EXPECT_LT(index, teapot_data::kVertexCount);
  const int n = 8;
  Mesh m = createTeapot({.subdivisions = n});
  EXPECT_EQ(m.vertexCount(), size_t(32 * (n + 1) * (n + 1)));  // each patch keeps its own grid
}

TEST(Teapot, IsWellFormedWithoutNaN) {
  test::expectWellFormed(createTeapot(), "teapot");
}

TEST(Teapot, HasTheExpectedBounds) {
  Bounds b = computeBounds(createTeapot({.subdivisions = 24}));
  EXPECT_NEAR(b.min.y, 0.0f, 1e-5f);   // the bottom's pole
  EXPECT_NEAR(b.max.y, 3.15f, 1e-5f);  // the knob's pole
  EXPECT_NEAR(b.min.z, -2.0f, 1e-4f);  // the body's widest ring is a patch edge: radius 2
  EXPECT_NEAR(b.max.z, 2.0f, 1e-4f);
  EXPECT_NEAR(b.min.x, -3.0f, 1e-4f);  // the handle's outer edge
  EXPECT_NEAR(b.max.x, 3.43f, 0.05f);  // spout tip
}

TEST(Teapot, NormalsPointOutOfTheBody) {
  Mesh m = createTeapot();
  // Patches 4-11 are the body, which is convex around the y axis; 28-31 the bottom.
  const size_t perPatch = m.vertexCount() / 32;
  for (size_t i = 4 * perPatch; i < 12 * perPatch; ++i) {
    glm::vec3 radial(m.positions[i].x, 0.0f, m.positions[i].z);
    EXPECT_GT(glm::dot(m.normals[i], radial), 0.0f) << "body vertex " << i;
  }
  for (size_t i = 28 * perPatch; i < 32 * perPatch; ++i) {
    glm::vec3 p = m.positions[i];
    if (glm::length(glm::vec2(p.x, p.z)) < 1.3f) {  // the bottom's rim turns up to meet the body
      EXPECT_LT(m.normals[i].y, 0.0f) << "bottom " << i;
    }
  }
  // The poles get the limit normal: straight up at the knob, straight down under the bottom.
  for (size_t i = 0; i < m.vertexCount(); ++i) {
    if (glm::length(glm::vec2(m.positions[i].x, m.positions[i].z)) > 1e-6f) continue;
    EXPECT_GT(std::abs(m.normals[i].y), 0.999f) << "pole vertex " << i;
  }
}

// Newell's teapot is closed except where the real one is open: the body's rim, the lid's edge
// (the lid sits inside the rim), both ends of the handle and of the spout (they pierce the body,
// and the spout is hollow). Every other edge, the seams between patches included, has two faces.
TEST(Teapot, IsWatertightWhereNewellsTeapotIs) {
  Mesh m = createTeapot({.subdivisions = 10});
  std::vector<glm::vec3> welded;
  auto edges = test::weldedEdges(m, 1e-4f, welded);
  auto onKnownOpening = [](glm::vec3 p) {
    float r = glm::length(glm::vec2(p.x, p.z));
    // Bezier circles are round to within about 0.3%.
    bool rimOrLid =
        std::abs(p.y - 2.4f) < 1e-3f && (std::abs(r - 1.4f) < 0.01f || std::abs(r - 1.3f) < 0.01f);
    bool handleTop = p.x > -1.61f && p.x < -1.49f && p.y > 2.0f && p.y < 2.26f;
    bool handleBottom = p.x > -2.01f && p.x < -1.89f && p.y > 0.59f && p.y < 0.91f;
    bool spoutBase = std::abs(p.x - 1.7f) < 1e-3f;
    bool spoutTip = std::abs(p.y - 2.4f) < 1e-3f && p.x > 2.79f && p.x < 3.21f;
    return rimOrLid || handleTop || handleBottom || spoutBase || spoutTip;
  };
  int open = 0, nonManifold = 0, unexpected = 0;
  for (auto& [edge, count] : edges) {
    if (count > 2) ++nonManifold;
    if (count != 1) continue;
    ++open;
    if (!onKnownOpening(welded[edge.first]) || !onKnownOpening(welded[edge.second])) {
      glm::vec3 a = welded[edge.first], b = welded[edge.second];
      if (++unexpected <= 5)
        ADD_FAILURE() << "open edge (" << a.x << ", " << a.y << ", " << a.z << ") - (" << b.x
                      << ", " << b.y << ", " << b.z << ")";
    }
  }
  EXPECT_EQ(nonManifold, 0);
  EXPECT_EQ(unexpected, 0) << "open edges away from the rim, lid, handle and spout ends";
  // Six open loops, 10 segments per patch edge: rim and lid 4 patches around, each end of the
  // handle and spout 2.
  EXPECT_EQ(open, (4 + 4 + 2 + 2 + 2 + 2) * 10);
}

}  // namespace
}  // namespace shadelab
