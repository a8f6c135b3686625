// The tracer's shading: the shaders' equations on the CPU, one function per Technique (the
// table in shading.cpp), with Whitted-style recursion for what the rasterizer fakes.
#pragma once

#include <array>
#include <vector>

#include "base/pcg.h"
#include "scene/scene.h"
#include "trace/world.h"

namespace shadelab {

class RecordSink;

// One camera sample's walk: its random numbers and how many rays it cast.
struct Path {
  Pcg32& rng;
  uint64_t rays = 0;        // every ray: camera, bounce and shadow
  uint64_t shadowRays = 0;  // of them, shadow rays
  // Where the hits of materials a shader of their own shades go (trace/records.h; null: none
  // is), with the pixel this sample is of, what its light weighs in that pixel here (1/spp,
  // times the reflectances and transmissions on the way), the distance the path has come and
  // the angle a sample's footprint spreads by (its texture lookups' LOD).
  RecordSink* records = nullptr;
  uint32_t pixel = 0;
  glm::vec3 weight{1.0f};
  float travelled = 0.0f;
  float spread = 0.0f;
  // The shadow rays toward the point lights of the hit `castFor`, cast beforehand in a packet
  // (Shader::radiance16), by light: 1 blocked, 0 clear, -1 not cast (cast when asked).
  const Hit* castFor = nullptr;
  std::array<int8_t, kMaxLights> blocked{};
  // And what lightIncidence gave there for lights [0, incidences).
  std::array<LightIncidence, kMaxLights> incidence;
  size_t incidences = 0;
};

// Phong's specular factor (R.V)^shininess, or Blinn-Phong's (N.H)^shininess:
// shaders/common/lights.glsl's.
float specularFactor(bool blinn, glm::vec3 n, glm::vec3 toLight, glm::vec3 toEye, float shininess);

// The technique the tracer shades a material with: its own, or a custom shader's `traceAs`.
inline Technique tracedAs(const Material& m) {
  return m.technique == Technique::Custom ? m.traceAs : m.technique;
}

class Shader {
 public:
  Shader(const Scene& scene, const World& world);

  int lightCount() const { return int(lights_.size()); }
  // Light arriving along the ray; `primary`: a camera ray (it sees the background color).
  glm::vec3 radiance(const Ray& ray, int depth, bool primary, Path& path) const;
  // The same for World::kPacket camera rays at once: the rays traced as a packet, then the
  // shadow rays their hits cast toward each point light as packets, then each lane shaded as
  // radiance() shades it (its own path, its random numbers in the same order), so that every
  // lane's value is radiance()'s. Lanes not `active` are left alone.
  void radiance16(const bool* active, const Ray* rays, int depth, Path* const* paths,
                  glm::vec3* out) const;
  // With the scene's shadows on, how much of light l reaches the hit: 0 or 1 for a point (one
  // shadow ray), the fraction of its samples for an area light (Light::radius).
  float visibility(const Hit& h, const Light& l, const LightIncidence& in, Path& path) const;
  // The shading normal of a normal-mapped material (the interpolated one without a map).
  glm::vec3 mappedNormal(const Hit& h, const Material& m) const;
  // The normal technique t shades the hit with: the mapped one for a normal map, else h.n.
  glm::vec3 shadingNormal(const Hit& h, Technique t) const {
    return t == Technique::NormalMap ? mappedNormal(h, *h.surface->material) : h.n;
  }

 private:
  struct Shading;  // what every technique starts from at a hit
  // The light leaving the hit `h` (nullptr: the ray missed) back along the ray.
  glm::vec3 shade(const Ray& ray, const Hit* h, int depth, bool primary, Path& path) const;
  // Which point lights shading `h` will ask about with a shadow ray (those the shading normal
  // faces, with falloff), in `from`/`to` by light index; false for those it will not.
  void shadowRays(const Hit& h, bool* cast, glm::vec3* from, glm::vec3* to, Path& path) const;
  // lightIncidence of light l at the hit, as radiance16 found it if it did.
  LightIncidence incidence(const Hit& h, size_t l, const Path& path) const;
  // The ray from just off the hit toward a light `distance` away along `toLight` (unit).
  void shadowRay(const Hit& h, glm::vec3 toLight, float distance, glm::vec3& from,
                 glm::vec3& to) const;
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
  // bounce(), its light weighing `weight` in what the caller returns (for the records' weight).
  glm::vec3 weighted(const Hit& h, glm::vec3 direction, int depth, glm::vec3 weight,
                     Path& path) const;
  // Whether the hit's material is shaded by its own shader (the path records it).
  static bool recorded(const Hit& h, const Path& path);
  // The hit's record, to be shaded with its material's own shader (trace/shading_records.cpp):
  // black here, its color added to the pixel later.
  glm::vec3 record(const Ray& ray, const Hit& h, Path& path) const;

  const Scene& scene_;
  const World& world_;
  std::vector<Light> lights_;  // exposed, enabled, at most kMaxLights: as the rasterizer lights
};

}  // namespace shadelab
