// Planes: the plane of a flat mesh, moved by a transform, and the reflection about it (mirrors).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "base/error.h"
#include "scene/mesh.h"

namespace shadelab {

// Points x with dot(normal, x) == offset; normal is unit length and marks the front side.
struct Plane {
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  float offset = 0.0f;
  float signedDistance(glm::vec3 p) const;
  // (normal, -offset): dot(asVec4(), vec4(x, 1)) is the signed distance, as gl_ClipDistance wants.
  glm::vec4 asVec4() const { return {normal, -offset}; }
};

// The plane all of a mesh's vertices lie in, facing along its normals; an error when the mesh
// is empty, degenerate or not flat (a vertex further than 1e-4 of its size off the plane).
Result<Plane> meshPlane(const Mesh& mesh);
Plane transformPlane(const Plane& plane, const glm::mat4& transform);
// x -> x - 2 (n.x - offset) n: slide 40's duplicated scene, seen through the mirror.
glm::mat4 reflectionMatrix(const Plane& plane);

}  // namespace shadelab
