// Scene `normalmap` (slides 45-52): a brick floor and a riveted (or hammered) teapot under a
// light that circles them: normals from tangent-space maps, Phong-shaded, with debug views.
#include <glm/gtc/matrix_transform.hpp>

#include "base/image_io.h"
#include "demos/common.h"
#include "demos/demo.h"
#include "scene/shapes.h"
#include "scene/surface_maps.h"

namespace shadelab {

namespace {

void declare(Params& p) {
  declareCommonParams(p, {.eye = {0.0f, 2.4f, 5.4f},
                          .target = {0.0f, 0.6f, 0.0f},
                          .fov = 0.9f,
                          .lights = {{.position = {3.0f, 2.5f, 2.0f}, .color = {8, 8, 7}}},
                          .specular = true,
                          .exposure = 2.0f});
  p.addChoice("normalmap.channels", "3", {"3", "2"},
              "3: x, y, z stored (RGB8); 2: x, y stored (RG8), z = sqrt(1 - x^2 - y^2)");
  p.addChoice("normalmap.decode", "exact", {"exact", "slide47"},
              "byte to [-1, 1]: x/127.5 - 1 (exact), or slide 47's x/128 - 1");
  p.addChoice("normalmap.green", "opengl", {"opengl", "directx"},
              "the map's green channel points up the image (OpenGL) or down (DirectX)");
  p.addPath("normalmap.file", "normal map image for the teapot (empty: procedural)");
  p.addFloat("normalmap.strength", 1.0f, 0.0f, 8.0f, "scales the maps' tilt (0: flat)");
  p.addChoice("teapot.pattern", "rivets", {"rivets", "noise"}, "the teapot's procedural bumps");
  p.addChoice("debug", "shaded", {"shaded", "normals", "tangents", "handedness", "uvs"},
              "show the shading, or the mapped normals, tangents, handedness (green +1, red -1) "
              "or UVs");
  p.addFloat("orbit", 0.8f, -10.0f, 10.0f, "the light circles the y axis, radians per second");
}

// The map as the Params ask: 3 channels, or x and y only.
Image8 withChannels(const Image8& rgb, int channels) {
  if (channels == 3) return rgb;
  Image8 rg = Image8::create(rgb.width, rgb.height, 2);
  for (int y = 0; y < rgb.height; ++y)
    for (int x = 0; x < rgb.width; ++x) {
      rg.at(x, y)[0] = rgb.at(x, y)[0];
      rg.at(x, y)[1] = rgb.at(x, y)[1];
    }
  return rg;
}

Result<Image8> teapotMap(const Params& p) {
  const std::string& file = p.getString("normalmap.file");
  if (file.empty()) {
    bool rivets = p.getString("teapot.pattern") == "rivets";
    return heightToNormalMap(rivets ? createRivetHeight() : createNoiseHeight(),
                             rivets ? 6.0f : 10.0f, 3);
  }
  auto image = loadImage8(file);
  if (!image) return makeError("normalmap.file: {}", image.error().message);
  if (image->channels < 3)
    return makeError("normalmap.file: {}: has {} channel(s); expected a normal map in RGB", file,
                     image->channels);
  return convertChannels(*image, 3);
}

Result<Scene> build(const Params& p, std::vector<std::string>& warnings) {
  Scene scene;
  scene.ambient = glm::vec3(0.02f);
  scene.background = {0.01f, 0.01f, 0.015f};
  const std::string& debug = p.getString("debug");
  scene.debugView = debug == "normals"      ? DebugView::Normals
                    : debug == "tangents"   ? DebugView::Tangents
                    : debug == "handedness" ? DebugView::Handedness
                    : debug == "uvs"        ? DebugView::UVs
                                            : DebugView::Shaded;
  int channels = p.getString("normalmap.channels") == "2" ? 2 : 3;
  Material mapped{.technique = Technique::NormalMap,
                  .normalDecode = p.getString("normalmap.decode") == "slide47"
                                      ? NormalDecode::Slide47
                                      : NormalDecode::Exact,
                  .normalGreenDown = p.getString("normalmap.green") == "directx",
                  .normalStrength = p.getFloat("normalmap.strength")};

  BrickMaps bricks = createBricks();
  Material floor = mapped;
  floor.texture = scene.addTexture({.name = "procedural:bricks", .image = bricks.color});
  floor.normalMap =
      scene.addTexture({.name = "procedural:bricks-normals",
                        .image = withChannels(heightToNormalMap(bricks.height, 5.0f, 3), channels),
                        .srgb = false});
  floor.specular = glm::vec3(0.15f);
  floor.shininess = 20.0f;
  scene.root.add({.name = "floor",
                  .mesh = scene.addMesh(createPlane({.halfSize = 6.0f, .uvRepeat = 3.0f})),
                  .material = scene.addMaterial(floor)});

  auto map = teapotMap(p);
  if (!map) return map.error();
  Material teapot = mapped;
  teapot.color = {0.45f, 0.42f, 0.38f};
  teapot.specular = glm::vec3(0.6f);
  teapot.shininess = 50.0f;
  teapot.normalMap = scene.addTexture({.name = p.getString("normalmap.file").empty()
                                                   ? "procedural:teapot-normals"
                                                   : p.getString("normalmap.file"),
                                       .image = withChannels(*map, channels),
                                       .srgb = false});
  auto hero = createHeroNode(scene, p, "teapot", 0.4f, teapot, warnings);
  if (!hero) return hero.error();
  scene.root.add(std::move(*hero));
  applyCommonParams(scene, p);
  return scene;
}

}  // namespace

Demo normalmapDemo() {
  return {.name = "normalmap",
          .description =
              "slides 45-52: a brick floor and a riveted teapot, tangent-space normal "
              "maps (3 or 2 channels) under a circling light",
          .declare = declare,
          .build = build,
          .animate = animateOrbitingLights};
}

}  // namespace shadelab
