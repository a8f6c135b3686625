// The shadow tests' scene: a unit box standing on a floor, seen from above, lit by a sun, a spot
// or a point light; and where its shadow lies, by a ray from each floor point toward the light.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "base/color.h"
#include "scene/shapes.h"
#include "test_support.h"

namespace shadelab::shadow_test {

inline constexpr int kSize = 200;
inline constexpr float kAlbedo = 0.6f;
inline const glm::vec3 kBoxMin(-0.5f, 0.0f, -0.5f), kBoxMax(0.5f, 1.0f, 0.5f);

inline Light sun() {
  return {.color = glm::vec3(1.0f),
          .specular = glm::vec3(0.0f),
          .type = LightType::Directional,
          .direction = {1.0f, -0.7f, 0.5f}};
}
inline Light spotLight() {
  return {.position = {3.0f, 3.5f, 2.0f},
          .color = glm::vec3(30.0f),
          .specular = glm::vec3(0.0f),
          .type = LightType::Spot,
          .direction = {-3.0f, -3.5f, -2.0f},
          .angle = 0.9f,
          .softness = 0.1f};
}
inline Light pointLight() {
  return {.position = {-3.0f, 3.0f, 2.0f}, .color = glm::vec3(25.0f), .specular = glm::vec3(0.0f)};
}

inline Scene boxScene(const Light& light, bool box = true) {
  Scene scene;
  scene.camera = {
      .eye = {0.0f, 10.0f, 0.0f}, .target = {0.0f, 0.0f, 0.0f}, .up = {0.0f, 0.0f, -1.0f}};
  scene.lights = {light};
  scene.shadows = true;
  int material = scene.addMaterial({.technique = Technique::Phong, .color = glm::vec3(kAlbedo)});
  scene.root.add({.name = "floor",
                  .mesh = scene.addMesh(createPlane({.halfSize = 8.0f})),
                  .material = material});
  if (box)
    scene.root.add({.name = "box",
                    .local = glm::translate(glm::mat4(1.0f), {0.0f, 0.5f, 0.0f}),
                    .mesh = scene.addMesh(createCube({.halfSize = 0.5f})),
                    .material = material});
  return scene;
}

// The ray's entry into the box, if it enters it between tMin and tMax.
inline bool hitsBox(glm::vec3 origin, glm::vec3 dir, float tMin, float tMax) {
  for (int a = 0; a < 3; ++a) {
    float inv = 1.0f / dir[a];
    float t0 = (kBoxMin[a] - origin[a]) * inv, t1 = (kBoxMax[a] - origin[a]) * inv;
    if (inv < 0.0f) std::swap(t0, t1);
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
    if (tMax < tMin) return false;
  }
  return true;
}

struct Geometry {
  glm::mat4 inverse;
  std::optional<glm::vec3> floorAt(float x, float y) const {  // pixels from the top left
    glm::vec2 ndc(x / kSize * 2.0f - 1.0f, 1.0f - y / kSize * 2.0f);
    glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    glm::vec3 origin = glm::vec3(a) / a.w, dir = glm::normalize(glm::vec3(b) / b.w - origin);
    float t = -origin.y / dir.y;
    if (hitsBox(origin, dir, 0.0f, t - 1e-4f)) return std::nullopt;  // the box, not the floor
    return origin + dir * t;
  }
};

inline bool inShadow(const Light& l, glm::vec3 p) {
  if (l.type == LightType::Directional)
    return hitsBox(p, -glm::normalize(l.direction), 1e-4f, 1e9f);
  glm::vec3 to = l.position - p;
  return hitsBox(p, to, 1e-4f, 1.0f);
}

inline float litValue(const Light& l,
                      glm::vec3 p) {  // the floor's irradiance times albedo, unshadowed
  LightIncidence in = lightIncidence(l, p);
  return kAlbedo * l.color.x * std::max(0.0f, in.toLight.y) * in.falloff;
}

struct Check {
  int shadowed = 0, lit = 0;
  std::vector<std::string> failures;
};

inline Check checkShadow(const Image8& image, const Scene& scene) {
  Check check;
  const Light& l = scene.lights[0];
  Geometry g{glm::inverse(scene.camera.projection(1.0f) * scene.camera.view())};
  for (int py = 2; py < kSize - 2; ++py)
    for (int px = 2; px < kSize - 2; ++px) {
      auto centre = g.floorAt(px + 0.5f, py + 0.5f);
      if (!centre) continue;
      bool shadow = inShadow(l, *centre), clear = true;
      for (int dy = -2; dy <= 2 && clear; dy += 2)
        for (int dx = -2; dx <= 2 && clear; dx += 2) {
          auto near = g.floorAt(px + 0.5f + float(dx), py + 0.5f + float(dy));
          clear = near && inShadow(l, *near) == shadow;
        }
      if (!clear) continue;  // within 2 px of the shadow's edge (or of the box)
      int got = image.at(px, py)[0];
      int want = shadow ? 0 : linearToSrgb8(litValue(l, *centre)), lo = want, hi = want;
      for (float cy : {0.0f, 1.0f})  // how much the lit value changes across the pixel
        for (float cx : {0.0f, 1.0f})
          if (auto corner = g.floorAt(px + cx, py + cy); corner && !shadow) {
            lo = std::min(lo, int(linearToSrgb8(litValue(l, *corner))));
            hi = std::max(hi, int(linearToSrgb8(litValue(l, *corner))));
          }
      (shadow ? check.shadowed : check.lit)++;
      if (got < lo - 2 || got > hi + 2) {
        std::ostringstream s;
        s << "floor (" << centre->x << ", " << centre->z << ") pixel (" << px << ", " << py
          << "): got " << got << ", want " << want
          << (shadow ? " (in the box's shadow)" : " (lit)");
        check.failures.push_back(s.str());
      }
    }
  return check;
}

inline Result<Image8> raster(const Scene& scene, const std::string& shaderDir = test::shaderDir()) {
  return test::renderScene(scene,
                           {.shaderDir = shaderDir, .width = kSize, .height = kSize, .msaa = 1});
}

}  // namespace shadelab::shadow_test
