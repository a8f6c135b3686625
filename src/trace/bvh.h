// A bounding volume hierarchy over the world's triangles: the tracer's intersector where Embree
// is not (the web build), and on the desktop a second one that the tests hold to Embree's
// answers. Binned SAH build, stack traversal nearest child first, Möller–Trumbore triangles with
// Embree's conventions (u, v the weights of vertices 1 and 2; Ng = (v1 - v0) x (v2 - v0)).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/mesh.h"

namespace shadelab {

struct BvhHit {
  uint32_t geometry = 0, primitive = 0;
  float t = 0.0f, u = 0.0f, v = 0.0f;
  glm::vec3 ng{0.0f};  // unnormalized
};

class Bvh {
 public:
  // Whether a candidate hit counts (Embree's filter functions): false lets the ray through.
  using Filter = std::function<bool(uint32_t geometry, uint32_t primitive, float u, float v)>;

  // `meshes[g]`, in world space, is geometry g; `filtered[g]`: its hits go through the filter.
  void build(const std::vector<const Mesh*>& meshes, std::vector<bool> filtered, Filter filter);
  // The nearest hit with t in (0, tfar).
  bool intersect(glm::vec3 origin, glm::vec3 direction, float tfar, BvhHit& hit) const;
  // Whether any hit has t in (0, tfar).
  bool occluded(glm::vec3 origin, glm::vec3 direction, float tfar) const;

 private:
  struct Node {
    glm::vec3 min, max;
    uint32_t first = 0;  // a leaf's first triangle in tris_, else the second child's index
    uint32_t count = 0;  // a leaf's triangle count; 0 for an inner node (first child: next)
    uint8_t axis = 0;    // an inner node's split axis
  };
  struct Tri {
    glm::vec3 v0, e1, e2;  // e1 = v1 - v0, e2 = v2 - v0
    uint32_t geometry, primitive;
  };
  // The triangle's hit with t in (0, tfar), as Embree's Möller–Trumbore reports it.
  bool hitTriangle(const Tri& tri, glm::vec3 origin, glm::vec3 direction, float tfar, float& t,
                   float& u, float& v) const;
  template <bool kAny>
  bool traverse(glm::vec3 origin, glm::vec3 direction, float tfar, BvhHit* hit) const;
  uint32_t buildNode(std::vector<uint32_t>& order, uint32_t first, uint32_t count, int depth,
                     const std::vector<glm::vec3>& centroids, const std::vector<Bounds>& boxes);

  std::vector<Node> nodes_;
  std::vector<Tri> tris_;
  std::vector<bool> filtered_;
  Filter filter_;
};

}  // namespace shadelab
