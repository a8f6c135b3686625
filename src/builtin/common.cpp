// The common Params and assets.
#include "builtin/common.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "base/file.h"
#include "base/image_io.h"
#include "import/model.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/teapot.h"
#include "scene/transform.h"

namespace shadelab {

const LightKeys& lightKeys(int i) {
  static const std::vector<LightKeys> keys = [] {
    std::vector<LightKeys> k;
    for (int n = 0; n < kMaxLights; ++n) {
      std::string prefix = fmt::format("light{}.", n);
      k.push_back({{prefix + "pos"},
                   {prefix + "color"},
                   {prefix + "specular"},
                   {prefix + "on"},
                   {prefix + "type"},
                   {prefix + "direction"},
                   {prefix + "angle"},
                   {prefix + "softness"},
                   {prefix + "radius"}});
    }
    return k;
  }();
  assert(i >= 0 && i < kMaxLights);
  return keys[size_t(i)];
}

void declareCommonParams(Params& p, const CommonDefaults& d) {
  p.addVec3(kCameraEye, d.eye, -1000.0f, 1000.0f, "camera position, world space");
  p.addVec3(kCameraTarget, d.target, -1000.0f, 1000.0f, "point the camera looks at");
  p.addVec3(kCameraUp, d.up, -1.0f, 1.0f, "camera up direction (need not be unit)");
  p.addFloat(kCameraFov, d.fov, 0.05f, 3.0f, "vertical field of view, radians");
  assert(d.lights.size() <= size_t(kMaxLights));
  for (size_t i = 0; i < d.lights.size(); ++i) {
    const LightDefaults& l = d.lights[i];
    const LightKeys& k = lightKeys(int(i));
    p.addVec3(k.pos, l.position, -1000.0f, 1000.0f, "point light position, world space");
    p.addColor(k.color, l.color, 1000.0f,
               d.specular ? "point light diffuse intensity (linear RGB)"
                          : "point light intensity (linear RGB)");
    if (d.specular)
      p.addColor(k.specular, l.specular.value_or(l.color), 1000.0f,
                 "point light specular intensity (linear RGB)");
    p.addBool(k.on, l.on, "light on/off");
    p.addChoice(k.type, kLightTypeNames[int(l.type)],
                {std::begin(kLightTypeNames), std::end(kLightTypeNames)},
                "point (1/d^2), spot (a point light in a cone) or directional (no falloff)");
    p.addVec3(k.direction, l.direction, -1.0f, 1.0f,
              "spot: the cone's axis; directional: where the light travels (world space)");
    p.addFloat(k.angle, l.angle, 0.01f, 1.5f, "spot: the cone's outer half-angle, radians");
    p.addFloat(k.softness, l.softness, 0.0f, 1.0f,
               "spot: the fraction of the angle over which the cone fades out");
    p.addFloat(k.radius, l.radius, 0.0f, 100.0f,
               "soft shadows: a sphere's radius (point, spot) or the sun disc's angular "
               "radius in radians (directional); 0: hard");
  }
  p.addFloat(kExposure, d.exposure, 0.0f, 1000.0f, "multiplies every light's color");
  p.addBool(kShadows, d.shadows, "shadows: the tracer's shadow rays, the rasterizer's shadow maps");
  p.addInt(kShadowSize, d.shadowMap.mapSize, 16, 8192,
           "rasterizer: texels a side of each shadow map (a point light has six)");
  p.addFloat(kShadowBias, d.shadowMap.bias, 0.0f, 50.0f,
             "rasterizer: shadow lookups move this many map texels toward the light");
  p.addFloat(kShadowNormalOffset, d.shadowMap.normalOffset, 0.0f, 50.0f,
             "rasterizer: ... and this many along the surface normal (against acne)");
  p.addInt(kShadowPcf, d.shadowMap.pcf, 1, 15,
           "rasterizer: shadow filter kernel side (odd; 1: one 2x2 comparison)");
  p.addInt(kShadowSamples, d.shadowMap.areaSamples, 1, 1024,
           "tracer: shadow rays per area light (radius > 0) at each hit");
  p.addChoice(kShadowDebug, kShadowDebugNames[int(d.shadowMap.debug)],
              {std::begin(kShadowDebugNames), std::end(kShadowDebugNames)},
              "rasterizer: show a light's shadow map, its map's frusta or its lit mask");
  p.addInt(kShadowDebugLight, d.shadowMap.debugLight, 0, kMaxLights - 1,
           "rasterizer: the light (among those on) the shadow debug view shows");
  if (d.mesh)
    p.addPath(kMesh, "OBJ, glTF or GLB file shown instead of the teapot (empty: Newell's teapot)");
}

void applyCommonParams(Scene& scene, const Params& p) {
  scene.camera.eye = p.get(kCameraEye);
  scene.camera.target = p.get(kCameraTarget);
  scene.camera.up = p.get(kCameraUp);
  scene.camera.fovY = p.get(kCameraFov);
  scene.exposure = p.get(kExposure);
  scene.shadows = p.get(kShadows);
  scene.shadowSettings = {.mapSize = p.get(kShadowSize),
                          .bias = p.get(kShadowBias),
                          .normalOffset = p.get(kShadowNormalOffset),
                          .pcf = p.get(kShadowPcf),
                          .areaSamples = p.get(kShadowSamples),
                          .debugLight = p.get(kShadowDebugLight)};
  for (int v = 0; v < int(std::size(kShadowDebugNames)); ++v)
    if (p.get(kShadowDebug) == kShadowDebugNames[v]) scene.shadowSettings.debug = ShadowDebug(v);
  scene.lights.clear();
  for (int i = 0; i < kMaxLights; ++i) {
    const LightKeys& k = lightKeys(i);
    if (!p.has(k.pos)) break;
    Light& l = scene.lights.emplace_back();
    l.position = p.get(k.pos);
    l.color = p.get(k.color);
    l.specular = p.has(k.specular) ? p.get(k.specular) : l.color;
    l.enabled = p.get(k.on);
    const std::string& type = p.get(k.type);
    for (int t = 0; t < int(std::size(kLightTypeNames)); ++t)
      if (type == kLightTypeNames[t]) l.type = LightType(t);
    l.direction = p.get(k.direction);
    l.angle = p.get(k.angle);
    l.softness = p.get(k.softness);
    l.radius = p.get(k.radius);
  }
}

void spinSpinner(Scene& scene, const Params& p, float t, glm::vec3 offset) {
  if (Node* spinner = findNode(scene.root, "spinner"))
    spinner->local = translate(offset) * rotate(p.get(kSpin) * t, {0.0f, 1.0f, 0.0f});
}

void animateSpinner(Scene& scene, const Params& p, float t) {
  spinSpinner(scene, p, t);
}

void animateOrbitingLights(Scene& scene, const Params& p, float t) {
  glm::mat4 orbit = rotate(p.get(kOrbit) * t, {0.0f, 1.0f, 0.0f});
  for (Light& l : scene.lights) {
    l.position = glm::vec3(orbit * glm::vec4(l.position, 1.0f));
    l.direction = glm::mat3(orbit) * l.direction;
  }
}

void declareSkyParams(Params& p) {
  p.addPath(kSkyFile,
            "sky: a 2:1 equirectangular .hdr/.png, or six faces as a pattern with '*' for "
            "px nx py ny pz nz (empty: procedural)");
  p.addVec3(kSkySun, SkyDesc{}.sunDirection, -1.0f, 1.0f,
            "direction toward the procedural sky's sun");
  p.addFloat(kSkyIntensity, 1.0f, 0.0f, 100.0f, "multiplies the sky's radiance");
}

Result<void> applySkyParams(Scene& scene, const Params& p) {
  const std::string& file = p.get(kSkyFile);
  if (file.empty()) {
    glm::vec3 sun = p.get(kSkySun);
    if (!(glm::length(sun) > 0.0f)) return makeError("sky.sun: must not be the zero vector");
    scene.environment = createSky({.sunDirection = sun});
  } else {
    auto env = loadEnvironment(file);
    if (!env) return makeError("sky.file: {}", env.error().message);
    scene.environment = std::move(*env);
  }
  scene.environment.intensity = p.get(kSkyIntensity);
  return {};
}

Result<Node> createHeroNode(Scene& scene, const Params& params, const std::string& name,
                            float scale, const Material& material,
                            std::vector<std::string>& warnings) {
  Node node{.name = name, .local = shadelab::scale(glm::vec3(scale))};
  const std::string& path = params.get(kMesh);
  int defaultMaterial = scene.addMaterial(material);
  if (path.empty()) {
    node.mesh = scene.addMesh(createTeapot());
    node.material = defaultMaterial;
    return node;
  }
  auto model = importModel(scene, path, material, defaultMaterial, warnings);
  if (!model) return makeError("mesh: {}", model.error().message);
  // The largest extent matches the teapot's (6.43 wide).
  if (auto r = fitModel(scene, *model, 6.43f); !r)
    return makeError("mesh: {}: {}", path, r.error().message);
  node.add(std::move(*model));
  return node;
}

Node withMaterials(Scene& scene, const Node& node, const std::function<void(Material&)>& edit) {
  Node copy = node;
  std::map<int, int> remap;  // old material -> its edited copy
  std::function<void(Node&)> visit = [&](Node& n) {
    if (n.material >= 0) {
      auto [it, fresh] = remap.emplace(n.material, 0);
      if (fresh) {
        Material m = scene.materials[size_t(n.material)];
        edit(m);
        it->second = scene.addMaterial(std::move(m));
      }
      n.material = it->second;
    }
    for (Node& child : n.children) visit(child);
  };
  visit(copy);
  return copy;
}

Result<void> addWoodFloor(Scene& scene, const Params& p, const WoodFloorDesc& desc) {
  Material material = desc.material;
  if (p.has(kFloorTexture)) {
    auto wood = addTextureParam(scene, p, kFloorTexture, WoodDesc{});
    if (!wood) return wood.error();
    material.texture = *wood;
  } else {
    material.texture = addProceduralTexture(scene, WoodDesc{});
  }
  scene.root.add(
      {.name = "floor",
       .local = translate(desc.offset),
       .mesh = scene.addMesh(createPlane({.halfSize = desc.halfSize, .uvRepeat = desc.uvRepeat})),
       .material = scene.addMaterial(material)});
  return {};
}

int addProceduralTexture(Scene& scene, const TextureRecipe& recipe) {
  assert(!std::holds_alternative<ImageFileDesc>(recipe));
  auto texture = createTexture(recipe);
  assert(texture);
  return scene.addTexture(std::move(*texture));
}

Result<int> addTextureParam(Scene& scene, const Params& params, const StringKey& param,
                            const TextureRecipe& fallback) {
  const std::string& path = params.get(param);
  if (path.empty()) return addProceduralTexture(scene, fallback);
  auto texture = createTexture(ImageFileDesc{.path = path});
  if (!texture) return makeError("{}: {}", param.name, texture.error().message);
  return scene.addTexture(std::move(*texture));
}

}  // namespace shadelab
