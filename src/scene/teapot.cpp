// Teapot tessellation: evaluate each Bezier patch and its derivatives on a regular grid.
#include "scene/teapot.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "scene/teapot_data.h"

namespace shadelab {

namespace {

// Cubic Bernstein basis and its derivative at t.
std::array<float, 4> bernstein(float t) {
  float s = 1.0f - t;
  return {s * s * s, 3.0f * t * s * s, 3.0f * t * t * s, t * t * t};
}

std::array<float, 4> bernsteinDerivative(float t) {
  float s = 1.0f - t;
  return {-3.0f * s * s, 3.0f * s * s - 6.0f * t * s, 6.0f * t * s - 3.0f * t * t, 3.0f * t * t};
}

// Newell's data is z-up; ours is y-up: (x, y, z) -> (x, z, -y), a rotation about x.
glm::vec3 controlPoint(int patch, int row, int col) {
  const float* p = teapot_data::kVertices[teapot_data::kPatches[patch][row * 4 + col]];
  return {p[0], p[2], -p[1]};
}

struct PatchSample {
  glm::vec3 position, du, dv;
};

// S(u, v) = sum_i sum_j B_i(v) B_j(u) P_ij, with u along a row and v down the columns.
PatchSample evaluate(int patch, float u, float v) {
  auto bu = bernstein(u), bv = bernstein(v);
  auto du = bernsteinDerivative(u), dv = bernsteinDerivative(v);
  PatchSample s{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      glm::vec3 p = controlPoint(patch, i, j);
      s.position += bv[i] * bu[j] * p;
      s.du += bv[i] * du[j] * p;
      s.dv += dv[i] * bu[j] * p;
    }
  }
  return s;
}

// dS/du x dS/dv faces outward for this data set. Where one derivative vanishes (a row of the
// control grid collapsed to a pole), step a little into the patch: the normal there converges
// to the pole's normal.
glm::vec3 patchNormal(int patch, float u, float v) {
  for (float step : {0.0f, 1e-4f, 1e-3f, 1e-2f}) {
    float su = u + step * (u < 0.5f ? 1.0f : -1.0f);
    float sv = v + step * (v < 0.5f ? 1.0f : -1.0f);
    PatchSample s = evaluate(patch, su, sv);
    // The teapot is a few units across: a derivative under 1e-5 is a collapsed row (its
    // direction is rounding noise), not a direction.
    if (glm::length(s.du) < 1e-5f || glm::length(s.dv) < 1e-5f) continue;
    return glm::normalize(glm::cross(s.du, s.dv));
  }
  return glm::vec3(0.0f, 1.0f, 0.0f);  // not reached for Newell's data
}

}  // namespace

Mesh createTeapot(const TeapotDesc& desc) {
  const int n = std::max(1, desc.subdivisions);
  Mesh mesh;
  for (int patch = 0; patch < teapot_data::kPatchCount; ++patch) {
    auto base = uint32_t(mesh.positions.size());
    for (int r = 0; r <= n; ++r) {
      for (int c = 0; c <= n; ++c) {
        float u = float(c) / float(n), v = float(r) / float(n);
        mesh.positions.push_back(evaluate(patch, u, v).position);
        mesh.normals.push_back(patchNormal(patch, u, v));
        mesh.uvs.emplace_back(u, v);
      }
    }
    auto stride = uint32_t(n + 1);
    for (uint32_t r = 0; r < uint32_t(n); ++r) {
      for (uint32_t c = 0; c < uint32_t(n); ++c) {
        uint32_t a = base + r * stride + c, b = a + 1, d = a + stride, e = d + 1;
        // Winding matches the normal dS/du x dS/dv; zero-area triangles at poles are dropped.
        for (std::array<uint32_t, 3> t : {std::array{a, b, d}, std::array{b, e, d}}) {
          glm::vec3 p0 = mesh.positions[t[0]], p1 = mesh.positions[t[1]], p2 = mesh.positions[t[2]];
          // At a pole the Bernstein weights sum to 1 only within rounding, so the pole's copies
          // differ by ~1e-7: drop slivers thinner than 1e-5 of their longest edge.
          float longest =
              std::max({glm::length(p1 - p0), glm::length(p2 - p1), glm::length(p0 - p2)});
          if (glm::length(glm::cross(p1 - p0, p2 - p0)) > 1e-5f * longest * longest)
            mesh.indices.insert(mesh.indices.end(), t.begin(), t.end());
        }
      }
    }
  }
  computeTangents(mesh);
  mesh.recipe = desc;
  return mesh;
}

}  // namespace shadelab
