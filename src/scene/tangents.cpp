// Tangent frames the way MikkTSpace (Morten Mikkelsen, 2008) defines them, written from its
// description: at every triangle corner, the face's dp/du projected into the vertex normal's
// tangent plane and normalized, weighted by the corner's angle; summed over the corners that
// share the vertex *and* the face's UV orientation; w is that orientation. A vertex used by
// faces of both orientations (mirrored UVs) is split in two. One step beyond MikkTSpace: on a UV
// seam (one point, two vertices with different UVs) the two sides are joined where the UV
// direction carries on across it (a sphere's wrap, the teapot's patch borders), so the frame
// does not jump there; where it turns (a rotated or mirrored UV island) each side keeps its own.
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <map>

#include <glm/geometric.hpp>

#include "scene/mesh.h"

namespace shadelab {

namespace {

struct Corner {
  glm::vec3 tangent{0.0f};  // projected, normalized, times the corner angle; zero if degenerate
  int orientation = 1;      // +1: counter-clockwise in (u, v up); -1: mirrored
};

glm::vec3 anyPerpendicular(glm::vec3 n) {
  glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}

// Per corner (3 per triangle): the face's tangent as that corner's vertex sees it.
std::vector<Corner> cornerTangents(const Mesh& mesh) {
  std::vector<Corner> corners(mesh.indices.size());
  for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
    const uint32_t* i = &mesh.indices[f];
    glm::vec3 p[3] = {mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]};
    // v flipped: our UVs run down the image, MikkTSpace's (and every baker's) run up it.
    glm::vec2 uv[3];
    for (int k = 0; k < 3; ++k) uv[k] = {mesh.uvs[i[k]].x, -mesh.uvs[i[k]].y};
    glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    glm::vec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
    float area = d1.x * d2.y - d2.x * d1.y;  // twice the signed UV area
    int orientation = area < 0.0f ? -1 : 1;
    bool degenerate = !(std::abs(area) > 1e-20f);
    glm::vec3 faceTangent = degenerate ? glm::vec3(0.0f) : (e1 * d2.y - e2 * d1.y) / area;
    for (int k = 0; k < 3; ++k) {
      Corner& c = corners[f + size_t(k)];
      c.orientation = orientation;
      glm::vec3 n = mesh.normals[i[k]];
      glm::vec3 t = faceTangent - n * glm::dot(n, faceTangent);
      float length = glm::length(t);
      glm::vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      float la = glm::length(a), lb = glm::length(b);
      if (!(length > 1e-20f) || !(la > 0.0f) || !(lb > 0.0f)) continue;
      float angle = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
      c.tangent = t / length * angle;
    }
  }
  return corners;
}

// Gives every vertex used by corners of both orientations a twin for its mirrored corners.
void splitMirroredVertices(Mesh& mesh, const std::vector<Corner>& corners) {
  size_t n = mesh.positions.size();
  std::vector<int> seen(n, 0);  // bit 1: +1 corners, bit 2: -1 corners
  for (size_t c = 0; c < corners.size(); ++c)
    seen[mesh.indices[c]] |= corners[c].orientation > 0 ? 1 : 2;
  std::vector<uint32_t> twin(n, 0);
  for (size_t v = 0; v < n; ++v) {
    if (seen[v] != 3) continue;
    twin[v] = uint32_t(mesh.positions.size());
    mesh.positions.push_back(mesh.positions[v]);
    mesh.normals.push_back(mesh.normals[v]);
    mesh.uvs.push_back(mesh.uvs[v]);
    if (!mesh.colors.empty()) mesh.colors.push_back(mesh.colors[v]);
  }
  for (size_t c = 0; c < corners.size(); ++c) {
    uint32_t v = mesh.indices[c];
    if (v < n && seen[v] == 3 && corners[c].orientation < 0) mesh.indices[c] = twin[v];
  }
}

// Joins the tangent sums of vertices at one point, with one normal and one orientation, whose
// directions agree within 45 degrees: the two sides of a seam the UVs run straight across.
void joinAcrossSeams(const Mesh& mesh, const std::vector<int>& orientation,
                     std::vector<glm::vec3>& sum) {
  Bounds b = computeBounds(mesh);
  float cell = 1e-5f * std::max(glm::length(b.size()), 1e-20f);
  std::map<std::array<int64_t, 3>, std::vector<uint32_t>> atPoint;
  for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
    glm::vec3 q = glm::round((mesh.positions[v] - b.min) / cell);
    atPoint[{int64_t(q.x), int64_t(q.y), int64_t(q.z)}].push_back(v);
  }
  std::vector<glm::vec3> joined = sum;
  for (const auto& [point, vertices] : atPoint) {
    if (vertices.size() < 2) continue;
    for (uint32_t a : vertices)
      for (uint32_t b2 : vertices) {
        if (a == b2 || orientation[a] != orientation[b2]) continue;
        if (glm::dot(mesh.normals[a], mesh.normals[b2]) < 0.999f) continue;
        float la = glm::length(sum[a]), lb = glm::length(sum[b2]);
        if (la > 0.0f && lb > 0.0f && glm::dot(sum[a], sum[b2]) > 0.7071f * la * lb)
          joined[a] += sum[b2];
      }
  }
  sum = std::move(joined);
}

}  // namespace

void computeTangents(Mesh& mesh) {
  assert(mesh.normals.size() == mesh.positions.size() && mesh.uvs.size() == mesh.positions.size());
  std::vector<Corner> corners = cornerTangents(mesh);
  splitMirroredVertices(mesh, corners);
  std::vector<glm::vec3> sum(mesh.positions.size(), glm::vec3(0.0f));
  std::vector<int> orientation(mesh.positions.size(), 1);
  for (size_t c = 0; c < corners.size(); ++c) {
    sum[mesh.indices[c]] += corners[c].tangent;
    orientation[mesh.indices[c]] = corners[c].orientation;
  }
  joinAcrossSeams(mesh, orientation, sum);
  mesh.tangents.resize(mesh.positions.size());
  for (size_t v = 0; v < sum.size(); ++v) {
    glm::vec3 n = mesh.normals[v];
    glm::vec3 t = sum[v] - n * glm::dot(n, sum[v]);
    float length = glm::length(t);
    // No UV direction at all (unused vertex, or UVs without area): any frame will do.
    t = length > 1e-12f ? t / length : anyPerpendicular(n);
    mesh.tangents[v] = glm::vec4(t, float(orientation[v]));
  }
}

}  // namespace shadelab
