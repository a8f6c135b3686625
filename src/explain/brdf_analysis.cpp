// The BRDF lab's measurements: albedo by a converging midpoint rule over equal solid angles, and
// the pairs of a spread set of directions for reciprocity, sign, finiteness and the horizon.
#include "explain/brdf_analysis.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace shadelab {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kGrazing = 89.99f;  // degrees: the spread set's last ring
// Reciprocity is judged where either value is above this share of the channel's largest f_r:
// far in a lobe's tail, float rounding of pow() alone differs by more than 1e-3.
constexpr float kReciprocityFloor = 1e-4f;

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void noteNonfinite(BrdfPhysics& p, const glm::vec3& value, const DirectionPair& at) {
  if (finite(value)) return;
  if (p.nonfinite++ == 0) p.firstNonfinite = {true, 0.0f, at};
}

Result<std::vector<glm::vec3>> evaluate(const BrdfFunction& f,
                                        const std::vector<DirectionPair>& pairs, BrdfPhysics& p) {
  std::vector<glm::vec3> out;
  if (auto r = f(pairs, out); !r) return r.error();
  if (out.size() != pairs.size())
    return makeError("the brdf gave {} values for {} direction pairs", out.size(), pairs.size());
  p.samples += pairs.size();
  for (size_t i = 0; i < pairs.size(); ++i) noteNonfinite(p, out[i], pairs[i]);
  return out;
}

glm::vec3 albedoSum(const std::vector<glm::vec3>& values, size_t first, const AlbedoGrid& g) {
  glm::dvec3 sum(0.0);
  for (size_t i = 0; i < g.pairs.size(); ++i)
    if (g.weights[i] > 0.0f && finite(values[first + i]))
      sum += double(g.weights[i]) * glm::dvec3(values[first + i]);
  return glm::vec3(sum / double(kPi));
}

float relativeChange(const glm::vec3& fine, const glm::vec3& coarse) {
  float worst = 0.0f;
  for (int c = 0; c < 3; ++c)
    worst = std::max(worst, std::abs(fine[c] - coarse[c]) / std::max(std::abs(fine[c]), 0.01f));
  return worst;
}

// Each angle's albedo at K = first / 4, first / 2, first, ... doubling K until two successive
// refinements agree to the tolerance (or past lastGrid).
Result<void> measureAlbedo(const BrdfFunction& f, const BrdfAnalysisDesc& d, BrdfPhysics& p) {
  std::vector<size_t> open;
  std::vector<float> lastChange(d.albedoAngles.size(), 1.0f);
  for (size_t a = 0; a < d.albedoAngles.size(); ++a) {
    p.albedo.push_back({.theta = d.albedoAngles[a]});
    open.push_back(a);
  }
  for (int grid = std::max(1, d.firstGrid / 4); !open.empty() && grid <= d.lastGrid; grid *= 2) {
    std::vector<AlbedoGrid> grids;
    std::vector<DirectionPair> pairs;
    for (size_t a : open) {
      grids.push_back(albedoGrid(directionAt(d.albedoAngles[a], 0.0f), grid));
      pairs.insert(pairs.end(), grids.back().pairs.begin(), grids.back().pairs.end());
    }
    auto values = evaluate(f, pairs, p);
    if (!values) return values.error();
    std::vector<size_t> still;
    size_t first = 0;
    for (size_t k = 0; k < open.size(); first += grids[k].pairs.size(), ++k) {
      AlbedoAngle& angle = p.albedo[open[k]];
      glm::vec3 estimate = albedoSum(*values, first, grids[k]);
      float change = angle.grid > 0 ? relativeChange(estimate, angle.rgb) : 1.0f;
      angle.error = std::max(change, lastChange[open[k]]);
      lastChange[open[k]] = change;
      angle.rgb = estimate;
      angle.grid = grid;
      angle.converged = angle.error <= d.tolerance;
      if (!angle.converged) still.push_back(open[k]);
    }
    open = std::move(still);
  }
  return {};
}

// The spread set's pairs, both ways: reciprocity, the least value, and every value's finiteness.
Result<void> measurePairs(const BrdfFunction& f, const std::vector<glm::vec3>& dirs,
                          BrdfPhysics& p) {
  size_t n = dirs.size();
  std::vector<DirectionPair> pairs;
  pairs.reserve(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) pairs.push_back({dirs[i], dirs[j]});
  auto values = evaluate(f, pairs, p);
  if (!values) return values.error();
  std::vector<glm::vec3> fr(n * n);
  glm::vec3 largest(0.0f);
  for (size_t k = 0; k < n * n; ++k) {
    fr[k] = brdfValue((*values)[k], pairs[k].L);
    if (!finite(fr[k])) continue;
    largest = glm::max(largest, fr[k]);
    float least = std::min({fr[k].x, fr[k].y, fr[k].z});
    p.negative += least < kBrdfNegative;
    if (!p.minimum.found || least < p.minimum.value) p.minimum = {true, least, pairs[k]};
  }
  p.reciprocity = {true, 0.0f, pairs[0]};
  p.pairs = n * n;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const glm::vec3 &a = fr[i * n + j], &b = fr[j * n + i];
      if (!finite(a) || !finite(b)) continue;
      float worst = 0.0f;
      for (int c = 0; c < 3; ++c) {
        float top = std::max(std::abs(a[c]), std::abs(b[c]));
        if (top > std::max(kReciprocityFloor * largest[c], 1e-12f))
          worst = std::max(worst, std::abs(a[c] - b[c]) / top);
      }
      p.nonreciprocal += worst > kBrdfReciprocity;
      if (worst > p.reciprocity.value) p.reciprocity = {true, worst, pairs[i * n + j]};
    }
  return {};
}

