// Scene `normalmap` (slides 45-52): a brick floor and a riveted (or hammered) teapot under a
// light that circles them: normals from tangent-space maps, Phong-shaded, with debug views.
#include <glm/gtc/matrix_transform.hpp>

#include "builtin/common.h"
#include "builtin/scene_spec.h"
#include "scene/shapes.h"
#include "scene/surface_maps.h"

namespace shadelab {

namespace {

const StringKey kNormalmapChannels{"normalmap.channels"};
const StringKey kNormalmapDecode{"normalmap.decode"};
const StringKey kNormalmapGreen{"normalmap.green"};
const StringKey kNormalmapFile{"normalmap.file"};
const FloatKey kNormalmapStrength{"normalmap.strength"};
const StringKey kTeapotPattern{"teapot.pattern"};
const StringKey kDebug{"debug"};

void declare(Params& p) {
  p.addChoice(kNormalmapChannels, "3", {"3", "2"},
              "3: x, y, z stored (RGB8); 2: x, y stored (RG8), z = sqrt(1 - x^2 - y^2)");
  p.addChoice(kNormalmapDecode, "exact", {"exact", "slide47"},
              "byte to [-1, 1]: x/127.5 - 1 (exact), or slide 47's x/128 - 1");
  p.addChoice(kNormalmapGreen, "opengl", {"opengl", "directx"},
              "the map's green channel points up the image (OpenGL) or down (DirectX)");
  p.addPath(kNormalmapFile, "normal map image for the teapot (empty: procedural)");
  p.addFloat(kNormalmapStrength, 1.0f, 0.0f, 8.0f, "scales the maps' tilt (0: flat)");
  p.addChoice(kTeapotPattern, "rivets", {"rivets", "noise"}, "the teapot's procedural bumps");
  p.addChoice(kDebug, "shaded", {"shaded", "normals", "tangents", "handedness", "uvs"},
              "show the shading, or the mapped normals, tangents, handedness (green +1, red -1) "
              "or UVs");
  p.addFloat(kOrbit, 0.8f, -10.0f, 10.0f, "the light circles the y axis, radians per second");
}

// The teapot's map as the Params ask: a file, or a procedural one, in 3 channels or 2.
TextureRecipe teapotMap(const Params& p, int channels) {
  const std::string& file = p.get(kNormalmapFile);
  if (!file.empty()) return ImageFileDesc{.path = file, .channels = channels};
  if (p.get(kTeapotPattern) == "rivets")
    return NormalMapDesc{.height = RivetDesc{}, .depth = 6.0f, .channels = channels};
  return NormalMapDesc{.height = NoiseDesc{}, .depth = 10.0f, .channels = channels};
}

Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  scene.ambient = glm::vec3(0.02f);
  scene.background = {0.01f, 0.01f, 0.015f};
  scene.debugView = parseDebugView(p.get(kDebug));
  int channels = p.get(kNormalmapChannels) == "2" ? 2 : 3;
  Material mapped{.technique = Technique::NormalMap,
                  .normalDecode = p.get(kNormalmapDecode) == "slide47" ? NormalDecode::Slide47
                                                                       : NormalDecode::Exact,
                  .normalGreenDown = p.get(kNormalmapGreen) == "directx",
                  .normalStrength = p.get(kNormalmapStrength)};

  Material floor = mapped;
  floor.texture = addProceduralTexture(scene, BrickDesc{});
  floor.normalMap = addProceduralTexture(
      scene, NormalMapDesc{.height = BrickDesc{}, .depth = 5.0f, .channels = channels});
  floor.specular = glm::vec3(0.15f);
  floor.shininess = 20.0f;
  scene.root.add({.name = "floor",
                  .mesh = scene.addMesh(createPlane({.halfSize = 6.0f, .uvRepeat = 3.0f})),
                  .material = scene.addMaterial(floor)});

  auto map = createTexture(teapotMap(p, channels));
  if (!map) return makeError("normalmap.file: {}", map.error().message);
  if (p.get(kNormalmapFile).empty()) map->name = "procedural:teapot-normals";
  map->srgb = false;
  Material teapot = mapped;
  teapot.color = {0.45f, 0.42f, 0.38f};
  teapot.specular = glm::vec3(0.6f);
  teapot.shininess = 50.0f;
  teapot.normalMap = scene.addTexture(std::move(*map));
  auto hero = createHeroNode(scene, p, "teapot", 0.4f, teapot, warnings);
  if (!hero) return hero.error();
  scene.root.add(std::move(*hero));
  return scene;
}

}  // namespace

SceneSpec normalmapSpec() {
  return {.name = "normalmap",
          .description =
              "slides 45-52: a brick floor and a riveted teapot, tangent-space normal "
              "maps (3 or 2 channels) under a circling light",
          .common = {.eye = {0.0f, 2.4f, 5.4f},
                     .target = {0.0f, 0.6f, 0.0f},
                     .fov = 0.9f,
                     .lights = {{.position = {3.0f, 2.5f, 2.0f}, .color = {8, 8, 7}}},
                     .specular = true,
                     .exposure = 2.0f},
          .declare = declare,
          .build = build,
          .animate = animateOrbitingLights,
          .motion = kOrbitingLightsMotion};
}

}  // namespace shadelab
