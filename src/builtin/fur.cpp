// Scene `fur` (slides 54-60): a furry teapot (or ball) spinning on a floor, its fur drawn as
// shells, the outer shells lagging behind the spin as the lecture's ring of matrices makes them.
#include <glm/gtc/matrix_transform.hpp>

#include "builtin/common.h"
#include "builtin/scene_spec.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/surface_maps.h"
#include "scene/transform.h"

namespace shadelab {

namespace {

const StringKey kShape{"shape"};
const IntKey kFurShells{"fur.shells"};
const FloatKey kFurLength{"fur.length"};
const FloatKey kFurDensity{"fur.density"};
const FloatKey kFurThickness{"fur.thickness"};
const FloatKey kFurLag{"fur.lag"};
const FloatKey kFurGravity{"fur.gravity"};
const Vec3Key kFurColor{"fur.color"};
const IntKey kFurSeed{"fur.seed"};
const BoolKey kFloorShow{"floor.show"};

void declare(Params& p) {
  declareSkyParams(p);
  p.addChoice(kShape, "teapot", {"teapot", "sphere"}, "what wears the fur");
  p.addFloat(kSpin, 1.5f, -20.0f, 20.0f, "rotation speed about y, radians per second");
  p.addInt(kFurShells, 30, 1, 64, "shells, skin included (slide 59: 30)");
  p.addFloat(kFurLength, 0.6f, 0.0f, 5.0f,
             "fur length in model units (slide 59: 30 shells of 0.02)");
  p.addFloat(kFurDensity, 0.6f, 0.0f, 1.0f, "fraction of texels that grow a strand");
  p.addFloat(kFurThickness, 1.5f, 0.1f, 10.0f, "strand width (larger: fewer, thicker strands)");
  p.addFloat(kFurLag, 1.0f / 30.0f, 0.0f, 1.0f,
             "seconds per step of the ring of past poses (shell i is i/4 steps behind); 0: off");
  p.addFloat(kFurGravity, 0.08f, 0.0f, 2.0f, "how far the tips droop, world units");
  p.addColor(kFurColor, {0.8f, 0.77f, 0.72f}, 1.0f, "fur color at the tips (linear)");
  p.addInt(kFurSeed, 1, 0, 1000000, "seeds the strand texture");
  p.addBool(kFloorShow, true, "draw the floor");
}

Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  if (auto r = applySkyParams(scene, p); !r) return r.error();
  scene.ambient = glm::vec3(0.04f);
  scene.lagStep = p.get(kFurLag);
  if (p.get(kFloorShow)) {
    if (auto r = addWoodFloor(scene, p, {}); !r) return r.error();
  }
  int strands = addProceduralTexture(
      scene,
      StrandDesc{.size = 128, .density = p.get(kFurDensity), .seed = uint64_t(p.get(kFurSeed))});
  // Strands per UV unit: the teapot's UVs span one of its 32 patches, the sphere's all of it.
  bool sphere = p.get(kShape) == "sphere";
  float strandScale = sphere ? 8.0f : 1.5f;
  Material fur{.technique = Technique::Fur,
               .color = p.get(kFurColor),
               .specular = glm::vec3(0.08f),
               .shininess = 12.0f,
               .fur = {.shells = p.get(kFurShells),
                       .length = p.get(kFurLength),
                       .strands = strands,
                       .strandScale = strandScale / p.get(kFurThickness),
                       .gravity = {0.0f, -p.get(kFurGravity), 0.0f}}};
  Node furry;
  if (sphere) {
    furry = {.name = "ball",
             .local = translate({0.0f, 1.1f, 0.0f}),
             .mesh = scene.addMesh(createSphere({.radius = 1.0f, .slices = 64, .stacks = 32})),
             .material = scene.addMaterial(fur)};
  } else {
    auto hero = createHeroNode(scene, p, "teapot", 0.45f, fur, warnings);
    if (!hero) return hero.error();
    furry = std::move(*hero);
  }
  scene.root.add({.name = "spinner", .children = {std::move(furry)}});
  return scene;
}

}  // namespace

SceneSpec furSpec() {
  return {.name = "fur",
          .description =
              "slides 54-60: shell fur on a spinning teapot, one instanced draw, the "
              "outer shells lagging behind",
          .common = {.eye = {0.0f, 2.0f, 4.3f},
                     .target = {0.0f, 0.7f, 0.0f},
                     .fov = 0.9f,
                     .lights = {{.position = {3.0f, 5.0f, 4.0f}, .color = {10, 9, 8}}},
                     .specular = true,
                     .exposure = 4.0f},
          .declare = declare,
          .build = build,
          .animate = animateSpinner,
          .motion = kSpinnerMotion};
}

}  // namespace shadelab
