// Tangent frames (MikkTSpace's definition): orthonormal, handed as the UVs are, split where UVs
// are mirrored, continuous across seams; and the fur's history of past poses.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "builtin/scene_spec.h"
#include "mesh_checks.h"
#include "scene/shapes.h"
#include "scene/teapot.h"

namespace shadelab {
namespace {

// The bitangent the shader builds, B = w cross(N, T), must run along dp/dv with v *up* the image
// (our UVs run down it), and w must be the sign of the triangle's UV area in those coordinates.
void expectHandedAsTheUvs(const Mesh& m, const char* what) {
  SCOPED_TRACE(what);
  int checked = 0;
  for (size_t f = 0; f < m.indices.size(); f += 3) {
    const uint32_t* i = &m.indices[f];
    glm::vec3 e1 = m.positions[i[1]] - m.positions[i[0]],
              e2 = m.positions[i[2]] - m.positions[i[0]];
    glm::vec2 d1 = m.uvs[i[1]] - m.uvs[i[0]], d2 = m.uvs[i[2]] - m.uvs[i[0]];
    d1.y = -d1.y;
    d2.y = -d2.y;
    float area = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(area) < 1e-9f) continue;
    glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) / area, dpdv = (e2 * d1.x - e1 * d2.x) / area;
    for (int k = 0; k < 3; ++k) {
      glm::vec4 t = m.tangents[i[k]];
      glm::vec3 n = m.normals[i[k]];
      ASSERT_EQ(t.w, area > 0 ? 1.0f : -1.0f) << "triangle " << f / 3;
      EXPECT_GT(glm::dot(glm::vec3(t), dpdu), 0.0f) << "triangle " << f / 3;
      EXPECT_GT(glm::dot(t.w * glm::cross(n, glm::vec3(t)), dpdv), 0.0f) << "triangle " << f / 3;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(Tangents, EveryShapeIsOrthonormalAndHandedAsItsUvs) {
  const std::pair<const char*, Mesh> meshes[] = {{"plane", createPlane({.subdivisions = 3})},
                                                 {"sphere", createSphere()},
                                                 {"cube", createCube()},
                                                 {"torus", createTorus()},
                                                 {"teapot", createTeapot({.subdivisions = 6})}};
  for (const auto& [name, mesh] : meshes) {
    test::expectWellFormed(mesh, name);  // unit, perpendicular to N, finite, w = +-1
    expectHandedAsTheUvs(mesh, name);
  }
}

TEST(Tangents, PlaneTangentIsDpDu) {
  Mesh plane = createPlane();
  for (glm::vec4 t : plane.tangents) {
    EXPECT_LT(glm::distance(glm::vec3(t), glm::vec3(1, 0, 0)), 1e-6f);
    EXPECT_EQ(t.w, 1.0f);  // v runs toward +z, down the image: up the image is -z = N x T
  }
}

// A strip of two quads whose UVs mirror at the middle (u: 0 -> 1 -> 0), as artists lay out a
// symmetric model: the middle vertices are shared, so they must be split, each half keeping its
// own tangent and handedness.
TEST(Tangents, MirroredUvsSplitTheSharedVertices) {
  Mesh m;
  for (int x = 0; x < 3; ++x)
    for (int z = 0; z < 2; ++z) {
      m.positions.push_back({float(x), 0.0f, float(z)});
      m.normals.push_back({0, 1, 0});
      m.uvs.push_back({x == 1 ? 1.0f : 0.0f, float(z)});
    }
  auto quad = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {  // counter-clockwise from +y
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
  };
  quad(0, 1, 3, 2);  // x 0..1
  quad(2, 3, 5, 4);  // x 1..2, u running back
  computeTangents(m);
  EXPECT_EQ(m.positions.size(), 8u) << "the two middle vertices, split";
  test::expectWellFormed(m, "mirrored strip");
  expectHandedAsTheUvs(m, "mirrored strip");
  for (size_t f = 0; f < m.indices.size(); f += 3) {
    bool right = m.positions[m.indices[f]].x + m.positions[m.indices[f + 1]].x +
                     m.positions[m.indices[f + 2]].x >
                 3.0f;
    for (int k = 0; k < 3; ++k) {
      glm::vec4 t = m.tangents[m.indices[f + size_t(k)]];
      EXPECT_LT(glm::distance(glm::vec3(t), glm::vec3(right ? -1 : 1, 0, 0)), 1e-6f);
      EXPECT_EQ(t.w, right ? -1.0f : 1.0f);
    }
  }
}

// The sphere's seam (u = 0 and u = 1 at the same points) is two vertices; their tangents agree.
TEST(Tangents, ContinuousAcrossTheSpheresUvSeam) {
  Mesh sphere = createSphere({.slices = 16, .stacks = 8});
  int pairs = 0;
  for (size_t a = 0; a < sphere.positions.size(); ++a)
    for (size_t b = a + 1; b < sphere.positions.size(); ++b) {
      if (glm::distance(sphere.positions[a], sphere.positions[b]) > 1e-6f) continue;
      if (std::abs(sphere.positions[a].y) > 0.99f) continue;  // the poles: no dp/du
      ++pairs;
      EXPECT_LT(glm::distance(glm::vec3(sphere.tangents[a]), glm::vec3(sphere.tangents[b])), 1e-3f);
      EXPECT_EQ(sphere.tangents[a].w, sphere.tangents[b].w);
    }
  EXPECT_GE(pairs, 7);
}

TEST(Tangents, NoUvAreaStillGivesAFrame) {
  Mesh m = createPlane();
  for (glm::vec2& uv : m.uvs) uv = glm::vec2(0.5f);
  computeTangents(m);
  test::expectWellFormed(m, "plane without UV area");
}

// Slide 59's ring, reproducibly: entry k is the pose of animate(t - k * lagStep).
TEST(FurHistory, BuildSceneRecordsThePastPoses) {
  const SceneSpec* fur = findBuiltinScene("fur");
  ASSERT_TRUE(fur);
  Params params = defaultParams(*fur);
  ASSERT_TRUE(params.assign("spin=2"));
  ASSERT_TRUE(params.assign("fur.lag=0.1"));
  std::vector<std::string> warnings;
  auto scene = buildScene(*fur, params, 1.0f, warnings);
  ASSERT_TRUE(scene) << scene.error().message;
  auto it = scene->pastWorlds.find("teapot");
  ASSERT_NE(it, scene->pastWorlds.end());
  ASSERT_EQ(it->second.size(), 8u) << "30 shells, 4 per step: 8 poses";
  for (size_t k = 0; k < it->second.size(); ++k) {
    auto past = buildScene(*fur, params, 1.0f - 0.1f * float(k), warnings);
    ASSERT_TRUE(past);
    glm::mat4 world;
    ASSERT_TRUE(worldTransform(past->root, "teapot", world));
    for (int c = 0; c < 4; ++c)
      EXPECT_LT(glm::distance(world[c], it->second[k][c]), 1e-5f) << "step " << k;
  }
  glm::mat4 now;
  ASSERT_TRUE(worldTransform(scene->root, "teapot", now));
  EXPECT_EQ(now, it->second[0]) << "the scene is left posed at t";

  ASSERT_TRUE(params.assign("fur.lag=0"));
  auto still = buildScene(*fur, params, 1.0f, warnings);
  ASSERT_TRUE(still);
  EXPECT_TRUE(still->pastWorlds.empty()) << "no lag, no history";
}

}  // namespace
}  // namespace shadelab
