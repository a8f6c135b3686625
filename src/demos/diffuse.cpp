// Scene `diffuse` (slides 20-28): a spinning teapot on a wooden floor under a world-space light.
#include <glm/gtc/matrix_transform.hpp>

#include "demos/common.h"
#include "demos/demo.h"
#include "scene/procedural.h"
#include "scene/shapes.h"

namespace shadelab {

namespace {

void declare(Params& p) {
  declareCommonParams(p);
  p.addFloat("spin", 1.0f, -20.0f, 20.0f, "teapot rotation speed about y, radians per second");
  p.addPath("floor.texture", "image for the floor (empty: procedural wood)");
  p.addFloat("floor.size", 10.0f, 0.5f, 500.0f, "half the floor's side length");
  p.addColor("teapot.color", {0.8f, 0.8f, 0.8f}, 1.0f, "teapot diffuse color (linear)");
  p.addPath("teapot.texture", "image for the teapot (empty: plain color)");
  p.addBool("teapot.show", true, "draw the teapot (off: the floor alone)");
}

Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  auto wood = addTextureParam(scene, p, "floor.texture", [] { return createWoodTexture(); });
  if (!wood) return wood.error();
  float size = p.getFloat("floor.size");
  int floorMaterial = scene.addMaterial({.technique = Technique::Diffuse, .texture = *wood});
  scene.root.add({.name = "floor",
                  .mesh = scene.addMesh(createPlane({.halfSize = size, .uvRepeat = size / 5.0f})),
                  .material = floorMaterial});
  if (p.getBool("teapot.show")) {
    Material teapot{.technique = Technique::Diffuse, .color = p.getVec3("teapot.color")};
    if (!p.getString("teapot.texture").empty()) {
      auto texture = addTextureParam(scene, p, "teapot.texture", [] { return Image8(); });
      if (!texture) return texture.error();
      teapot.texture = *texture;
    }
    // Slide 23: Tpot = CreateScale(0.5) * CreateFromAxisAngle(0, 1, 0, a); the spin is set by
    // animate.
    auto hero = createHeroNode(scene, p, "teapot", 0.5f, teapot, warnings);
    if (!hero) return hero.error();
    scene.root.add({.name = "spinner", .children = {std::move(*hero)}});
  }
  applyCommonParams(scene, p);
  return scene;
}

}  // namespace

Demo diffuseDemo() {
  return {.name = "diffuse",
          .description =
              "slides 20-28: a spinning teapot on a wooden floor, world-space point light, 1/d^2",
          .declare = declare,
          .build = build,
          .animate = animateSpinner};
}

}  // namespace shadelab
