// The BRDF lab's plots: the directions they are measured over, and the three drawn panels.
#include "explain/brdf_plots.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <glm/trigonometric.hpp>

#include "base/color.h"

namespace shadelab {

namespace {

constexpr Rgb kPaper{22, 24, 30}, kGrid{62, 66, 78}, kInk{220, 222, 228}, kDim{150, 154, 164};
constexpr Rgb kIncidenceColors[] = {
    {250, 200, 90}, {110, 200, 250}, {240, 110, 150}, {150, 230, 130}};
constexpr int kMargin = 28;
constexpr float kPi = 3.14159265358979f;

float largestLuminance(const std::vector<glm::vec3>& values) {
  float top = 0.0f;
  for (const glm::vec3& v : values)
    if (std::isfinite(luminance(v))) top = std::max(top, luminance(v));
  return top;
}

std::string niceNumber(float v) {
  return fmt::format("{:.3g}", v);
}

// A plot's frame: x from x0 to x1, y from y0 to y1, in a box of the panel.
struct Axes {
  float left, top, right, bottom;  // pixels
  float x0, x1, y0, y1;            // values
  glm::vec2 at(float x, float y) const {
    return {left + (x - x0) / (x1 - x0) * (right - left),
            bottom - (y - y0) / (y1 - y0) * (bottom - top)};
  }
};

// A panel's plot box: x from 0 to 90 degrees, y from 0 to yMax, inside its margins.
Axes panelAxes(int size, float yMax) {
  return {float(kMargin) + 8,
          float(kMargin) - 8,
          float(size) - 10,
          float(size) - float(kMargin),
          0.0f,
          90.0f,
          0.0f,
          yMax};
}

void drawAxes(Canvas& c, const Axes& a, float xStep, float yStep, const char* xLabel,
              const char* yLabel) {
  for (float x = a.x0; x <= a.x1 + 1e-3f; x += xStep) {
    c.line(a.at(x, a.y0), a.at(x, a.y1), kGrid);
    std::string t = niceNumber(x);
    c.text(int(a.at(x, a.y0).x) - Canvas::textWidth(t) / 2, int(a.bottom) + 4, t, kDim);
  }
  for (float y = a.y0; y <= a.y1 + 1e-4f; y += yStep) {
    c.line(a.at(a.x0, y), a.at(a.x1, y), kGrid);
    std::string t = niceNumber(y);
    c.text(int(a.left) - Canvas::textWidth(t) - 3, int(a.at(a.x0, y).y) - 4, t, kDim);
  }
  c.text(int(a.right) - Canvas::textWidth(xLabel), int(a.bottom) + 14, xLabel, kInk);
  c.text(int(a.left) - 24, int(a.top) - 14, yLabel, kInk);
}

}  // namespace

float luminance(const glm::vec3& rgb) {
  return 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z;
}

DirectionPair polarPair(float incidence, int step) {
  return {directionAt(incidence, 180.0f), directionAt(float(step) - 90.0f, 0.0f)};
}

DirectionPair halfAnglePair(float thetaH, float thetaD, float phiD) {
  float h = glm::radians(thetaH);
  glm::vec3 x(std::cos(h), 0.0f, -std::sin(h)), y(0.0f, 1.0f, 0.0f),
      z(std::sin(h), 0.0f, std::cos(h));
  glm::vec3 d = directionAt(thetaD, phiD);
  return {d.x * x + d.y * y + d.z * z, -d.x * x - d.y * y + d.z * z};
}

glm::vec3 lobeDirection(int ring, int segment) {
  return directionAt(90.0f * float(ring) / float(kLobeRings),
                     360.0f * float(segment) / float(kLobeSegments));
}

Result<BrdfPlotData> measurePlots(const BrdfFunction& f) {
  std::vector<DirectionPair> pairs;
  for (float incidence : kPolarIncidence)
    for (int s = 0; s < kPolarSteps; ++s) pairs.push_back(polarPair(incidence, s));
  for (int d = 0; d < kSliceSize; ++d)
    for (int h = 0; h < kSliceSize; ++h)
      pairs.push_back(halfAnglePair(90.0f * (float(h) + 0.5f) / kSliceSize,
                                    90.0f * (float(d) + 0.5f) / kSliceSize, 90.0f));
  glm::vec3 lobeL = directionAt(kLobeIncidence, 180.0f);
  for (int r = 0; r <= kLobeRings; ++r)
    for (int s = 0; s <= kLobeSegments; ++s) pairs.push_back({lobeL, lobeDirection(r, s)});
  std::vector<glm::vec3> values;
  if (auto r = f(pairs, values); !r) return r.error();
  BrdfPlotData data;
  size_t k = 0;
  auto take = [&](size_t n) {
    std::vector<glm::vec3> out;
    for (size_t i = 0; i < n; ++i, ++k) out.push_back(brdfValue(values[k], pairs[k].L));
    return out;
  };
  for (size_t i = 0; i < std::size(kPolarIncidence); ++i) data.polar.push_back(take(kPolarSteps));
  data.slice = take(size_t(kSliceSize) * kSliceSize);
  data.lobe = take(size_t(kLobeRings + 1) * (kLobeSegments + 1));
  return data;
}

Canvas polarPanel(const BrdfPlotData& data, int size) {
  Canvas c = Canvas::create(size, size, kPaper);
  glm::vec2 o(float(size) * 0.5f, float(size) - float(kMargin));
  float radius = float(size) * 0.5f - 10.0f;
  auto at = [&](float r, float degrees) {  // degrees from N, positive toward +x
    float t = glm::radians(degrees);
    return o + r * glm::vec2(std::sin(t), -std::cos(t));
  };
  for (int ring = 1; ring <= 4; ++ring)
    for (int a = -90; a < 90; a += 2)
      c.line(at(radius * float(ring) / 4.0f, float(a)),
             at(radius * float(ring) / 4.0f, float(a + 2)), kGrid);
  for (int a = -90; a <= 90; a += 30) c.line(o, at(radius, float(a)), kGrid);
  // Each lobe on its own scale (its peak on the outer ring): a grazing peak would flatten the
  // others on a common one. The legend gives each peak.
  for (size_t i = 0; i < data.polar.size(); ++i) {
    float top = largestLuminance(data.polar[i]);
    for (int dash = 0; dash < 10; dash += 2)
      c.line(at(radius * float(dash) / 10.0f, -kPolarIncidence[i]),
             at(radius * float(dash + 1) / 10.0f, -kPolarIncidence[i]), kIncidenceColors[i]);
    glm::vec2 last(0.0f);
    for (int s = 0; s < kPolarSteps; ++s) {
      float v = luminance(data.polar[i][size_t(s)]);
      float r = top > 0.0f && std::isfinite(v) ? std::max(v, 0.0f) / top : 0.0f;
      glm::vec2 p = at(radius * r, float(s) - 90.0f);
      if (s > 0) c.line(last, p, kIncidenceColors[i], 1.6f);
      last = p;
    }
    int row = int(i) / 2, column = int(i) % 2;
    c.text(6 + column * (size / 2), size - 22 + row * 10,
           fmt::format("L {:g}: {}/sr", kPolarIncidence[i], niceNumber(top)), kIncidenceColors[i]);
  }
  c.text(6, 6, "each lobe to its peak", kDim);
  return c;
}

Canvas albedoPanel(const BrdfPhysics& physics, int size) {
  Canvas c = Canvas::create(size, size, kPaper);
  float top = 0.0f;
  for (const AlbedoAngle& a : physics.albedo) top = std::max({top, a.rgb.x, a.rgb.y, a.rgb.z});
  float yMax = std::max(1.25f, std::ceil(top * 4.0f + 0.5f) / 4.0f);
  Axes axes = panelAxes(size, yMax);
  drawAxes(c, axes, 15.0f, yMax > 2.5f ? 1.0f : 0.25f, "theta_v", "albedo");
  for (float x = 0.0f; x < 90.0f; x += 6.0f)
    c.line(axes.at(x, 1.0f), axes.at(x + 3.0f, 1.0f), kInk);
  const Rgb channels[] = {{240, 90, 80}, {90, 220, 110}, {100, 150, 255}};
  for (int ch = 0; ch < 3; ++ch)
    for (size_t i = 1; i < physics.albedo.size(); ++i) {
      const AlbedoAngle &a = physics.albedo[i - 1], &b = physics.albedo[i];
      c.line(axes.at(a.theta, std::min(a.rgb[ch], yMax)),
             axes.at(b.theta, std::min(b.rgb[ch], yMax)), channels[ch], 1.5f);
    }
  return c;
}

Canvas slicePanel(const BrdfPlotData& data, int size) {
  Canvas c = Canvas::create(size, size, kPaper);
  Axes axes = panelAxes(size, 90.0f);
  float top = largestLuminance(data.slice);
  int left = int(axes.left), right = int(axes.right), up = int(axes.top), down = int(axes.bottom);
  for (int y = up; y < down; ++y)
    for (int x = left; x < right; ++x) {
      int h = std::min(kSliceSize - 1, (x - left) * kSliceSize / std::max(1, right - left));
      int d = std::min(kSliceSize - 1, (down - 1 - y) * kSliceSize / std::max(1, down - up));
      glm::vec3 v = data.slice[size_t(d) * kSliceSize + size_t(h)];
      for (int ch = 0; ch < 3; ++ch) {
        // A fixed scale on which every brdf reads alike: a white Lambert is 0.63, a peak white.
        float value = std::isfinite(v[ch]) ? 1.0f - std::exp(-kPi * std::max(v[ch], 0.0f)) : 0.0f;
        c.image.at(x, y)[ch] = uint8_t(std::lround(linearToSrgb(value) * 255.0f));
      }
    }
  drawAxes(c, axes, 30.0f, 30.0f, "theta_h", "theta_d");
  std::string white = fmt::format("1-exp(-pi f_r); peak {}/sr", niceNumber(top));
  c.text(size - 8 - Canvas::textWidth(white), 6, white, kDim);
  return c;
}

}  // namespace shadelab
