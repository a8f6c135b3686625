// Scene `phong` (slides 30-35): a row of teapots (or spheres) of rising specular exponent on a
// wooden floor, under colored point lights: the full Phong model, or Blinn-Phong to compare.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "builtin/common.h"
#include "builtin/scene_spec.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab {

namespace {

const StringKey kShape{"shape"};
const IntKey kCount{"count"};
const FloatKey kShininessMin{"shininess.min"};
const FloatKey kShininessMax{"shininess.max"};
const StringKey kSpecularModel{"specular.model"};
const Vec3Key kSpecularColor{"specular.color"};
const Vec3Key kAmbient{"ambient"};

// Diffuse colors along the row (linear), so each highlight shows on its own hue.
const glm::vec3 kPalette[] = {{0.60f, 0.08f, 0.06f}, {0.70f, 0.45f, 0.05f}, {0.10f, 0.40f, 0.10f},
                              {0.06f, 0.20f, 0.60f}, {0.35f, 0.10f, 0.50f}, {0.60f, 0.60f, 0.60f},
                              {0.05f, 0.40f, 0.45f}, {0.50f, 0.25f, 0.15f}};

std::vector<LightDefaults> lightDefaults() {
  std::vector<LightDefaults> lights = {
      {.position = {-4.0f, 5.0f, 4.0f}, .color = {9.0f, 7.0f, 5.0f}},   // warm key
      {.position = {4.5f, 4.0f, 3.0f}, .color = {4.0f, 5.5f, 9.0f}},    // cool fill
      {.position = {0.0f, 3.0f, -5.0f}, .color = {6.0f, 2.0f, 5.0f}}};  // magenta rim
  // The rest start off, spread on a circle, ready to be switched on.
  for (int i = 3; i < kMaxLights; ++i) {
    float a = float(i) * 0.9f;
    lights.push_back({.position = {6.0f * std::cos(a), 5.0f, 6.0f * std::sin(a)},
                      .color = {6.0f, 6.0f, 6.0f},
                      .on = false});
  }
  return lights;
}

void declare(Params& p) {
  p.addChoice(kShape, "teapot", {"teapot", "sphere"}, "the objects in the row");
  p.addInt(kCount, 4, 1, 8, "objects in the row");
  p.addFloat(kShininessMin, 4.0f, 1.0f, 10000.0f, "specular exponent of the first object");
  p.addFloat(kShininessMax, 256.0f, 1.0f, 10000.0f,
             "specular exponent of the last (the row is spaced evenly in log(exponent))");
  p.addChoice(kSpecularModel, "phong", {"phong", "blinn-phong"},
              "(R.L)^alpha as slide 34, or Blinn's (N.H)^alpha (a wider highlight)");
  p.addColor(kSpecularColor, {0.8f, 0.8f, 0.8f}, 1.0f, "the objects' specular color");
  p.addColor(kAmbient, {0.03f, 0.03f, 0.035f}, 1.0f, "ambient light");
  p.addPath(kFloorTexture, "image for the floor (empty: procedural wood)");
  p.addFloat(kOrbit, 0.0f, -10.0f, 10.0f, "lights turn about the y axis, radians per second");
}

Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  scene.ambient = p.get(kAmbient);
  scene.background = {0.015f, 0.015f, 0.02f};
  if (auto r = addWoodFloor(scene, p,
                            {.halfSize = 10.0f,
                             .uvRepeat = 2.0f,
                             .material = {.technique = Technique::Phong,
                                          .color = glm::vec3(0.6f),
                                          .specular = glm::vec3(0.06f),
                                          .shininess = 24.0f}});
      !r)
    return r.error();

  bool blinn = p.get(kSpecularModel) == "blinn-phong";
  Material base{.technique = blinn ? Technique::BlinnPhong : Technique::Phong,
                .specular = p.get(kSpecularColor)};
  Node object;
  if (p.get(kShape) == "sphere") {
    object = {.name = "sphere",
              .local = translate({0.0f, 0.8f, 0.0f}) * scale(glm::vec3(0.8f)),
              .mesh = scene.addMesh(createSphere({.slices = 96, .stacks = 48})),
              .material = scene.addMaterial(base)};
  } else {
    auto hero = createHeroNode(scene, p, "teapot", 0.34f, base, warnings);
    if (!hero) return hero.error();
    object = std::move(*hero);
  }

  int count = p.get(kCount);
  float lo = std::log(p.get(kShininessMin)), hi = std::log(p.get(kShininessMax));
  const float spacing = 2.5f;
  for (int i = 0; i < count; ++i) {
    float f = count > 1 ? float(i) / float(count - 1) : 0.0f;
    float shininess = std::exp(lo + (hi - lo) * f);
    bool tint = p.get(kMesh).empty();  // an OBJ keeps its own colors
    Node n = withMaterials(scene, object, [&](Material& m) {
      m.shininess = shininess;
      if (tint) m.color = kPalette[i];
    });
    n.name = object.name + std::to_string(i);
    float x = (float(i) - float(count - 1) * 0.5f) * spacing;
    scene.root.add({.name = "slot" + std::to_string(i),
                    .local = translate({x, 0.0f, 0.0f}),
                    .children = {std::move(n)}});
  }
  return scene;
}

}  // namespace

SceneSpec phongSpec() {
  return {.name = "phong",
          .description =
              "slides 30-35: ambient + diffuse + specular, exponents rising along a "
              "row, under colored point lights",
          .common = {.eye = {0.0f, 2.6f, 6.4f},
                     .target = {0.0f, 0.55f, 0.0f},
                     .fov = 0.9f,
                     .lights = lightDefaults(),
                     .specular = true,
                     .exposure = 4.0f},
          .declare = declare,
          .build = build,
          .animate = animateOrbitingLights,
          .motion = kOrbitingLightsMotion};
}

}  // namespace shadelab
