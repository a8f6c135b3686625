// What both renderers made of a property's scene, and how it is judged (explain/check_frame.h).
#include "explain/check_frame.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "explain/check_scenes.h"
#include "trace/tracer.h"
#include "trace/world.h"

namespace shadelab::checking {

namespace {

// Least squares slope of y on x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = double(x.size()), sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  }
  double d = n * sxx - sx * sx;
  return std::abs(d) < 1e-12 ? 0.0 : (n * sxy - sx * sy) / d;
}

std::string vec(glm::vec3 v) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", v.x, v.y, v.z);
}

}  // namespace

glm::vec3 linearAt(const Image8& image, int x, int y) {
  const uint8_t* p = image.at(x, y);
  return {srgb8ToLinear(p[0]), srgb8ToLinear(p[1]), srgb8ToLinear(p[2])};
}

int codeDifference(const Frame& f, int x, int y) {
  const uint8_t *a = f.raster.at(x, y), *b = f.traced.at(x, y);
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

// The subject's pixels whose 3x3 neighbourhood is all the subject: an outline pixel's one
// sample may fall on either side in either renderer.
Result<void> findSubject(const Scene& scene, Frame& f) {
  World world;
  if (auto r = world.build(scene); !r) return r.error();
  const int n = f.size;
  glm::mat4 inverse = glm::inverse(scene.camera.projection(1.0f) * scene.camera.view());
  std::vector<uint8_t> on(size_t(n * n), 0);
  f.points.assign(size_t(n * n), glm::vec3(0.0f));
  f.normals.assign(size_t(n * n), glm::vec3(0.0f));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      Ray ray = cameraRay(inverse, {(float(x) + 0.5f) / float(n) * 2.0f - 1.0f,
                                    1.0f - (float(y) + 0.5f) / float(n) * 2.0f});
      Hit h;
      if (!world.intersect(ray, h) || h.surface->node != kSubject) continue;
      size_t i = size_t(y * n + x);
      on[i] = 1;
      f.points[i] = h.p;
      f.normals[i] = h.n;
    }
  f.judged.assign(size_t(n * n), 0);
  for (int y = 1; y + 1 < n; ++y)
    for (int x = 1; x + 1 < n; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1 && all; ++dy)
        for (int dx = -1; dx <= 1 && all; ++dx) all = on[size_t((y + dy) * n + x + dx)] != 0;
      f.judged[size_t(y * n + x)] = all;
    }
  return {};
}

// Where the shader is furthest off: the point, the pixel, both values.
std::string worst(const Frame& f) {
  int best = -1, bx = 0, by = 0;
  for (int y = 0; y < f.size; ++y)
    for (int x = 0; x < f.size; ++x) {
      if (!f.judged[size_t(y * f.size + x)]) continue;
      int d = codeDifference(f, x, y);
      if (d > best) best = d, bx = x, by = y;
    }
  if (best < 0) return "";
  const uint8_t *a = f.raster.at(bx, by), *b = f.traced.at(bx, by);
  return fmt::format(
      "worst at {} (normal {}), pixel {},{} of {}x{}: the shader gives sRGB ({}, {}, {}), the "
      "reference ({}, {}, {})",
      vec(f.points[size_t(by * f.size + bx)]), vec(f.normals[size_t(by * f.size + bx)]), bx, by,
      f.size, f.size, a[0], a[1], a[2], b[0], b[1], b[2]);
}

// The floor's mistake, from how the shader's irradiance over the tracer's varies with the
// distance to the light and the angle to it (log-log slopes), and per channel.
std::string diagnoseFalloff(const Frame& f, const Scene& scene) {
  glm::vec3 light = scene.lights[0].position;
  std::vector<double> logD, logCos, logRatio;
  int dark = 0, bright = 0;
  glm::dvec3 channelSum(0.0);
  for (int y = 0; y < f.size; ++y)
    for (int x = 0; x < f.size; ++x) {
      size_t i = size_t(y * f.size + x);
      if (!f.judged[i]) continue;
      glm::vec3 got = linearAt(f.raster, x, y), want = linearAt(f.traced, x, y);
      float g = got.x + got.y + got.z, w = want.x + want.y + want.z;
      if (w < 0.02f) continue;
      ++bright;
      if (g < 0.1f * w) ++dark;
      // Away from clipping and the bottom codes, where a ratio means something.
      if (g < 0.01f || std::max({got.x, got.y, got.z}) > 0.95f) continue;
      glm::vec3 L = light - f.points[i];
      float d = glm::length(L), c = glm::dot(f.normals[i], L) / d;
      if (c < 0.05f) continue;
      logD.push_back(std::log(d));
      logCos.push_back(std::log(c));
      logRatio.push_back(std::log(double(g) / double(w)));
      channelSum += glm::dvec3(got) / glm::dvec3(glm::max(want, glm::vec3(1e-4f)));
    }
  if (bright > 0 && dark * 2 > bright)
    return "the floor under the light is dark: L points from the light to the surface "
           "(P - lightPos), N.L is negated, or nothing is lit at all (an unfed uniform?)";
  if (logD.size() < 8) return "";
  double k = 2.0 - slope(logD, logRatio);
  if (std::abs(k) < 0.35)
    return "irradiance does not fall with distance: the attenuation is a constant (is it "
           "`L.length()`? In GLSL that is the component count, 3; the distance is length(L))";
  if (std::abs(k - 1.0) < 0.35)
    return "irradiance falls as 1/d, not 1/d^2 (the distance divides once, or L is left "
           "unnormalized so that N.L grows with d)";
  if (std::abs(k - 2.0) > 0.35) return fmt::format("irradiance falls as 1/d^{:.1f}, not 1/d^2", k);
  double cosine = 1.0 - slope(logCos, logRatio);
  if (cosine < 0.6) return "the angle to the light is ignored: irradiance lacks the N.L factor";
  glm::dvec3 mean = channelSum / double(logD.size());
  double lo = std::min({mean.x, mean.y, mean.z}), hi = std::max({mean.x, mean.y, mean.z});
  if (hi > 1.08 * lo)
    return fmt::format(
        "the channels are off by different factors (red {:.2f}, green {:.2f}, blue {:.2f} of "
        "the reference): a color is applied to one channel",
        mean.x, mean.y, mean.z);
  return "";
}

}  // namespace shadelab::checking
