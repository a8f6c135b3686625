// sRGB transfer functions, matching shaders/common/color.glsl.
#include "base/color.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace shadelab {

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float c) {
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

std::array<float, 256> srgb8Table() {
  std::array<float, 256> t{};
  for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(float(i) / 255.0f);
  return t;
}

uint8_t linearToSrgb8(float c) {
  float s = linearToSrgb(std::clamp(c, 0.0f, 1.0f));
  return uint8_t(std::lround(s * 255.0f));
}

}  // namespace shadelab
