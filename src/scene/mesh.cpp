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

void transformMesh(Mesh& mesh, const glm::mat4& transform) {
  mesh.recipe = {};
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
