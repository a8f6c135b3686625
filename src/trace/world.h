// The tracer's world: every drawn node's mesh (and every fur shell) in world space, in one
// Embree scene (or, where the build has no Embree, our BVH: trace/bvh.h), with the hit queries
// shading asks.
#pragma once

#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "base/error.h"
#include "scene/scene.h"
#include "trace/bvh.h"
#include "trace/tracer.h"  // Intersector

// Embree's handles (embree3/rtcore.h), which only world.cpp includes.
struct RTCDeviceTy;
struct RTCSceneTy;

namespace shadelab {

// One node's mesh in world space, with what shading needs per vertex; a fur shell too.
struct Surface {
  const Material* material = nullptr;
  int materialIndex = -1;  // in Scene::materials; -1: the default one
  std::string node;        // the node's name
  Mesh mesh;
  int shell = 0;        // fur: 0 is the skin
  float height = 0.0f;  // fur: the shell's height h = shell / shells
  const Texture* strands = nullptr;
};

struct Ray {
  glm::vec3 origin, direction;
};
// The camera ray through `ndc` (x right, y up, in [-1, 1]) of a view whose inverse
// projection * view is `inverse`: from the near plane toward the far one, unit. Inline: a Ray
// returned through memory by a call stalled the packet's next load of it.
inline Ray cameraRay(const glm::mat4& inverse, glm::vec2 ndc) {
  glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  glm::vec3 origin = glm::vec3(a) / a.w;
  return {origin, glm::normalize(glm::vec3(b) / b.w - origin)};
}

struct Hit {
  const Surface* surface = nullptr;
  float t = 0.0f;
  glm::vec3 p, n, geometric;  // n: interpolated, both facing the ray
  glm::vec2 uv;
  glm::vec4 tangent{0.0f};  // where the material has a normal map or its own shader
  glm::vec4 color{1.0f};    // the mesh's vertex color; white where it has none
  uint32_t triangle = 0;    // in the surface's mesh
  bool front = true;
};

class World {
 public:
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

  // Fails when Embree cannot take the scene, or Embree is asked for in a build without it.
  Result<void> build(const Scene& scene, Intersector with = Intersector::Default);
  static bool hasEmbree();
  // The scene's surfaces, where they are those built (the same meshes in the same places): their
  // materials then taken from `scene`, which must outlive the world; false otherwise.
  bool rebind(const Scene& scene);

  // The nearest hit along the ray, if any.
  bool intersect(const Ray& ray, Hit& h) const;
  // Whether anything lies between `from` and `to` (shadow rays).
  bool occluded(glm::vec3 from, glm::vec3 to) const;

  // kPacket rays at once, through Embree's packet traversal (rtcIntersect16, rtcOccluded16; the
  // BVH takes them one by one): the same answers as the calls above, ray by ray. Lanes not `active`
  // are neither traced nor written. `coherent`: the rays start close together and point alike (a
  // tile's camera rays).
  static constexpr int kPacket = 16;
  void intersect16(const bool* active, const Ray* rays, Hit* hits, bool* found,
                   bool coherent) const;
  void occluded16(const bool* active, const glm::vec3* from, const glm::vec3* to,
                  bool* blocked) const;
  // A ray origin just off the surface, on the side `direction` leaves by.
  glm::vec3 offset(const Hit& h, glm::vec3 direction) const {
    return h.p + h.geometric * (glm::dot(direction, h.geometric) > 0.0f ? 1.0f : -1.0f) * epsilon_;
  }
  // The diagonal of the world's bounds.
  float extent() const { return extent_; }

 private:
  // The Hit of a ray Embree found to hit triangle `primID` of geometry `geomID` at `t`.
  void fillHit(const Ray& ray, unsigned geomID, unsigned primID, float u, float v, glm::vec3 ng,
               float t, Hit& h) const;
  bool intersectEmbree(const Ray& ray, Hit& h) const;

  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
  Intersector with_ = Intersector::Bvh;
  Bvh bvh_;
  std::vector<Surface> surfaces_;  // by geometry ID; not resized once geometry exists
  float epsilon_ = 1e-4f;          // ray offset, scaled to the scene
  float extent_ = 1.0f;
};

// Bilinear, repeating; sRGB textures decoded to linear as the GPU does (raw: the bytes / 255).
glm::vec3 sampleTexture(const Texture& t, glm::vec2 uv, bool raw = false);

}  // namespace shadelab
