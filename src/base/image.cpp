// Small whole-image operations used by loaders, readback and the contact sheet.
#include "base/image.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "base/color.h"

namespace shadelab {

namespace {

// Gray = Rec. 709 luma of the encoded values (as video does); a missing alpha is opaque.
template <class T>
ImageT<T> convertChannelsT(const ImageT<T>& image, int channels, T opaque) {
  if (image.channels == channels) return image;
  ImageT<T> out = ImageT<T>::create(image.width, image.height, channels);
  bool srcColor = image.channels >= 3, srcAlpha = image.channels == 2 || image.channels == 4;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const T* s = image.at(x, y);
      T* d = out.at(x, y);
      float luma = 0.2126f * float(s[0]) + 0.7152f * float(s[1 % image.channels]) +
                   0.0722f * float(s[2 % image.channels]);
      T gray = !srcColor ? s[0] : std::is_integral_v<T> ? T(std::lround(luma)) : T(luma);
      T alpha = srcAlpha ? s[image.channels - 1] : opaque;
      switch (channels) {
        case 1:
          d[0] = gray;
          break;
        case 2:
          d[0] = gray, d[1] = alpha;
          break;
        default:
          for (int c = 0; c < 3; ++c) d[c] = srcColor ? s[c] : s[0];
          if (channels == 4) d[3] = alpha;
      }
    }
  }
  return out;
}

}  // namespace

Image8 convertChannels(const Image8& image, int channels) {
  return convertChannelsT<uint8_t>(image, channels, 255);
}

ImageF convertChannels(const ImageF& image, int channels) {
  return convertChannelsT<float>(image, channels, 1.0f);
}

void blit(const Image8& src, Image8& dst, int x0, int y0) {
  assert(src.channels == dst.channels);
  for (int y = 0; y < src.height; ++y) {
    int dy = y0 + y;
    if (dy < 0 || dy >= dst.height) continue;
    for (int x = 0; x < src.width; ++x) {
      int dx = x0 + x;
      if (dx < 0 || dx >= dst.width) continue;
      std::copy_n(src.at(x, y), src.channels, dst.at(dx, dy));
    }
  }
}

namespace {

// Each output pixel is the mean of its 2x2 (or 2x1, 1x2) source block, as `mean` computes it.
template <class T, class Mean>
ImageT<T> halveBlocks(const ImageT<T>& src, Mean mean) {
  ImageT<T> out =
      ImageT<T>::create(std::max(1, src.width / 2), std::max(1, src.height / 2), src.channels);
  int fx = src.width > 1 ? 2 : 1, fy = src.height > 1 ? 2 : 1;
  T block[4];
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < src.channels; ++c) {
        int n = 0;
        for (int dy = 0; dy < fy; ++dy)
          for (int dx = 0; dx < fx; ++dx) block[n++] = src.at(x * fx + dx, y * fy + dy)[c];
        out.at(x, y)[c] = mean(block, n, c);
      }
  return out;
}

}  // namespace

Image8 halve(const Image8& src, bool srgb) {
  return halveBlocks(src, [srgb](const uint8_t* v, int n, int c) {
    bool decode = srgb && c < 3;
    float sum = 0.0f;
    for (int i = 0; i < n; ++i) sum += decode ? srgb8ToLinear(v[i]) : float(v[i]) / 255.0f;
    float mean = sum / float(n);
    return decode ? linearToSrgb8(mean)
                  : uint8_t(std::lround(std::clamp(mean, 0.0f, 1.0f) * 255.0f));
  });
}

ImageF halve(const ImageF& src) {
  return halveBlocks(src, [](const float* v, int n, int) {
    float sum = 0.0f;
    for (int i = 0; i < n; ++i) sum += v[i];
    return sum / float(n);
  });
}

Image8 resize(const Image8& src, int width, int height) {
  Image8 out = Image8::create(width, height, src.channels);
  for (int y = 0; y < height; ++y) {
    int sy0 = y * src.height / height, sy1 = std::max(sy0 + 1, (y + 1) * src.height / height);
    for (int x = 0; x < width; ++x) {
      int sx0 = x * src.width / width, sx1 = std::max(sx0 + 1, (x + 1) * src.width / width);
      for (int c = 0; c < src.channels; ++c) {
        unsigned sum = 0;
        for (int sy = sy0; sy < sy1; ++sy)
          for (int sx = sx0; sx < sx1; ++sx) sum += src.at(sx, sy)[c];
        unsigned n = unsigned((sy1 - sy0) * (sx1 - sx0));
        out.at(x, y)[c] = uint8_t((sum + n / 2) / n);
      }
    }
  }
  return out;
}

}  // namespace shadelab
