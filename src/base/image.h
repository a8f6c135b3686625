// CPU images: 8-bit (textures, output) and float (HDR, metrics), rows top to bottom.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadelab {

template <class T>
struct ImageT {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<T> pixels;  // width * height * channels, row-major, top row first

  static ImageT create(int width, int height, int channels, T fill = T{}) {
    assert(width >= 0 && height >= 0 && channels >= 1 && channels <= 4);
    return {width, height, channels, std::vector<T>(size_t(width) * height * channels, fill)};
  }

  bool empty() const { return pixels.empty(); }
  T* at(int x, int y) { return &pixels[index(x, y)]; }
  const T* at(int x, int y) const { return &pixels[index(x, y)]; }
  bool operator==(const ImageT&) const = default;

 private:
  size_t index(int x, int y) const {
    assert(x >= 0 && x < width && y >= 0 && y < height);
    return (size_t(y) * width + x) * channels;
  }
};

using Image8 = ImageT<uint8_t>;
using ImageF = ImageT<float>;

// Mirrors rows in place: GL reads bottom row first.
template <class T>
void flipVertical(ImageT<T>& image) {
  size_t row = size_t(image.width) * image.channels;
  for (int y = 0; y < image.height / 2; ++y) {
    T* a = &image.pixels[y * row];
    T* b = &image.pixels[(image.height - 1 - y) * row];
    for (size_t i = 0; i < row; ++i) std::swap(a[i], b[i]);
  }
}

// Converts between gray (1), gray + alpha (2), RGB (3) and RGBA (4): color to gray by luma,
// gray to color by repeating it, a missing alpha becomes opaque.
Image8 convertChannels(const Image8& image, int channels);
ImageF convertChannels(const ImageF& image, int channels);  // alpha 1 where there was none

// Copies a rectangle of `src` into `dst` at (x, y); both must have the same channel count.
void blit(const Image8& src, Image8& dst, int x, int y);

// Half the size in each direction (at least 1 px), each pixel the mean of its 2x2 (or 2x1, 1x2)
// source block; with `srgb`, averaged in linear light (alpha, channel 3, always linearly).
Image8 halve(const Image8& src, bool srgb);
ImageF halve(const ImageF& src);

// Box-filtered downscale to the given size (each output pixel averages its source footprint).
Image8 resize(const Image8& src, int width, int height);

}  // namespace shadelab
