// Mesh utilities: bounds, normals, tangents, transforms.
#include "scene/mesh.h"

#include <cassert>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace shadelab {

Bounds computeBounds(const Mesh& mesh) {
  if (mesh.positions.empty()) return {};
  Bounds b{glm::vec3(std::numeric_limits<float>::max()),
           glm::vec3(-std::numeric_limits<float>::max())};
  for (const glm::vec3& p : mesh.positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

void computeNormals(Mesh& mesh) {
  std::vector<glm::vec3> sum(mesh.positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    // The cross product's length is twice the area: area weighting for free.
    glm::vec3 n =
        glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    sum[a] += n;
    sum[b] += n;
    sum[c] += n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (size_t i = 0; i < sum.size(); ++i) {
    float len = glm::length(sum[i]);
    mesh.normals[i] = len > 0.0f ? sum[i] / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

void computeTangents(Mesh& mesh) {
  assert(mesh.normals.size() == mesh.positions.size() && mesh.uvs.size() == mesh.positions.size());
  std::vector<glm::vec3> tan(mesh.positions.size(), glm::vec3(0.0f));
  std::vector<glm::vec3> bit(mesh.positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    glm::vec3 e1 = mesh.positions[i[1]] - mesh.positions[i[0]];
    glm::vec3 e2 = mesh.positions[i[2]] - mesh.positions[i[0]];
    glm::vec2 d1 = mesh.uvs[i[1]] - mesh.uvs[i[0]];
    glm::vec2 d2 = mesh.uvs[i[2]] - mesh.uvs[i[0]];
    float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-20f) continue;  // no UV area: contributes no direction
    float r = 1.0f / det;
    glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;
    glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;
    for (uint32_t v : i) {
      tan[v] += sdir;
      bit[v] += tdir;
    }
  }
  mesh.tangents.resize(mesh.positions.size());
  for (size_t v = 0; v < tan.size(); ++v) {
    glm::vec3 n = mesh.normals[v];
    glm::vec3 t = tan[v] - n * glm::dot(n, tan[v]);  // Gram-Schmidt
    float len = glm::length(t);
    if (!(len > 1e-12f)) {
      // Any unit vector perpendicular to n.
      glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
      t = glm::normalize(glm::cross(axis, n));
    } else {
      t /= len;
    }
    float w = glm::dot(glm::cross(n, t), bit[v]) < 0.0f ? -1.0f : 1.0f;
    mesh.tangents[v] = glm::vec4(t, w);
  }
}

void transformMesh(Mesh& mesh, const glm::mat4& transform) {
  glm::mat3 linear(transform);
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
  for (glm::vec3& p : mesh.positions) p = glm::vec3(transform * glm::vec4(p, 1.0f));
  for (glm::vec3& n : mesh.normals) n = glm::normalize(normalMatrix * n);
  for (glm::vec4& t : mesh.tangents) {
    glm::vec3 d = glm::normalize(linear * glm::vec3(t));
    float w = glm::determinant(linear) < 0.0f ? -t.w : t.w;
    t = glm::vec4(d, w);
  }
  if (glm::determinant(linear) < 0.0f) {
    // A mirroring transform flips winding; swap two corners to keep triangles front-facing.
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
      std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
  }
}

}  // namespace shadelab
