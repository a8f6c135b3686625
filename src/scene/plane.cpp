// Planes and reflections.
#include "scene/plane.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace shadelab {

float Plane::signedDistance(glm::vec3 p) const {
  return glm::dot(normal, p) - offset;
}

Result<Plane> meshPlane(const Mesh& mesh) {
  if (mesh.triangleCount() == 0) return makeError("a mirror's mesh has no triangles");
  // The normal from the summed (area-weighted) triangle normals; it also picks the front side.
  glm::vec3 sum(0.0f);
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    glm::vec3 a = mesh.positions[mesh.indices[i]], b = mesh.positions[mesh.indices[i + 1]],
              c = mesh.positions[mesh.indices[i + 2]];
    sum += glm::cross(b - a, c - a);
  }
  float length = glm::length(sum);
  if (!(length > 0.0f)) return makeError("a mirror's mesh has no area");
  Plane plane{.normal = sum / length};
  Bounds bounds = computeBounds(mesh);
  plane.offset = glm::dot(plane.normal, bounds.center());
  float tolerance = 1e-4f * glm::length(bounds.size());
  for (glm::vec3 p : mesh.positions) {
    float d = std::abs(plane.signedDistance(p));
    if (d > tolerance)
      return makeError(
          "a planar mirror's mesh must be flat: a vertex lies {} off its plane (the planar "
          "reflection works for planes only)",
          d);
  }
  return plane;
}

Plane transformPlane(const Plane& plane, const glm::mat4& transform) {
  glm::vec3 point = glm::vec3(transform * glm::vec4(plane.normal * plane.offset, 1.0f));
  glm::vec3 normal =
      glm::normalize(glm::transpose(glm::inverse(glm::mat3(transform))) * plane.normal);
  return {.normal = normal, .offset = glm::dot(normal, point)};
}

glm::mat4 reflectionMatrix(const Plane& plane) {
  glm::vec3 n = plane.normal;
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] -= 2.0f * n[r] * n[c];
  m[3] = glm::vec4(2.0f * plane.offset * n, 1.0f);
  return m;
}

}  // namespace shadelab