// L below the horizon under every V of a subset, V below under every L, and L = -V.
Result<void> measureHorizon(const BrdfFunction& f, const std::vector<glm::vec3>& dirs,
                            BrdfPhysics& p) {
  std::vector<DirectionPair> pairs;
  size_t step = std::max<size_t>(1, dirs.size() / 64);
  for (size_t i = 0; i < dirs.size(); ++i) {
    glm::vec3 below(dirs[i].x, dirs[i].y, -dirs[i].z);
    for (size_t j = 0; j < dirs.size(); j += step) {
      pairs.push_back({below, dirs[j]});
      pairs.push_back({dirs[j], below});
    }
    pairs.push_back({-dirs[i], dirs[i]});
  }
  auto values = evaluate(f, pairs, p);
  if (!values) return values.error();
  p.horizon = {true, 0.0f, pairs[0]};
  p.belowPairs = pairs.size();
  for (size_t k = 0; k < pairs.size(); ++k) {
    const glm::vec3& v = (*values)[k];
    if (!finite(v)) continue;
    float top = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    p.fromBelow += top > kBrdfHorizon;
    if (top > p.horizon.value) p.horizon = {true, top, pairs[k]};
  }
  return {};
}

}  // namespace

glm::vec3 directionAt(float thetaDegrees, float phiDegrees) {
  float t = glm::radians(thetaDegrees), f = glm::radians(phiDegrees);
  return {std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t)};
}

std::vector<glm::vec3> spreadDirections(int count) {
  std::vector<glm::vec3> dirs{{0.0f, 0.0f, 1.0f}};
  int lattice = std::max(0, count - 9);
  const float golden = kPi * (3.0f - std::sqrt(5.0f));
  for (int i = 0; i < lattice; ++i) {
    float z = 1.0f - (float(i) + 0.5f) / float(lattice);  // equal areas: uniform in cos(theta)
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = golden * float(i);
    dirs.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  for (int k = 0; k < 8 && int(dirs.size()) < count; ++k)
    dirs.push_back(directionAt(kGrazing, 45.0f * float(k)));
  return dirs;
}

glm::vec3 brdfValue(const glm::vec3& labValue, const glm::vec3& L) {
  return labValue / (kPi * std::max(L.z, 1e-12f));
}

AlbedoGrid albedoGrid(const glm::vec3& V, int grid) {
  AlbedoGrid g;
  g.pairs.reserve(size_t(grid) * size_t(grid));
  g.weights.reserve(size_t(grid) * size_t(grid));
  const float cell = 1.0f / float(grid);
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      float t = (float(i) + 0.5f) * cell, phi = 2.0f * kPi * (float(j) + 0.5f) * cell;
      float theta = 0.5f * kPi * t * t, dTheta = kPi * t;  // d theta_h / dt
      glm::vec3 H(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                  std::cos(theta));
      float VH = glm::dot(V, H);
      glm::vec3 L = glm::normalize(2.0f * VH * H - V);
      float w = VH > 0.0f && L.z > 0.0f
                    ? 4.0f * VH * std::sin(theta) * dTheta * 2.0f * kPi * cell * cell
                    : 0.0f;
      g.pairs.push_back({L, V});
      g.weights.push_back(w);
    }
  return g;
}

Result<BrdfPhysics> analyzeBrdf(const BrdfFunction& f, const BrdfAnalysisDesc& desc) {
  BrdfPhysics p;
  if (auto r = measureAlbedo(f, desc, p); !r) return r.error();
  std::vector<glm::vec3> dirs = spreadDirections(desc.directions);
  p.directions = int(dirs.size());
  if (auto r = measurePairs(f, dirs, p); !r) return r.error();
  if (auto r = measureHorizon(f, dirs, p); !r) return r.error();
  p.firstNonfinite.value = float(p.nonfinite);
  return p;
}

std::string describePair(const DirectionPair& pair) {
  auto angles = [](const glm::vec3& d) {
    float theta = glm::degrees(std::acos(std::clamp(d.z, -1.0f, 1.0f)));
    float phi = glm::degrees(std::atan2(d.y, d.x));
    return fmt::format("({:.3f}, {:.3f}, {:.3f}; theta {:.2f}, phi {:.0f})", d.x, d.y, d.z, theta,
                       phi);
  };
  return fmt::format("L {} V {}", angles(pair.L), angles(pair.V));
}

}  // namespace shadelab
