// Procedural textures, so the default run needs no files: deterministic for a given seed.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "base/image.h"

namespace shadelab {

// A wooden floor: planks running along u, each board with its own grain (warped growth-ring
// lines along the board plus fine fibres), tone and staggered end joints, dark seams between.
struct WoodDesc {
  int size = 512;
  int planks = 8;                        // boards across the texture (along v)
  float grainLines = 7.0f;               // growth-ring lines across one board
  glm::vec3 light{0.74f, 0.52f, 0.31f};  // sRGB colors of early and late wood
  glm::vec3 dark{0.50f, 0.31f, 0.16f};
  glm::vec3 seam{0.16f, 0.10f, 0.06f};
  uint64_t seed = 1;
};

struct CheckerDesc {
  int size = 256;
  int squares = 8;  // per side
  glm::vec3 a{0.9f, 0.9f, 0.9f};
  glm::vec3 b{0.2f, 0.2f, 0.2f};
};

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
