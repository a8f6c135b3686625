// Scene `diffuse` (slides 20-28): a spinning teapot on a wooden floor under a world-space light.
#include <glm/gtc/matrix_transform.hpp>

#include "builtin/common.h"
#include "builtin/scene_spec.h"
#include "scene/procedural.h"
#include "scene/shapes.h"

namespace shadelab {

namespace {

const FloatKey kFloorSize{"floor.size"};
const Vec3Key kTeapotColor{"teapot.color"};
const StringKey kTeapotTexture{"teapot.texture"};
const BoolKey kTeapotShow{"teapot.show"};

void declare(Params& p) {
  p.addFloat(kSpin, 1.0f, -20.0f, 20.0f, "teapot rotation speed about y, radians per second");
  p.addPath(kFloorTexture, "image for the floor (empty: procedural wood)");
  p.addFloat(kFloorSize, 10.0f, 0.5f, 500.0f, "half the floor's side length");
  p.addColor(kTeapotColor, {0.8f, 0.8f, 0.8f}, 1.0f, "teapot diffuse color (linear)");
  p.addPath(kTeapotTexture, "image for the teapot (empty: plain color)");
  p.addBool(kTeapotShow, true, "draw the teapot (off: the floor alone)");
}

Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  float size = p.get(kFloorSize);
  if (auto r = addWoodFloor(scene, p,
                            {.halfSize = size,
                             .uvRepeat = size / 5.0f,
                             .material = {.technique = Technique::Diffuse}});
      !r)
    return r.error();
  if (p.get(kTeapotShow)) {
    Material teapot{.technique = Technique::Diffuse, .color = p.get(kTeapotColor)};
    if (!p.get(kTeapotTexture).empty()) {
      auto texture = addTextureParam(scene, p, kTeapotTexture, CheckerDesc{});
      if (!texture) return texture.error();
      teapot.texture = *texture;
    }
    // Slide 23: Tpot = CreateScale(0.5) * CreateFromAxisAngle(0, 1, 0, a); the spin is set by
    // animate.
    auto hero = createHeroNode(scene, p, "teapot", 0.5f, teapot, warnings);
    if (!hero) return hero.error();
    scene.root.add({.name = "spinner", .children = {std::move(*hero)}});
  }
  return scene;
}

}  // namespace

SceneSpec diffuseSpec() {
  return {.name = "diffuse",
          .description =
              "slides 20-28: a spinning teapot on a wooden floor, world-space point light, 1/d^2",
          .declare = declare,
          .build = build,
          .animate = animateSpinner,
          .motion = kSpinnerMotion};
}

}  // namespace shadelab
