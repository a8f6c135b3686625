// Mesh: plain triangle data (positions, normals, UVs, tangents, indices), testable without GL.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/recipes.h"

namespace shadelab {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // unit length, one per position
  std::vector<glm::vec2> uvs;       // one per position
  std::vector<glm::vec4> tangents;  // xyz unit tangent, w = handedness (+-1); may be empty
  std::vector<glm::vec4> colors;    // linear RGBA per position, multiplying the material's
                                    // color (a model's vertex colors); may be empty: white
  std::vector<uint32_t> indices;    // three per triangle, counter-clockwise seen from outside
  MeshRecipe recipe;                // the built-in shape it was made as, if it was

  size_t vertexCount() const { return positions.size(); }
  size_t triangleCount() const { return indices.size() / 3; }
  bool operator==(const Mesh&) const = default;
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 size() const { return max - min; }
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 corner(int i) const {  // i = 0..7: bit 0 picks max.x, bit 1 max.y, bit 2 max.z
    return {(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
  }
};

Bounds computeBounds(const Mesh& mesh);
// Area-weighted vertex normals from the triangles; vertices on no triangle get (0, 1, 0).
void computeNormals(Mesh& mesh);
// Per-vertex tangents as MikkTSpace defines them (src/scene/tangents.cpp): xyz = dp/du in the
// normal's tangent plane, w = +-1 so that w * cross(N, T) is dp/dv with v running *up* the
// image (the convention normal maps are baked in; our UVs run down it). Vertices shared by
// triangles of opposite UV orientation (mirrored UVs) are split, so the mesh may grow.
void computeTangents(Mesh& mesh);
// Applies a transform to positions, normals and tangents (normals by the inverse transpose); the
// mesh is no longer its recipe's.
void transformMesh(Mesh& mesh, const glm::mat4& transform);

}  // namespace shadelab
