// sRGB transfer functions (IEC 61966-2-1): lighting is linear, textures and output are sRGB.
#pragma once

#include <array>
#include <cstdint>

namespace shadelab {

float srgbToLinear(float c);
float linearToSrgb(float c);
// srgbToLinear(c / 255) for every 8-bit code value.
std::array<float, 256> srgb8Table();
// That table, made once.
inline const std::array<float, 256>& srgb8Lookup() {
  static const std::array<float, 256> kTable = srgb8Table();
  return kTable;
}
// Exact decode of an 8-bit sRGB code value: a lookup (the tracer decodes four texels a sample).
inline float srgb8ToLinear(uint8_t c) {
  return srgb8Lookup()[c];
}
// Clamps to [0, 1], encodes and rounds to the nearest 8-bit code value.
uint8_t linearToSrgb8(float c);

}  // namespace shadelab
