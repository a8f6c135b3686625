// A canvas to draw plots on: an RGB8 picture with lines, boxes and labels (stb_easy_font's
// glyphs), for the BRDF lab's sheet and the contact sheets.
#pragma once

#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/image.h"

namespace shadelab {

using Rgb = glm::vec3;  // 0..255 per channel

struct Canvas {
  Image8 image;  // RGB8, top row first

  static Canvas create(int width, int height, Rgb background);
  void fill(int x, int y, int w, int h, Rgb color);
  // An anti-aliased segment `width` pixels wide, in pixel coordinates (0.5 is a pixel's centre).
  void line(glm::vec2 a, glm::vec2 b, Rgb color, float width = 1.0f);
  // stb_easy_font text scaled by a whole number, its top left at (x, y).
  void text(int x, int y, const std::string& s, Rgb color, int scale = 1);
  static int textWidth(const std::string& s, int scale = 1);
  static int textHeight(int scale = 1) { return 8 * scale; }
  void blit(const Image8& picture, int x, int y);  // RGB or RGBA, clipped
};

}  // namespace shadelab
