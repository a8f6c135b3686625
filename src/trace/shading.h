// The tracer's shading: the shaders' equations on the CPU, one function per Technique (the
// table in shading.cpp), with Whitted-style recursion for what the rasterizer fakes.
#pragma once

#include <vector>

#include "base/pcg.h"
#include "scene/scene.h"
#include "trace/world.h"

namespace shadelab {

// One camera sample's walk: its random numbers and how many rays it cast.
struct Path {
  Pcg32& rng;
  uint64_t rays = 0;
};

// Phong's specular factor (R.V)^shininess, or Blinn-Phong's (N.H)^shininess:
// shaders/common/lights.glsl's.
float specularFactor(bool blinn, glm::vec3 n, glm::vec3 toLight, glm::vec3 toEye, float shininess);

class Shader {
 public:
  Shader(const Scene& scene, const World& world);

  // Light arriving along the ray; `primary`: a camera ray (it sees the background color).
  glm::vec3 radiance(const Ray& ray, int depth, bool primary, Path& path) const;
  // With the scene's shadows on, how much of light l reaches the hit: 0 or 1 for a point (one
  // shadow ray), the fraction of its samples for an area light (Light::radius).
  float visibility(const Hit& h, const Light& l, const LightIncidence& in, Path& path) const;
  // The shading normal of a normal-mapped material (the interpolated one without a map).
  glm::vec3 mappedNormal(const Hit& h, const Material& m) const;

 private:
  struct Shading;  // what every technique starts from at a hit
  using ShadeFn = glm::vec3 (Shader::*)(const Shading&, int depth, Path& path) const;
  static const ShadeFn kTechniques[];

  glm::vec3 shadeDiffuse(const Shading& s, int depth, Path& path) const;
  glm::vec3 shadePhong(const Shading& s, int depth, Path& path) const;
  glm::vec3 shadeEnvironmentMap(const Shading& s, int depth, Path& path) const;
  glm::vec3 shadePlanarMirror(const Shading& s, int depth, Path& path) const;
  glm::vec3 shadeNormalMap(const Shading& s, int depth, Path& path) const;
  glm::vec3 shadeFur(const Shading& s, int depth, Path& path) const;

  glm::vec3 phong(const Shading& s, glm::vec3 n, glm::vec3 albedo, Path& path) const;
  glm::vec3 diffuse(const Hit& h, glm::vec3 albedo, Path& path) const;
  // Whether something lies between the hit and `distance` along `toLight` (unit).
  bool occluded(const Hit& h, glm::vec3 toLight, float distance, Path& path) const;
  glm::vec3 reflected(const Shading& s, glm::vec3 n, glm::vec3 surface, int depth,
                      Path& path) const;
  glm::vec3 bounce(const Hit& h, glm::vec3 direction, int depth, Path& path) const;

  const Scene& scene_;
  const World& world_;
  std::vector<Light> lights_;  // exposed, enabled, at most kMaxLights: as the rasterizer lights
};

}  // namespace shadelab
