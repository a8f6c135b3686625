// Scene `scenegraph`: a body, an arm and a hand holding a teapot, and a head that keeps facing a
// moving target, built as the lecture's "Operations" slide does: translate, rotate towards,
// translate.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "builtin/common.h"
#include "builtin/scene_spec.h"
#include "scene/motion.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab {

namespace {

const FloatKey kSpeed{"speed"};
const FloatKey kTargetRadius{"target.radius"};

const glm::vec3 kNeck(0.0f, 2.1f, 0.0f);  // the head's pivot, in body space
const float kHeadRadius = 0.35f;          // the head sits this far above its pivot
const float kTargetSize = 0.15f;
const glm::vec3 kShoulder(0.62f, 1.9f, 0.0f);  // joints, each in its parent's space
const glm::vec3 kElbow(0.0f, -0.8f, 0.0f);

void declare(Params& p) {
  p.addFloat(kSpeed, 1.0f, 0.0f, 10.0f, "animation speed");
  p.addFloat(kTargetRadius, 3.0f, 0.5f, 20.0f, "radius of the target's orbit");
}

// The meshes and materials the figure is made of.
struct FigureParts {
  int cube = -1, sphere = -1, skin = -1, cloth = -1;
};

// shoulder -> elbow -> hand -> the teapot, held by the handle.
Node arm(Node teapot, const FigureParts& ids) {
  Node hand{.name = "hand"};
  hand.add({.name = "hand.mesh",
            .local = scale(glm::vec3(0.2f)),
            .mesh = ids.sphere,
            .material = ids.skin});
  // Held by the handle: the teapot hangs below the hand, spout forward.
  teapot.local = translate({0.0f, -0.75f, 0.0f}) * rotate(-1.5708f, {0, 1, 0}) * teapot.local;
  hand.add(std::move(teapot));

  Node elbow{.name = "elbow", .local = translate(kElbow)};
  elbow.add({.name = "forearm.mesh",
             .local = translate({0, -0.4f, 0}) * scale({0.18f, 0.8f, 0.18f}),
             .mesh = ids.cube,
             .material = ids.cloth});
  hand.local = translate({0.0f, -0.85f, 0.0f});
  elbow.add(std::move(hand));

  Node shoulder{.name = "shoulder", .local = translate(kShoulder)};
  shoulder.add({.name = "upperarm.mesh",
                .local = translate({0, -0.4f, 0}) * scale({0.22f, 0.8f, 0.22f}),
                .mesh = ids.cube,
                .material = ids.cloth});
  shoulder.add(std::move(elbow));

  return shoulder;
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

  Node shoulder =
      arm(std::move(*teapot), {.cube = cube, .sphere = sphere, .skin = skin, .cloth = cloth});

  Node body{.name = "body"};
  body.add({.name = "torso.mesh",
            .local = translate({0, 1.25f, 0}) * scale({1.0f, 1.5f, 0.5f}),
            .mesh = cube,
            .material = cloth});
  body.add({.name = "legs.mesh",
            .local = translate({0, 0.25f, 0}) * scale({0.7f, 0.5f, 0.4f}),
            .mesh = cube,
            .material = skin});
  Node head{.name = "head", .local = translate(kNeck)};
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

  scene.root.add(
      {.name = "target", .local = scale(glm::vec3(kTargetSize)), .mesh = sphere, .material = glow});
  return scene;  // the joints at rest; animate() swings them
}

// The joints' motion (scene/motion.h), the same data as kMotion below says in the file format.
const std::vector<Swing> kBodySwing = {
    {.axis = {0, 1, 0}, .angle = {.amplitude = 0.4f, .frequency = 0.5f}}};
const std::vector<Swing> kShoulderSwing = {
    {.axis = {0, 0, 1}, .angle = {.offset = 0.5f, .amplitude = 0.35f, .frequency = 2.0f}},
    {.axis = {1, 0, 0}, .angle = {.amplitude = 0.3f, .frequency = 1.1f}}};
const std::vector<Swing> kElbowSwing = {
    {.axis = {1, 0, 0}, .angle = {.offset = -0.9f, .amplitude = 0.4f, .frequency = 2.0f}}};

std::array<Wave, 3> targetWaves(const Params& p) {
  float r = p.get(kTargetRadius);
  return {{{.amplitude = r, .frequency = 0.7f, .cosine = true},
           {.offset = 1.8f, .amplitude = 0.8f, .frequency = 1.3f},
           {.amplitude = r, .frequency = 0.7f}}};
}

void animate(Scene& scene, const Params& p, float time) {
  float t = time * p.get(kSpeed);
  Node& body = *findNode(scene.root, "body");
  body.local = swingTransform(glm::mat4(1.0f), kBodySwing, t);
  findNode(scene.root, "shoulder")->local = swingTransform(translate(kShoulder), kShoulderSwing, t);
  findNode(scene.root, "elbow")->local = swingTransform(translate(kElbow), kElbowSwing, t);
  Node& target = *findNode(scene.root, "target");
  target.local = waveTransform(scale(glm::vec3(kTargetSize)), targetWaves(p), t);

  // The "Operations" slide, in body space: 1. translate the head down onto its pivot,
  // 2. rotate towards the target, 3. translate up to the neck on the torso.
  glm::vec3 goal(glm::inverse(body.local) * target.local[3]);
  findNode(scene.root, "head")->local =
      faceTransform(translate(kNeck), goal, {0.0f, kHeadRadius, 0.0f});
}

// animate() in the scene-file format, for `shadelab export`: the same motions, the same numbers
// (keys in the order a file is written in, so that exporting the export gives the same text).
const char* const kMotion = R"([
  {"node": "body", "swing": [{"amplitude": 0.4, "axis": [0, 1, 0], "frequency": 0.5}],
   "time_scale": "$speed"},
  {"node": "shoulder", "swing": [{"amplitude": 0.35, "axis": [0, 0, 1], "frequency": 2, "offset": 0.5},
                                 {"amplitude": 0.3, "axis": [1, 0, 0], "frequency": 1.1}],
   "time_scale": "$speed"},
  {"node": "elbow", "swing": [{"amplitude": 0.4, "axis": [1, 0, 0], "frequency": 2, "offset": -0.9}],
   "time_scale": "$speed"},
  {"node": "target", "time_scale": "$speed", "wave": {
    "x": {"amplitude": "$target.radius", "cos": true, "frequency": 0.7},
    "y": {"amplitude": 0.8, "frequency": 1.3, "offset": 1.8},
    "z": {"amplitude": "$target.radius", "frequency": 0.7}}},
  {"face": "target", "node": "head", "offset": [0, 0.35, 0]}
])";

}  // namespace

SceneSpec scenegraphSpec() {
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
      .animate = animate,
      .motion = kMotion};
}

}  // namespace shadelab
