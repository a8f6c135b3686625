// Test geometry: the ray through a pixel's center, as the rasterizer samples it, and what it hits.
#pragma once

#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "base/image.h"
#include "scene/camera.h"

namespace shadelab::test {

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  // unit
};

// Pixel (px, py), top row first, of a width x height image from `camera`.
inline Ray pixelRay(const Camera& camera, int width, int height, int px, int py) {
  glm::mat4 inverse = glm::inverse(camera.projection(float(width) / float(height)) * camera.view());
  glm::vec2 ndc((float(px) + 0.5f) / float(width) * 2.0f - 1.0f,
                1.0f - (float(py) + 0.5f) / float(height) * 2.0f);
  glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  glm::vec3 origin = glm::vec3(a) / a.w;
  return {origin, glm::normalize(glm::vec3(b) / b.w - origin)};
}

// The pixel a world point lands in, or nullopt when it is off screen.
inline std::optional<glm::ivec2> projectToPixel(const Camera& camera, int width, int height,
                                                glm::vec3 p) {
  glm::vec4 clip =
      camera.projection(float(width) / float(height)) * camera.view() * glm::vec4(p, 1.0f);
  if (clip.w <= 0.0f) return std::nullopt;
  glm::vec2 ndc = glm::vec2(clip) / clip.w;
  glm::ivec2 pixel(int(std::floor((ndc.x * 0.5f + 0.5f) * float(width))),
                   int(std::floor((0.5f - ndc.y * 0.5f) * float(height))));
  if (pixel.x < 0 || pixel.y < 0 || pixel.x >= width || pixel.y >= height) return std::nullopt;
  return pixel;
}

// Distance along the ray to a sphere, and how close to its silhouette the ray passes
// (0 = through the center, 1 = grazing).
struct SphereHit {
  float t;
  float edge;
};
inline std::optional<SphereHit> hitSphere(const Ray& ray, glm::vec3 center, float radius) {
  glm::vec3 oc = ray.origin - center;
  float b = glm::dot(oc, ray.direction);
  float c = glm::dot(oc, oc) - radius * radius;
  float disc = b * b - c;
  if (disc < 0.0f) return std::nullopt;
  float t = -b - std::sqrt(disc);
  if (t <= 0.0f) return std::nullopt;
  float closest = std::sqrt(std::max(0.0f, glm::dot(oc, oc) - b * b));
  return SphereHit{t, closest / radius};
}

// Slab test against an axis-aligned box: does the ray hit it before distance `limit`?
inline bool hitsBox(const Ray& ray, glm::vec3 lo, glm::vec3 hi, float limit) {
  float t0 = 0.0f, t1 = limit;
  for (int i = 0; i < 3; ++i) {
    float inv = 1.0f / ray.direction[i];
    float a = (lo[i] - ray.origin[i]) * inv, b = (hi[i] - ray.origin[i]) * inv;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

inline glm::vec3 pixelOf(const ImageF& image, int x, int y) {
  const float* p = image.at(x, y);
  return {p[0], p[1], p[2]};
}

}  // namespace shadelab::test
