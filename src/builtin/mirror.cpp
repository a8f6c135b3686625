// Scene `mirror` (slides 38-42): the teapot on a mirror floor, or before a wall mirror, in the
// sky. The mirror is a hole through which a mirrored copy of the scene shows; the stencil method
// and the render-to-texture method are one Param apart.
#include <glm/gtc/matrix_transform.hpp>

#include "builtin/common.h"
#include "builtin/scene_spec.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/transform.h"

namespace shadelab {

namespace {

const StringKey kMirrorMethod{"mirror.method"};
const StringKey kMirrorPlacement{"mirror.placement"};
const FloatKey kMirrorSize{"mirror.size"};
const FloatKey kMirrorReflectivity{"mirror.reflectivity"};
const BoolKey kMirrorFresnel{"mirror.fresnel"};
const Vec3Key kMirrorColor{"mirror.color"};
const Vec3Key kTeapotColor{"teapot.color"};

void declare(Params& p) {
  declareSkyParams(p);
  p.addChoice(kMirrorMethod, "stencil", {"stencil", "texture"},
              "stencil: mark the mirror, draw the mirrored scene there; texture: render the "
              "mirrored scene to a texture the mirror samples");
  p.addChoice(kMirrorPlacement, "floor", {"floor", "wall"},
              "a mirror floor under the teapot, or a wall mirror behind it");
  p.addFloat(kMirrorSize, 2.5f, 0.2f, 100.0f, "half the mirror's width");
  p.addFloat(kMirrorReflectivity, 0.85f, 0.0f, 1.0f, "reflectance facing the eye");
  p.addBool(kMirrorFresnel, false, "Schlick: the mirror reflects more at grazing angles");
  p.addColor(kMirrorColor, {0.02f, 0.02f, 0.025f}, 1.0f, "the mirror surface's own color");
  p.addColor(kTeapotColor, {0.55f, 0.12f, 0.08f}, 1.0f, "teapot diffuse color (linear)");
  p.addFloat(kSpin, 0.6f, -20.0f, 20.0f, "teapot rotation speed about y, radians per second");
}

// The mirror (on the floor, or a wall mirror standing on it at z = -2) and its dark frame.
void addMirror(Scene& scene, const Params& p, bool wall, float size) {
  Material glass{.technique = Technique::PlanarMirror,
                 .color = p.get(kMirrorColor),
                 .specular = glm::vec3(0.3f),
                 .shininess = 300.0f,
                 .reflectivity = p.get(kMirrorReflectivity),
                 .fresnel = p.get(kMirrorFresnel)};
  // A wall mirror stands on the floor at z = -2, facing +z: the plane turned up about x.
  float height = 0.65f * size;
  glm::mat4 place = wall ? translate({0.0f, height + 0.05f, -2.0f}) *
                               rotate(glm::radians(90.0f), {1.0f, 0.0f, 0.0f}) *
                               scale({size, 1.0f, height})
                         : scale({size, 1.0f, size});
  scene.root.add({.name = "mirror",
                  .local = place,
                  .mesh = scene.addMesh(createPlane()),
                  .material = scene.addMaterial(glass)});

  // A dark frame just behind the glass (so the mirror never shows it), a little larger.
  glm::mat4 frame =
      wall ? translate({0.0f, height + 0.05f, -2.03f}) *
                 scale({size + 0.06f, height + 0.06f, 0.025f})
           : translate({0.0f, -0.012f, 0.0f}) * scale({size + 0.06f, 0.01f, size + 0.06f});
  scene.root.add({.name = "frame",
                  .local = frame,
                  .mesh = scene.addMesh(createCube()),
                  .material = scene.addMaterial({.technique = Technique::Phong,
                                                 .color = glm::vec3(0.02f),
                                                 .specular = glm::vec3(0.2f),
                                                 .shininess = 40.0f})});
}

Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  if (auto r = applySkyParams(scene, p); !r) return r.error();
  scene.mirrorMethod =
      p.get(kMirrorMethod) == "texture" ? MirrorMethod::Texture : MirrorMethod::Stencil;
  scene.ambient = glm::vec3(0.03f);
  bool wall = p.get(kMirrorPlacement) == "wall";
  float size = p.get(kMirrorSize);

  // The wooden floor: under the wall mirror at y = 0, or just below the floor mirror (which it
  // must not show in: it lies behind the mirror's plane).
  if (auto r = addWoodFloor(scene, p,
                            {.offset = {0.0f, wall ? 0.0f : -0.02f, 0.0f},
                             .material = {.technique = Technique::Phong,
                                          .specular = glm::vec3(0.08f),
                                          .shininess = 24.0f}});
      !r)
    return r.error();

  addMirror(scene, p, wall, size);

  auto hero = createHeroNode(scene, p, "teapot", 0.4f,
                             {.technique = Technique::Phong,
                              .color = p.get(kTeapotColor),
                              .specular = glm::vec3(0.5f),
                              .shininess = 60.0f},
                             warnings);
  if (!hero) return hero.error();
  scene.root.add({.name = "spinner", .children = {std::move(*hero)}});
  scene.root.add({.name = "ball",
                  .local = translate({1.5f, 0.45f, 0.9f}) * scale(glm::vec3(0.45f)),
                  .mesh = scene.addMesh(createSphere()),
                  .material = scene.addMaterial({.technique = Technique::Phong,
                                                 .color = {0.08f, 0.2f, 0.6f},
                                                 .specular = glm::vec3(0.6f),
                                                 .shininess = 120.0f})});
  return scene;
}

}  // namespace

SceneSpec mirrorSpec() {
  return {.name = "mirror",
          .description =
              "slides 38-42: a planar mirror by the stencil buffer (or a texture), "
              "the teapot on a mirror floor or before a wall mirror",
          .common = {.eye = {0.0f, 2.3f, 5.6f},
                     .target = {0.0f, 0.5f, 0.0f},
                     .fov = 0.9f,
                     .lights = {{.position = {3.0f, 6.0f, 4.0f}}},
                     .specular = true,
                     .exposure = 4.0f},
          .declare = declare,
          .build = build,
          .animate = animateSpinner,
          .motion = kSpinnerMotion};
}

}  // namespace shadelab
