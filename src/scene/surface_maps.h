// Procedural surface detail: height fields (bricks, rivets, noise) and the tangent-space normal
// maps made from them (slides 46-48), and the fur's strand texture (slides 54-60).
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "base/image.h"
#include "scene/recipes.h"

namespace shadelab {

struct BrickMaps {
  ImageF height;  // 1 channel, 0 (mortar) .. 1 (brick face)
  Image8 color;   // RGB8 sRGB
};
BrickMaps createBricks(const BrickDesc& desc = {});

ImageF createRivetHeight(const RivetDesc& desc = {});

ImageF createNoiseHeight(const NoiseDesc& desc = {});

// A tangent-space normal map from a height field: n = normalize(-dh/du, -dh/dv, 1) with v up
// the image (OpenGL's convention: green points up), the height's full range `depth` texels
// deep. Stored as x, y, z in [0, 255] by round((n + 1) * 127.5): 3 channels (RGB8), or 2 (RG8,
// z left for the shader to rebuild: slide 48).
Image8 heightToNormalMap(const ImageF& height, float depth, int channels);

// Fur strands (slides 54-58): per texel a strand of random length in (0.5, 1] with probability
// `density`, else none (0). One channel, linear; sampled with bilinear filtering each strand
// is a small pyramid, so a rising threshold per shell makes it taper.
Image8 createStrandTexture(const StrandDesc& desc = {});

}  // namespace shadelab
