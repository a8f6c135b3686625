// The contact sheet of `render --all`: thumbnails in a grid, each labelled with its scene's name.
#include <algorithm>
#include <cmath>

#include "app/app.h"
#include "explain/plot_canvas.h"

namespace shadelab {

namespace {

constexpr int kLabelHeight = 28;
constexpr int kGap = 8;
constexpr int kTextScale = 2;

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
    Canvas canvas{std::move(sheet)};
    canvas.text(x + 2, y + thumbHeight + 6, images[i].first, {235, 235, 235}, kTextScale);
    sheet = std::move(canvas.image);
  }
  return sheet;
}

}  // namespace shadelab
