// The contact sheet of `render --all`: thumbnails in a grid, each labelled with its scene's name.
#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>

#include "app/app.h"

namespace shadelab {

namespace {

constexpr int kLabelHeight = 28;
constexpr int kGap = 8;
constexpr int kTextScale = 2;

// stb_easy_font emits axis-aligned quads; fill each one, scaled.
void drawLabel(Image8& image, int x0, int y0, const std::string& text) {
  std::vector<float> quads(text.size() * 270);  // ~270 floats per character is stb's upper bound
  std::string buffer = text;
  unsigned char color[4] = {235, 235, 235, 255};
  int count = stb_easy_font_print(0.0f, 0.0f, buffer.data(), color, quads.data(),
                                  int(quads.size() * sizeof(float)));
  for (int q = 0; q < count; ++q) {
    const float* v = &quads[size_t(q) * 16];  // 4 vertices of x, y, z, color
    int xa = x0 + int(std::lround(v[0] * kTextScale)),
        ya = y0 + int(std::lround(v[1] * kTextScale));
    int xb = x0 + int(std::lround(v[8] * kTextScale)),
        yb = y0 + int(std::lround(v[9] * kTextScale));
    for (int y = std::max(ya, 0); y < std::min(yb, image.height); ++y)
      for (int x = std::max(xa, 0); x < std::min(xb, image.width); ++x)
        std::fill_n(image.at(x, y), 3, uint8_t(235));
  }
}

}  // namespace

Image8 createContactSheet(const std::vector<std::pair<std::string, Image8>>& images,
                          int thumbWidth) {
  if (images.empty()) return Image8::create(1, 1, 3);
  const Image8& first = images.front().second;
  int thumbHeight = std::max(1, first.height * thumbWidth / std::max(1, first.width));
  int columns = std::min<int>(3, int(images.size()));
  int rows = (int(images.size()) + columns - 1) / columns;
  int cellW = thumbWidth + kGap, cellH = thumbHeight + kLabelHeight + kGap;
  Image8 sheet = Image8::create(columns * cellW + kGap, rows * cellH + kGap, 3, 24);
  for (size_t i = 0; i < images.size(); ++i) {
    int x = kGap + int(i % size_t(columns)) * cellW, y = kGap + int(i / size_t(columns)) * cellH;
    blit(resize(convertChannels(images[i].second, 3), thumbWidth, thumbHeight), sheet, x, y);
    drawLabel(sheet, x + 2, y + thumbHeight + 6, images[i].first);
  }
  return sheet;
}

}  // namespace shadelab
