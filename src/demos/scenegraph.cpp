// Scene `scenegraph`: a body, an arm and a hand holding a teapot, and a head that keeps facing a
// moving target, built as the lecture's "Operations" slide does: translate, rotate towards,
// translate.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "demos/common.h"
#include "demos/demo.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab {

namespace {

const FloatKey kSpeed{"speed"};
const FloatKey kTargetRadius{"target.radius"};

const glm::vec3 kNeck(0.0f, 2.1f, 0.0f);       // the head's pivot, in body space
const float kHeadRadius = 0.35f;               // the head sits this far above its pivot
const glm::vec3 kShoulder(0.62f, 1.9f, 0.0f);  // joints, each in its parent's space
const glm::vec3 kElbow(0.0f, -0.8f, 0.0f);

void declare(Params& p) {
  p.addFloat(kSpeed, 1.0f, 0.0f, 10.0f, "animation speed");
  p.addFloat(kTargetRadius, 3.0f, 0.5f, 20.0f, "radius of the target's orbit");
}

// root -> body -> shoulder -> elbow -> hand -> teapot, and body -> head (faces "target").
Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  int checker = addProceduralTexture(scene, CheckerDesc{});
  int floor = scene.addMaterial({.texture = checker});
  int skin = scene.addMaterial({.color = {0.75f, 0.45f, 0.3f}});
  int cloth = scene.addMaterial({.color = {0.2f, 0.35f, 0.7f}});
  int glow = scene.addMaterial({.color = {1.0f, 0.85f, 0.2f}});
  int cube = scene.addMesh(createCube({.halfSize = 0.5f}));
  int sphere = scene.addMesh(createSphere({.radius = 1.0f}));

  scene.root.add({.name = "floor",
                  .mesh = scene.addMesh(createPlane({.halfSize = 8.0f, .uvRepeat = 2.0f})),
                  .material = floor});
  auto teapot =
      createHeroNode(scene, p, "teapot", 0.18f, {.color = {0.85f, 0.85f, 0.8f}}, warnings);
  if (!teapot) return teapot.error();

  Node hand{.name = "hand"};
  hand.add(
      {.name = "hand.mesh", .local = scale(glm::vec3(0.2f)), .mesh = sphere, .material = skin});
  // Held by the handle: the teapot hangs below the hand, spout forward.
  teapot->local = translate({0.0f, -0.75f, 0.0f}) * rotate(-1.5708f, {0, 1, 0}) * teapot->local;
  hand.add(std::move(*teapot));

  Node elbow{.name = "elbow"};
  elbow.add({.name = "forearm.mesh",
             .local = translate({0, -0.4f, 0}) * scale({0.18f, 0.8f, 0.18f}),
             .mesh = cube,
             .material = cloth});
  hand.local = translate({0.0f, -0.85f, 0.0f});
  elbow.add(std::move(hand));

  Node shoulder{.name = "shoulder"};
  shoulder.add({.name = "upperarm.mesh",
                .local = translate({0, -0.4f, 0}) * scale({0.22f, 0.8f, 0.22f}),
                .mesh = cube,
                .material = cloth});
  shoulder.add(std::move(elbow));

  Node body{.name = "body"};
  body.add({.name = "torso.mesh",
            .local = translate({0, 1.25f, 0}) * scale({1.0f, 1.5f, 0.5f}),
            .mesh = cube,
            .material = cloth});
  body.add({.name = "legs.mesh",
            .local = translate({0, 0.25f, 0}) * scale({0.7f, 0.5f, 0.4f}),
            .mesh = cube,
            .material = skin});
  Node head{.name = "head"};
  head.add({.name = "head.mesh",
            .local = scale(glm::vec3(kHeadRadius)),
            .mesh = sphere,
            .material = skin});
  head.add({.name = "nose.mesh",
            .local = translate({0, 0, kHeadRadius}) * scale(glm::vec3(0.12f)),
            .mesh = cube,
            .material = glow});
  body.add(std::move(head));
  body.add(std::move(shoulder));
  scene.root.add(std::move(body));

  scene.root.add({.name = "target", .mesh = sphere, .material = glow});
  return scene;  // the joints are posed by animate()
}

glm::vec3 targetPosition(const Params& p, float t) {
  float r = p.get(kTargetRadius);
  return {r * std::cos(0.7f * t), 1.8f + 0.8f * std::sin(1.3f * t), r * std::sin(0.7f * t)};
}

void animate(Scene& scene, const Params& p, float time) {
  float t = time * p.get(kSpeed);
  glm::vec3 target = targetPosition(p, t);
  Node& body = *findNode(scene.root, "body");
  body.local = rotate(0.4f * std::sin(0.5f * t), {0, 1, 0});
  findNode(scene.root, "shoulder")->local = translate(kShoulder) *
                                            rotate(0.5f + 0.35f * std::sin(2.0f * t), {0, 0, 1}) *
                                            rotate(0.3f * std::sin(1.1f * t), {1, 0, 0});
  findNode(scene.root, "elbow")->local =
      translate(kElbow) * rotate(-0.9f + 0.4f * std::sin(2.0f * t), {1, 0, 0});
  findNode(scene.root, "target")->local = translate(target) * scale(glm::vec3(0.15f));

  // The "Operations" slide, in body space: 1. translate the head down onto its pivot,
  // 2. rotate towards the target, 3. translate up to the neck on the torso.
  glm::vec3 local = glm::vec3(glm::inverse(body.local) * glm::vec4(target, 1.0f));
  glm::mat4 towards(rotateTowards(kNeck, local));
  findNode(scene.root, "head")->local =
      translate(kNeck) * towards * translate({0.0f, kHeadRadius, 0.0f});
}

}  // namespace

Demo scenegraphDemo() {
  return {
      .name = "scenegraph",
      .description =
          "a hierarchy body > arm > hand > teapot, and a head that keeps facing a moving target",
      .common = {.eye = {0.5f, 2.9f, 6.0f},
                 .target = {0.0f, 1.3f, 0.0f},
                 .lights = {{.position = {4.0f, 9.0f, 6.0f}}},
                 .exposure = 8.0f},
      .declare = declare,
      .build = build,
      .animate = animate};
}

}  // namespace shadelab
