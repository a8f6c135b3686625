// The plot canvas: coverage-weighted lines, boxes and stb_easy_font's labels.
#include "explain/plot_canvas.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

namespace shadelab {

namespace {

void blend(Image8& image, int x, int y, Rgb color, float coverage) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || coverage <= 0.0f) return;
  uint8_t* p = image.at(x, y);
  float a = std::min(coverage, 1.0f);
  for (int c = 0; c < 3; ++c) p[c] = uint8_t(std::lround(p[c] + (color[c] - p[c]) * a));
}

}  // namespace

Canvas Canvas::create(int width, int height, Rgb background) {
  Canvas c{Image8::create(width, height, 3)};
  c.fill(0, 0, width, height, background);
  return c;
}

void Canvas::fill(int x, int y, int w, int h, Rgb color) {
  for (int j = std::max(y, 0); j < std::min(y + h, image.height); ++j)
    for (int i = std::max(x, 0); i < std::min(x + w, image.width); ++i)
      for (int c = 0; c < 3; ++c) image.at(i, j)[c] = uint8_t(color[c]);
}

void Canvas::line(glm::vec2 a, glm::vec2 b, Rgb color, float width) {
  if (!std::isfinite(a.x + a.y + b.x + b.y)) return;
  float half = width * 0.5f;
  int x0 = int(std::floor(std::min(a.x, b.x) - half - 1)),
      x1 = int(std::ceil(std::max(a.x, b.x) + half + 1));
  int y0 = int(std::floor(std::min(a.y, b.y) - half - 1)),
      y1 = int(std::ceil(std::max(a.y, b.y) + half + 1));
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
  glm::vec2 d = b - a;
  float length2 = std::max(glm::dot(d, d), 1e-12f);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
      float t = std::clamp(glm::dot(p - a, d) / length2, 0.0f, 1.0f);
      float distance = glm::length(p - (a + t * d));
      blend(image, x, y, color, half + 0.5f - distance);
    }
}

int Canvas::textWidth(const std::string& s, int scale) {
  std::string buffer = s;
  return stb_easy_font_width(buffer.data()) * scale;
}

void Canvas::text(int x0, int y0, const std::string& s, Rgb color, int scale) {
  std::vector<float> quads(s.size() * 270 + 16);  // ~270 floats a character at most (stb)
  std::string buffer = s;
  unsigned char rgba[4] = {255, 255, 255, 255};
  int count = stb_easy_font_print(0.0f, 0.0f, buffer.data(), rgba, quads.data(),
                                  int(quads.size() * sizeof(float)));
  for (int q = 0; q < count; ++q) {
    const float* v = &quads[size_t(q) * 16];  // 4 vertices of x, y, z, color
    int xa = x0 + int(std::lround(v[0] * float(scale))),
        ya = y0 + int(std::lround(v[1] * float(scale)));
    int xb = x0 + int(std::lround(v[8] * float(scale))),
        yb = y0 + int(std::lround(v[9] * float(scale)));
    fill(xa, ya, xb - xa, yb - ya, color);
  }
}

void Canvas::blit(const Image8& picture, int x, int y) {
  for (int j = 0; j < picture.height; ++j)
    for (int i = 0; i < picture.width; ++i) {
      int px = x + i, py = y + j;
      if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
      const uint8_t* s = picture.at(i, j);
      for (int c = 0; c < 3; ++c) image.at(px, py)[c] = s[picture.channels >= 3 ? c : 0];
    }
}

}  // namespace shadelab
