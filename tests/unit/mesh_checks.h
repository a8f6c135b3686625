// Mesh checks shared by the shape, teapot and OBJ tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "scene/mesh.h"

namespace shadelab::test {

inline bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Every attribute present and finite, normals unit length, indices in range, every triangle wound
// so that its face normal agrees with its vertex normals.
inline void expectWellFormed(const Mesh& m, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  ASSERT_GT(m.indices.size(), 0u);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    ASSERT_TRUE(finite(m.positions[i]) && finite(m.normals[i])) << "vertex " << i;
    ASSERT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-4f) << "vertex " << i;
    ASSERT_TRUE(std::isfinite(m.uvs[i].x) && std::isfinite(m.uvs[i].y)) << "vertex " << i;
  }
  int disagreeing = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    ASSERT_LT(std::max({a, b, c}), m.positions.size());
    glm::vec3 face = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    ASSERT_GT(glm::length(face), 0.0f) << "degenerate triangle " << t / 3;
    glm::vec3 n = m.normals[a] + m.normals[b] + m.normals[c];
    if (glm::dot(face, n) <= 0.0f) ++disagreeing;
  }
  EXPECT_EQ(disagreeing, 0) << "triangles wound against their normals";
  if (!m.tangents.empty()) {
    ASSERT_EQ(m.tangents.size(), m.positions.size());
    for (size_t i = 0; i < m.tangents.size(); ++i) {
      glm::vec3 t(m.tangents[i]);
      ASSERT_TRUE(finite(t)) << "tangent " << i;
      EXPECT_NEAR(glm::length(t), 1.0f, 1e-4f) << "tangent " << i;
      EXPECT_NEAR(glm::dot(t, m.normals[i]), 0.0f, 1e-4f) << "tangent " << i;
      EXPECT_EQ(std::abs(m.tangents[i].w), 1.0f) << "tangent " << i;
    }
  }
}

// Edges of the mesh after welding positions closer than `eps`; value = number of triangles.
inline std::map<std::pair<uint32_t, uint32_t>, int> weldedEdges(const Mesh& m, float eps,
                                                                std::vector<glm::vec3>& welded) {
  std::vector<uint32_t> id(m.positions.size());
  std::unordered_map<long long, std::vector<uint32_t>> grid;
  auto cell = [&](glm::vec3 p, int dx, int dy, int dz) {
    long long x = std::llround(std::floor(p.x / eps)) + dx,
              y = std::llround(std::floor(p.y / eps)) + dy,
              z = std::llround(std::floor(p.z / eps)) + dz;
    return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL);
  };
  for (size_t i = 0; i < m.positions.size(); ++i) {
    glm::vec3 p = m.positions[i];
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz)
          for (uint32_t w : grid[cell(p, dx, dy, dz)])
            if (glm::distance(welded[w], p) < eps) {
              found = int(w);
              break;
            }
    if (found < 0) {
      found = int(welded.size());
      welded.push_back(p);
      grid[cell(p, 0, 0, 0)].push_back(uint32_t(found));
    }
    id[i] = uint32_t(found);
  }
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = id[m.indices[t + k]], b = id[m.indices[t + (k + 1) % 3]];
      if (a != b) ++edges[{std::min(a, b), std::max(a, b)}];
    }
  return edges;
}

}  // namespace shadelab::test
