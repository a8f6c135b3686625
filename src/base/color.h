// sRGB transfer functions (IEC 61966-2-1): lighting is linear, textures and output are sRGB.
#pragma once

#include <cstdint>

namespace shadelab {

float srgbToLinear(float c);
float linearToSrgb(float c);
// Exact decode of an 8-bit sRGB code value.
float srgb8ToLinear(uint8_t c);
// Clamps to [0, 1], encodes and rounds to the nearest 8-bit code value.
uint8_t linearToSrgb8(float c);

}  // namespace shadelab
