// Procedural shapes with analytic normals and UVs; tangents from computeTangents.
#include "scene/shapes.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace shadelab {

namespace {

// Two triangles for a grid cell: a-b on one row, c-d on the next. They face the side that
// (c - a) x (b - a), row step x column step, points to.
void addQuad(Mesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
}

// A (rows+1) x (cols+1) vertex grid from a parametric surface, indexed as quads.
template <class F>
Mesh gridSurface(int cols, int rows, F&& vertex) {
  Mesh m;
  for (int r = 0; r <= rows; ++r) {
    for (int c = 0; c <= cols; ++c) {
      glm::vec2 uv(float(c) / float(cols), float(r) / float(rows));
      glm::vec3 p, n;
      vertex(uv, p, n);
      m.positions.push_back(p);
      m.normals.push_back(n);
      m.uvs.push_back(uv);
    }
  }
  auto stride = uint32_t(cols + 1);
  for (uint32_t r = 0; r < uint32_t(rows); ++r)
    for (uint32_t c = 0; c < uint32_t(cols); ++c)
      addQuad(m, r * stride + c, r * stride + c + 1, (r + 1) * stride + c,
              (r + 1) * stride + c + 1);
  return m;
}

}  // namespace

Mesh createPlane(const PlaneDesc& d) {
  int n = std::max(1, d.subdivisions);
  Mesh m = gridSurface(n, n, [&](glm::vec2 uv, glm::vec3& p, glm::vec3& nrm) {
    // Rows run toward +z so that (row step) x (column step) faces +y; v = 0 is the far edge,
    // so an image seen from +z is upright.
    p = glm::vec3((uv.x * 2.0f - 1.0f) * d.halfSize, 0.0f, (uv.y * 2.0f - 1.0f) * d.halfSize);
    nrm = glm::vec3(0.0f, 1.0f, 0.0f);
  });
  for (glm::vec2& uv : m.uvs) uv *= d.uvRepeat;
  computeTangents(m);
  m.recipe = d;
  return m;
}

Mesh createSphere(const SphereDesc& d) {
  const float pi = glm::pi<float>();
  Mesh m = gridSurface(d.slices, d.stacks, [&](glm::vec2 uv, glm::vec3& p, glm::vec3& n) {
    // Poles and the seam are exact, so that the rows and columns that meet there coincide.
    float phi = uv.x == 1.0f ? 0.0f : uv.x * 2.0f * pi;  // longitude
    float theta = uv.y * pi;                             // from the north pole
    float st = uv.y == 0.0f || uv.y == 1.0f ? 0.0f : std::sin(theta);
    float ct = uv.y == 0.0f ? 1.0f : uv.y == 1.0f ? -1.0f : std::cos(theta);
    n = glm::vec3(st * std::sin(phi), ct, st * std::cos(phi));
    p = d.radius * n;
  });
  // Drop the zero-area triangles at the poles.
  std::vector<uint32_t> kept;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
              c = m.positions[m.indices[t + 2]];
    if (glm::length(glm::cross(b - a, c - a)) > 1e-12f)
      kept.insert(kept.end(), m.indices.begin() + long(t), m.indices.begin() + long(t) + 3);
  }
  m.indices = std::move(kept);
  computeTangents(m);
  m.recipe = d;
  return m;
}

Mesh createCube(const CubeDesc& d) {
  Mesh m;
  // Each face: normal, and the two in-plane axes with u x v = normal.
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  for (const auto& f : faces) {
    auto base = uint32_t(m.positions.size());
    for (int k = 0; k < 4; ++k) {
      glm::vec2 s(float(k & 1) * 2.0f - 1.0f, float(k >> 1) * 2.0f - 1.0f);
      glm::vec2 uv(float(k & 1), float(1 - (k >> 1)));  // v = 0 at the top: images upright
      m.positions.push_back(d.halfSize * (f[0] + s.x * f[1] + s.y * f[2]));
      m.normals.push_back(f[0]);
      m.uvs.push_back(uv);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base + 2, base + 1, base + 3});
  }
  computeTangents(m);
  m.recipe = d;
  return m;
}

Mesh createTorus(const TorusDesc& d) {
  const float tau = 2.0f * glm::pi<float>();
  Mesh m =
      gridSurface(d.majorSegments, d.minorSegments, [&](glm::vec2 uv, glm::vec3& p, glm::vec3& n) {
        // The seams are exact: the last row and column reuse angle 0.
        float a = uv.x == 1.0f ? 0.0f : uv.x * tau;  // around the y axis
        float b = uv.y == 1.0f
                      ? 0.0f
                      : uv.y * tau;  // around the tube, starting outside, going under first
        glm::vec3 radial(std::sin(a), 0.0f, std::cos(a));
        n = std::cos(b) * radial - std::sin(b) * glm::vec3(0.0f, 1.0f, 0.0f);
        p = d.majorRadius * radial + d.minorRadius * n;
      });
  computeTangents(m);
  m.recipe = d;
  return m;
}

}  // namespace shadelab
