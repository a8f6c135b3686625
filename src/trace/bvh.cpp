// The BVH (trace/bvh.h): binned SAH over the triangles' centroids, leaves of up to 4 triangles.
#include "trace/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace shadelab {

namespace {

constexpr int kBins = 12;
constexpr uint32_t kLeafSize = 4;
constexpr int kMaxDepth = 60;  // deeper nodes are leaves: the traversal's stack holds 64

float area(const Bounds& b) {
  glm::vec3 d = glm::max(b.max - b.min, glm::vec3(0.0f));
  return d.x * d.y + d.y * d.z + d.z * d.x;
}

Bounds empty() {
  return {glm::vec3(std::numeric_limits<float>::max()),
          glm::vec3(std::numeric_limits<float>::lowest())};
}

void grow(Bounds& b, const Bounds& o) {
  b.min = glm::min(b.min, o.min);
  b.max = glm::max(b.max, o.max);
}

// The ray's entry into the box, if it enters before tfar (the slab test).
bool enters(const glm::vec3& lo, const glm::vec3& hi, glm::vec3 origin, glm::vec3 inverse,
            float tfar) {
  glm::vec3 a = (lo - origin) * inverse, b = (hi - origin) * inverse;
  glm::vec3 near = glm::min(a, b), far = glm::max(a, b);
  float t0 = std::max(std::max(near.x, near.y), std::max(near.z, 0.0f));
  float t1 = std::min(std::min(far.x, far.y), std::min(far.z, tfar));
  return t0 <= t1;
}

}  // namespace

void Bvh::build(const std::vector<const Mesh*>& meshes, std::vector<bool> filtered, Filter filter) {
  filtered_ = std::move(filtered);
  filter_ = std::move(filter);
  std::vector<Tri> all;
  std::vector<Bounds> boxes;
  std::vector<glm::vec3> centroids;
  for (uint32_t g = 0; g < meshes.size(); ++g) {
    const Mesh& m = *meshes[g];
    for (uint32_t p = 0; p < m.triangleCount(); ++p) {
      const uint32_t* i = &m.indices[size_t(p) * 3];
      glm::vec3 a = m.positions[i[0]], b = m.positions[i[1]], c = m.positions[i[2]];
      all.push_back({a, b - a, c - a, g, p});
      boxes.push_back({glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))});
      centroids.push_back((a + b + c) / 3.0f);
    }
  }
  nodes_.clear();
  tris_.clear();
  if (all.empty()) return;
  std::vector<uint32_t> order(all.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  nodes_.reserve(2 * all.size() / kLeafSize + 1);
  buildNode(order, 0, uint32_t(order.size()), 0, centroids, boxes);
  tris_.reserve(all.size());
  for (uint32_t i : order) tris_.push_back(all[i]);
}

namespace {

struct BinSplit {
  float cost = std::numeric_limits<float>::max();
  int axis = -1, split = 0;
};

// The triangles binned by centroid along `axis` over the centres' bounds; `best` becomes the
// plane between two bins where the summed area times count is least, if it beats `best`.
void cheapestPlane(std::span<const uint32_t> tris, int axis, const Bounds& centres,
                   const std::vector<glm::vec3>& centroids, const std::vector<Bounds>& boxes,
                   BinSplit& best) {
  std::array<Bounds, kBins> bins;
  bins.fill(empty());
  std::array<uint32_t, kBins> counts{};
  float scale = float(kBins) / (centres.max[axis] - centres.min[axis]);
  for (uint32_t t : tris) {
    int b = std::min(kBins - 1, int((centroids[t][axis] - centres.min[axis]) * scale));
    grow(bins[size_t(b)], boxes[t]);
    ++counts[size_t(b)];
  }
  std::array<float, kBins> leftCost{};
  Bounds left = empty();
  uint32_t n = 0;
  for (int b = 0; b < kBins - 1; ++b) {
    grow(left, bins[size_t(b)]);
    n += counts[size_t(b)];
    leftCost[size_t(b)] = n ? area(left) * float(n) : 0.0f;
  }
  Bounds right = empty();
  n = 0;
  for (int b = kBins - 1; b > 0; --b) {
    grow(right, bins[size_t(b)]);
    n += counts[size_t(b)];
    float cost = leftCost[size_t(b - 1)] + (n ? area(right) * float(n) : 0.0f);
    if (cost < best.cost) best = {cost, axis, b};
  }
}

}  // namespace

