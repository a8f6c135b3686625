// Scene graph: world = parent * local at any depth, look-towards frames, the scenegraph scene.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "builtin/scene_spec.h"
#include "scene/camera.h"
#include "scene/node.h"

namespace shadelab {
namespace {

glm::mat4 translate(glm::vec3 v) {
  return glm::translate(glm::mat4(1.0f), v);
}

void expectNear(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], eps) << "element [" << c << "][" << r << "]";
}

void expectOrthonormal(const glm::mat3& m) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(glm::length(m[i]), 1.0f, 1e-5f);
    for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(glm::dot(m[i], m[j]), 0.0f, 1e-5f);
  }
  EXPECT_NEAR(glm::determinant(m), 1.0f, 1e-5f);  // a rotation, not a reflection
}

TEST(SceneGraph, WorldIsParentTimesLocalThreeDeep) {
  glm::mat4 a = translate({1, 2, 3});
  glm::mat4 b = glm::rotate(glm::mat4(1.0f), 0.8f, glm::vec3(0, 1, 0));
  glm::mat4 c = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 0.5f));
  glm::mat4 d = translate({0, -1, 0});
  Node root{.name = "a", .local = a};
  root.add({.name = "b", .local = b}).add({.name = "c", .local = c}).add({.name = "d", .local = d});
  root.add({.name = "sibling", .local = d});

  std::vector<std::string> order;
  glm::mat4 worldD(0.0f), worldSibling(0.0f);
  traverse(root, [&](const Node& node, const glm::mat4& world) {
    order.push_back(node.name);
    if (node.name == "d") worldD = world;
    if (node.name == "sibling") worldSibling = world;
  });
  EXPECT_EQ(order, (std::vector<std::string>{"a", "b", "c", "d", "sibling"}));
  expectNear(worldD, a * b * c * d);
  expectNear(worldSibling, a * d);
  // The point (0, 1, 0) in d's space, step by step.
  glm::vec4 p = a * (b * (c * (d * glm::vec4(0, 1, 0, 1))));
  glm::vec4 q = worldD * glm::vec4(0, 1, 0, 1);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(p[i], q[i], 1e-5f);
}

TEST(SceneGraph, FindsNodesAndTheirWorldTransforms) {
  Node root{.name = "root"};
  root.add({.name = "x", .local = translate({1, 0, 0})})
      .add({.name = "y", .local = translate({0, 1, 0})});
  ASSERT_NE(findNode(root, "y"), nullptr);
  EXPECT_EQ(findNode(root, "nope"), nullptr);
  glm::mat4 world;
  ASSERT_TRUE(worldTransform(root, "y", world));
  EXPECT_EQ(glm::vec3(world[3]), glm::vec3(1, 1, 0));
  EXPECT_FALSE(worldTransform(root, "nope", world));
}

TEST(SceneGraph, DeepTreesWork) {
  Node root{.name = "0"};
  Node* n = &root;
  for (int i = 1; i <= 200; ++i)
    n = &n->add({.name = std::to_string(i), .local = translate({0, 1, 0})});
  glm::mat4 world;
  ASSERT_TRUE(worldTransform(root, "200", world));
  EXPECT_NEAR(world[3].y, 200.0f, 1e-3f);
}

TEST(RotateTowards, IsOrthonormalAndFacesItsTarget) {
  const glm::vec3 from[] = {{0, 0, 0}, {1, 2, 3}, {-4, 0.5f, 2}, {0, 14.5f, 0.01f}};
  const glm::vec3 to[] = {{0, 0, 5}, {-2, 1, 0}, {3, 3, 3}, {0, 0, 0}};
  for (int i = 0; i < 4; ++i) {
    glm::mat3 r = rotateTowards(from[i], to[i]);
    expectOrthonormal(r);
    glm::vec3 dir = glm::normalize(to[i] - from[i]);
    EXPECT_NEAR(glm::dot(r[2], dir), 1.0f, 1e-5f);  // z toward the target
    EXPECT_NEAR(r[0].y, 0.0f, 1e-5f);               // x = z x up stays horizontal
    EXPECT_GT(r[1].y, 0.0f);                        // y = x x z leans up
  }
}

TEST(Camera, ViewIsRigidAndPutsTheTargetStraightAhead) {
  Camera camera{.eye = {3, 4, 5}, .target = {-1, 0.5f, 2}};
  glm::mat4 view = camera.view();
  expectOrthonormal(glm::mat3(view));
  glm::vec3 t = glm::vec3(view * glm::vec4(camera.target, 1.0f));
  EXPECT_NEAR(t.x, 0.0f, 1e-5f);
  EXPECT_NEAR(t.y, 0.0f, 1e-5f);
  EXPECT_NEAR(t.z, -glm::length(camera.target - camera.eye), 1e-5f);
  glm::vec3 e = glm::vec3(view * glm::vec4(camera.eye, 1.0f));
  EXPECT_NEAR(glm::length(e), 0.0f, 1e-5f);
  expectNear(camera.toWorld() * view, glm::mat4(1.0f));
}

int depthOf(const Node& node, const std::string& name, int depth = 0) {
  if (node.name == name) return depth;
  for (const Node& c : node.children)
    if (int d = depthOf(c, name, depth + 1); d >= 0) return d;
  return -1;
}

TEST(ScenegraphSpec, HeadFacesTheMovingTargetAndTheTeapotIsDeep) {
  const SceneSpec* spec = findBuiltinScene("scenegraph");
  ASSERT_NE(spec, nullptr);
  Params params = defaultParams(*spec);
  std::vector<std::string> warnings;
  auto scene = buildScene(*spec, params, 0.0f, warnings);
  ASSERT_TRUE(scene) << scene.error().message;
  EXPECT_GE(depthOf(scene->root, "teapot"), 4);  // root > body > shoulder > elbow > hand > teapot
  glm::vec3 previousTarget(0.0f);
  for (float t : {0.0f, 0.9f, 2.3f, 4.1f, 7.7f}) {
    animateScene(*spec, *scene, params, t);
    glm::mat4 head, target, body;
    ASSERT_TRUE(worldTransform(scene->root, "head", head));
    ASSERT_TRUE(worldTransform(scene->root, "target", target));
    ASSERT_TRUE(worldTransform(scene->root, "body", body));
    glm::vec3 targetPos(target[3]);
    glm::vec3 pivot = glm::vec3(head * glm::vec4(0, -0.35f, 0, 1));  // undo "translate down"
    glm::vec3 neck = glm::vec3(body * glm::vec4(0, 2.1f, 0, 1));
    EXPECT_NEAR(glm::distance(pivot, neck), 0.0f, 1e-4f) << "t=" << t;
    glm::vec3 facing = glm::normalize(glm::vec3(head[2]));
    EXPECT_NEAR(glm::dot(facing, glm::normalize(targetPos - neck)), 1.0f, 1e-5f) << "t=" << t;
    EXPECT_GT(glm::distance(targetPos, previousTarget), 0.1f) << "the target moves";
    previousTarget = targetPos;
  }
}

}  // namespace
}  // namespace shadelab
