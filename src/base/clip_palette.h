// A GIF's one palette for a whole clip (base/clip.h): every color where there are at most 256,
// else a median cut of the colors' 5-5-5 histogram; and each frame as indices into it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "base/image.h"

namespace shadelab {

struct ClipPalette {
  std::vector<std::array<uint8_t, 3>> colors;  // at most 256
  bool exact = false;                          // every color of the clip is in it
  // The index of the palette color nearest to (r, g, b).
  uint8_t index(uint8_t r, uint8_t g, uint8_t b) const;

  std::vector<uint8_t> nearest;                      // inexact: a 5-5-5 bin's nearest color
  std::vector<std::pair<uint32_t, uint8_t>> lookup;  // exact: (rgb, index), sorted by rgb
};

ClipPalette buildPalette(const std::vector<Image8>& frames);
// The frame as width x height indices, row by row.
std::vector<uint8_t> paletteIndices(const ClipPalette& palette, const Image8& frame);

}  // namespace shadelab
