// Procedural textures, so the default run needs no files: deterministic for a given seed.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "base/image.h"
#include "scene/recipes.h"

namespace shadelab {

// RGB8, sRGB-encoded, tiling seamlessly.
Image8 createWoodTexture(const WoodDesc& desc = {});
Image8 createCheckerTexture(const CheckerDesc& desc = {});

// Smooth value noise in [0, 1], tiling every periodX x periodY lattice cells (at the first octave).
// Deterministic for a seed; the lattice values of `octaves` octaves are drawn up front.
class ValueNoise {
 public:
  ValueNoise(uint64_t seed, int periodX, int periodY, int octaves = 4);
  float at(float x, float y) const { return fractal(x, y, 1); }
  // Sum of octaves (at most the constructor's), each twice the frequency and half the amplitude.
  float fractal(float x, float y, int octaves) const;

 private:
  float lattice(int x, int y, int octave) const;
  int periodX_;
  int periodY_;
  std::vector<std::vector<float>> tables_;  // one lattice per octave, (periodX << o) wide
};

}  // namespace shadelab
