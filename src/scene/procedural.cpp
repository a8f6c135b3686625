// Procedural wood and checker textures from PCG-seeded value noise.
#include "scene/procedural.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "base/pcg.h"

namespace shadelab {

namespace {

uint8_t toByte(float v) {
  return uint8_t(std::lround(glm::clamp(v, 0.0f, 1.0f) * 255.0f));
}

float smooth(float t) {
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

ValueNoise::ValueNoise(uint64_t seed, int periodX, int periodY, int octaves)
    : periodX_(periodX), periodY_(periodY) {
  for (int o = 0; o < octaves; ++o) {
    Pcg32 rng(seed, uint64_t(o));
    std::vector<float>& table = tables_.emplace_back(size_t(periodX << o) * size_t(periodY << o));
    for (float& v : table) v = rng.nextFloat();
  }
}

float ValueNoise::lattice(int x, int y, int octave) const {
  int px = periodX_ << octave, py = periodY_ << octave;
  x = ((x % px) + px) % px;
  y = ((y % py) + py) % py;
  return tables_[size_t(octave)][size_t(y) * size_t(px) + size_t(x)];
}

float ValueNoise::fractal(float x, float y, int octaves) const {
  float sum = 0.0f, amplitude = 0.5f, total = 0.0f;
  assert(octaves <= int(tables_.size()));
  for (int o = 0; o < octaves; ++o) {
    float scale = float(1 << o);
    float sx = x * scale, sy = y * scale;
    float fx = std::floor(sx), fy = std::floor(sy);
    int ix = int(fx), iy = int(fy);
    float tx = smooth(sx - fx), ty = smooth(sy - fy);
    float a = lattice(ix, iy, o), b = lattice(ix + 1, iy, o);
    float c = lattice(ix, iy + 1, o), d = lattice(ix + 1, iy + 1, o);
    sum += amplitude * glm::mix(glm::mix(a, b, tx), glm::mix(c, d, tx), ty);
    total += amplitude;
    amplitude *= 0.5f;
  }
  return sum / total;
}

Image8 createWoodTexture(const WoodDesc& d) {
  Image8 image = Image8::create(d.size, d.size, 3);
  ValueNoise warp(d.seed, 4, 4), fibre(d.seed + 1, 64, 4);
  const float pixel = 1.0f / float(d.size);
  for (int y = 0; y < d.size; ++y) {
    float v = (float(y) + 0.5f) * pixel;
    int plank = std::min(d.planks - 1, int(v * float(d.planks)));
    float across = v * float(d.planks) - float(plank);  // 0..1 across this plank
    // Each plank has two end joints half a tile apart, so the pattern tiles in u.
    Pcg32 rng(d.seed, uint64_t(plank) + 1000u);
    float joint = rng.nextFloat();
    float tone[2] = {0.86f + 0.24f * rng.nextFloat(), 0.86f + 0.24f * rng.nextFloat()};
    float phase[2] = {rng.nextFloat() * 10.0f, rng.nextFloat() * 10.0f};
    for (int x = 0; x < d.size; ++x) {
      float u = (float(x) + 0.5f) * pixel;
      float along = u - joint - std::floor(u - joint);  // 0..1 from the first joint
      int board = along < 0.5f ? 0 : 1;
      float distJoint = std::min({along, std::abs(along - 0.5f), 1.0f - along});
      bool seam = across * float(d.size) / float(d.planks) < 1.5f || distJoint < 1.2f * pixel;
      // Growth-ring lines along the board, bent by low-frequency noise.
      float w = warp.fractal(u * 4.0f, v * 4.0f, 3) - 0.5f;
      float ring = across * d.grainLines + phase[board] + w * 3.0f;
      float t = ring - std::floor(ring);
      float late = glm::smoothstep(0.6f, 0.85f, t) * (1.0f - glm::smoothstep(0.85f, 1.0f, t));
      float f = fibre.fractal(u * 64.0f, v * 4.0f, 2) - 0.5f;
      glm::vec3 c =
          glm::mix(d.light, d.dark, glm::clamp(late + 0.35f * f, 0.0f, 1.0f)) * tone[board];
      if (seam) c = d.seam;
      uint8_t* p = image.at(x, y);
      for (int k = 0; k < 3; ++k) p[k] = toByte(c[k]);
    }
  }
  return image;
}

Image8 createCheckerTexture(const CheckerDesc& d) {
  Image8 image = Image8::create(d.size, d.size, 3);
  for (int y = 0; y < d.size; ++y) {
    for (int x = 0; x < d.size; ++x) {
      bool odd = ((x * d.squares / d.size) + (y * d.squares / d.size)) & 1;
      glm::vec3 c = odd ? d.b : d.a;
      uint8_t* p = image.at(x, y);
      for (int k = 0; k < 3; ++k) p[k] = toByte(c[k]);
    }
  }
  return image;
}

}  // namespace shadelab
