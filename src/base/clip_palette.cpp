// The GIF palette: the clip's own colors where they fit, else Heckbert's median cut.
#include "base/clip_palette.h"

#include <algorithm>
#include <unordered_set>

namespace shadelab {

namespace {

uint32_t packed(const uint8_t* p) {
  return uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | uint32_t(p[2]);
}

int bin(uint8_t r, uint8_t g, uint8_t b) {
  return (r >> 3) << 10 | (g >> 3) << 5 | (b >> 3);
}

// A box of 5-5-5 bins, cut along its widest channel at the median of its pixels.
struct Box {
  std::vector<int> bins;
  uint64_t pixels = 0;
  int widest(int& span) const {
    int lo[3] = {31, 31, 31}, hi[3] = {0, 0, 0};
    for (int b : bins)
      for (int c = 0; c < 3; ++c) {
        int v = (b >> (10 - 5 * c)) & 31;
        lo[c] = std::min(lo[c], v), hi[c] = std::max(hi[c], v);
      }
    int best = 0;
    for (int c = 1; c < 3; ++c)
      if (hi[c] - lo[c] > hi[best] - lo[best]) best = c;
    span = hi[best] - lo[best];
    return best;
  }
};

void medianCut(const std::vector<uint64_t>& histogram, ClipPalette& palette) {
  std::vector<Box> boxes(1);
  for (int b = 0; b < 32768; ++b)
    if (histogram[size_t(b)]) boxes[0].bins.push_back(b), boxes[0].pixels += histogram[size_t(b)];
  while (boxes.size() < 256) {
    int span = 0, best = -1, bestSpan = 0;
    for (size_t i = 0; i < boxes.size(); ++i)
      if (boxes[i].bins.size() > 1 && (boxes[i].widest(span), span > bestSpan))
        best = int(i), bestSpan = span;
    if (best < 0) break;
    Box& box = boxes[size_t(best)];
    int channel = box.widest(span), shift = 10 - 5 * channel;
    std::sort(box.bins.begin(), box.bins.end(),
              [&](int a, int b) { return ((a >> shift) & 31) < ((b >> shift) & 31); });
    uint64_t half = 0;
    size_t cut = 0;
    while (cut + 1 < box.bins.size() && half + histogram[size_t(box.bins[cut])] <= box.pixels / 2)
      half += histogram[size_t(box.bins[cut++])];
    cut = std::max<size_t>(cut, 1);
    Box other{{box.bins.begin() + long(cut), box.bins.end()}, box.pixels - half};
    box.bins.resize(cut);
    box.pixels = half;
    boxes.push_back(std::move(other));
  }
  for (const Box& box : boxes) {
    double sum[3] = {0, 0, 0}, n = 0;
    for (int b : box.bins)
      for (int c = 0; c < 3; ++c) {
        double w = double(histogram[size_t(b)]);
        sum[c] += w * (((b >> (10 - 5 * c)) & 31) * 8 + 4);
        n += c == 0 ? w : 0.0;
      }
    std::array<uint8_t, 3> color{};
    for (int c = 0; c < 3; ++c)
      color[size_t(c)] = uint8_t(std::clamp(sum[c] / std::max(n, 1.0), 0.0, 255.0));
    palette.colors.push_back(color);
  }
}

void nearestBins(ClipPalette& palette) {
  palette.nearest.resize(32768);
  for (int b = 0; b < 32768; ++b) {
    int r = ((b >> 10) & 31) * 8 + 4, g = ((b >> 5) & 31) * 8 + 4, bl = (b & 31) * 8 + 4;
    int best = 0, bestDistance = 1 << 30;
    for (size_t i = 0; i < palette.colors.size(); ++i) {
      const auto& c = palette.colors[i];
      int d = (r - c[0]) * (r - c[0]) + (g - c[1]) * (g - c[1]) + (bl - c[2]) * (bl - c[2]);
      if (d < bestDistance) best = int(i), bestDistance = d;
    }
    palette.nearest[size_t(b)] = uint8_t(best);
  }
}

}  // namespace

uint8_t ClipPalette::index(uint8_t r, uint8_t g, uint8_t b) const {
  if (!exact) return nearest[size_t(bin(r, g, b))];
  uint32_t key = uint32_t(r) << 16 | uint32_t(g) << 8 | uint32_t(b);
  auto it = std::lower_bound(lookup.begin(), lookup.end(), std::pair<uint32_t, uint8_t>{key, 0});
  return it != lookup.end() && it->first == key ? it->second : 0;
}

ClipPalette buildPalette(const std::vector<Image8>& frames) {
  ClipPalette palette;
  std::unordered_set<uint32_t> seen;
  std::vector<uint64_t> histogram(32768, 0);
  for (const Image8& f : frames)
    for (size_t i = 0; i + 2 < f.pixels.size(); i += size_t(f.channels)) {
      const uint8_t* p = &f.pixels[i];
      if (seen.size() <= 256) seen.insert(packed(p));
      ++histogram[size_t(bin(p[0], p[1], p[2]))];
    }
  palette.exact = seen.size() <= 256;
  if (palette.exact) {
    std::vector<uint32_t> sorted(seen.begin(), seen.end());
    std::sort(sorted.begin(), sorted.end());
    for (uint32_t c : sorted) {
      palette.lookup.emplace_back(c, uint8_t(palette.colors.size()));
      palette.colors.push_back({uint8_t(c >> 16), uint8_t(c >> 8), uint8_t(c)});
    }
    return palette;
  }
  medianCut(histogram, palette);
  nearestBins(palette);
  return palette;
}

std::vector<uint8_t> paletteIndices(const ClipPalette& palette, const Image8& frame) {
  std::vector<uint8_t> out(size_t(frame.width) * size_t(frame.height));
  for (size_t i = 0; i < out.size(); ++i) {
    const uint8_t* p = &frame.pixels[i * size_t(frame.channels)];
    out[i] = palette.index(p[0], p[1], p[2]);
  }
  return out;
}

}  // namespace shadelab
