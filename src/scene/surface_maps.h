// Procedural surface detail: height fields (bricks, rivets, noise) and the tangent-space normal
// maps made from them (slides 46-48), and the fur's strand texture (slides 54-60).
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "base/image.h"

namespace shadelab {

// A running-bond brick wall: the height field and a matching sRGB color texture.
struct BrickDesc {
  int size = 512;                        // texels a side; tiles seamlessly
  int rows = 8;                          // courses of bricks
  int perRow = 4;                        // bricks per course (odd courses shifted by half a brick)
  float mortar = 0.05f;                  // mortar width, in brick heights
  float bevel = 0.12f;                   // rounded brick edges, in brick heights
  glm::vec3 brick{0.55f, 0.22f, 0.14f};  // sRGB
  glm::vec3 joint{0.62f, 0.60f, 0.56f};
  uint64_t seed = 5;
};
struct BrickMaps {
  ImageF height;  // 1 channel, 0 (mortar) .. 1 (brick face)
  Image8 color;   // RGB8 sRGB
};
BrickMaps createBricks(const BrickDesc& desc = {});

// Riveted plates: a grid of domed rivets, grooves between plates, a little hammered noise.
struct RivetDesc {
  int size = 256;
  int perSide = 4;        // rivets per side (one plate per texture)
  float radius = 0.045f;  // rivet radius, fraction of the texture
  uint64_t seed = 9;
};
ImageF createRivetHeight(const RivetDesc& desc = {});

// Fractal value noise, tiling: a bumpy, hammered surface.
ImageF createNoiseHeight(int size = 256, int cells = 8, uint64_t seed = 3);

// A tangent-space normal map from a height field: n = normalize(-dh/du, -dh/dv, 1) with v up
// the image (OpenGL's convention: green points up), the height's full range `depth` texels
// deep. Stored as x, y, z in [0, 255] by round((n + 1) * 127.5): 3 channels (RGB8), or 2 (RG8,
// z left for the shader to rebuild: slide 48).
Image8 heightToNormalMap(const ImageF& height, float depth, int channels);

// Fur strands (slides 54-58): per texel a strand of random length in (0.5, 1] with probability
// `density`, else none (0). One channel, linear; sampled with bilinear filtering each strand
// is a small pyramid, so a rising threshold per shell makes it taper.
Image8 createStrandTexture(int size = 256, float density = 0.6f, uint64_t seed = 1);

}  // namespace shadelab