uint32_t Bvh::buildNode(std::vector<uint32_t>& order, uint32_t first, uint32_t count, int depth,
                        const std::vector<glm::vec3>& centroids, const std::vector<Bounds>& boxes) {
  uint32_t index = uint32_t(nodes_.size());
  nodes_.push_back({});
  Bounds box = empty(), centres = empty();
  for (uint32_t i = first; i < first + count; ++i) {
    grow(box, boxes[order[i]]);
    grow(centres, {centroids[order[i]], centroids[order[i]]});
  }
  nodes_[index].min = box.min;
  nodes_[index].max = box.max;
  auto leaf = [&] {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  };
  if (count <= kLeafSize || depth >= kMaxDepth) return leaf();
  // The cheapest of the bins' planes on each axis (surface area heuristic).
  BinSplit best;
  glm::vec3 extent = centres.max - centres.min;
  for (int axis = 0; axis < 3; ++axis)
    if (extent[axis] > 0.0f)
      cheapestPlane({order.data() + first, count}, axis, centres, centroids, boxes, best);
  const int bestAxis = best.axis, bestSplit = best.split;
  uint32_t half = count / 2;
  if (bestAxis >= 0) {
    float scale = float(kBins) / extent[bestAxis];
    auto mid =
        std::partition(order.begin() + first, order.begin() + first + count, [&](uint32_t t) {
          return std::min(kBins - 1, int((centroids[t][bestAxis] - centres.min[bestAxis]) *
                                         scale)) < bestSplit;
        });
    half = uint32_t(mid - (order.begin() + first));
  }
  if (half == 0 || half == count) half = count / 2;  // every centroid in one bin: by count
  nodes_[index].axis = uint8_t(std::max(bestAxis, 0));
  buildNode(order, first, half, depth + 1, centroids, boxes);
  uint32_t second = buildNode(order, first + half, count - half, depth + 1, centroids, boxes);
  nodes_[index].first = second;
  nodes_[index].count = 0;
  return index;
}

bool Bvh::hitTriangle(const Tri& tri, glm::vec3 origin, glm::vec3 direction, float tfar, float& t,
                      float& u, float& v) const {
  glm::vec3 p = glm::cross(direction, tri.e2);
  float det = glm::dot(tri.e1, p);
  if (det == 0.0f) return false;
  float inverse = 1.0f / det;
  glm::vec3 s = origin - tri.v0;
  u = glm::dot(s, p) * inverse;
  if (u < 0.0f || u > 1.0f) return false;
  glm::vec3 q = glm::cross(s, tri.e1);
  v = glm::dot(direction, q) * inverse;
  if (v < 0.0f || u + v > 1.0f) return false;
  t = glm::dot(tri.e2, q) * inverse;
  return t > 0.0f && t <= tfar;
}

template <bool kAny>
bool Bvh::traverse(glm::vec3 origin, glm::vec3 direction, float tfar, BvhHit* hit) const {
  if (nodes_.empty()) return false;
  glm::vec3 inverse = 1.0f / direction;
  uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  bool found = false;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!enters(node.min, node.max, origin, inverse, tfar)) continue;
    if (node.count == 0) {
      uint32_t near = uint32_t(&node - nodes_.data()) + 1, far = node.first;
      if (direction[node.axis] < 0.0f) std::swap(near, far);
      stack[top++] = far;
      stack[top++] = near;
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      const Tri& tri = tris_[i];
      float t, u, v;
      if (!hitTriangle(tri, origin, direction, tfar, t, u, v)) continue;
      if (filtered_[tri.geometry] && !filter_(tri.geometry, tri.primitive, u, v)) continue;
      if (kAny) return true;
      found = true;
      tfar = t;
      *hit = {tri.geometry, tri.primitive, t, u, v, glm::cross(tri.e1, tri.e2)};
    }
  }
  return found;
}

bool Bvh::intersect(glm::vec3 origin, glm::vec3 direction, float tfar, BvhHit& hit) const {
  return traverse<false>(origin, direction, tfar, &hit);
}

bool Bvh::occluded(glm::vec3 origin, glm::vec3 direction, float tfar) const {
  return traverse<true>(origin, direction, tfar, nullptr);
}

}  // namespace shadelab
