// Procedural textures: deterministic, seed-dependent, tiling, in the expected colors.
#include <gtest/gtest.h>

#include <cstdlib>

#include "scene/procedural.h"

namespace shadelab {
namespace {

TEST(Procedural, WoodIsDeterministicAndSeeded) {
  Image8 a = createWoodTexture({.size = 64}), b = createWoodTexture({.size = 64});
  Image8 c = createWoodTexture({.size = 64, .seed = 2});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(a.channels, 3);
  // Brown: red above green above blue everywhere.
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t* p = a.at(x, y);
      ASSERT_GT(p[0], p[1]);
      ASSERT_GT(p[1], p[2]);
    }
}

TEST(Procedural, WoodTilesWithoutASeam) {
  Image8 w = createWoodTexture({.size = 256});
  // Across the wrap, neighbours differ no more than neighbours inside the image do.
  auto diff = [&](int x0, int y0, int x1, int y1) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d += std::abs(int(w.at(x0, y0)[k]) - int(w.at(x1, y1)[k]));
    return d;
  };
  long inside = 0, across = 0;
  for (int i = 0; i < 256; ++i) {
    inside += diff(127, i, 128, i) + diff(i, 127, i, 128);
    across += diff(255, i, 0, i) + diff(i, 255, i, 0);
  }
  EXPECT_LT(across, inside * 3 + 256);
}

TEST(Procedural, CheckerAlternates) {
  Image8 c = createCheckerTexture({.size = 16, .squares = 4});
  EXPECT_EQ(c.at(0, 0)[0], c.at(8, 8)[0]);
  EXPECT_NE(c.at(0, 0)[0], c.at(4, 0)[0]);
  EXPECT_NE(c.at(0, 0)[0], c.at(0, 4)[0]);
}

TEST(Procedural, NoiseIsSmoothAndBounded) {
  ValueNoise noise(3, 8, 8);
  float last = noise.at(0.0f, 0.5f);
  for (int i = 1; i <= 800; ++i) {
    float v = noise.fractal(float(i) * 0.01f, 0.5f, 3);
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 1.0f);
    float u = noise.at(float(i) * 0.01f, 0.5f);
    EXPECT_LT(std::abs(u - last), 0.1f);
    last = u;
  }
  EXPECT_FLOAT_EQ(noise.at(0.3f, 0.7f), noise.at(8.3f, 0.7f));  // period 8
}

}  // namespace
}  // namespace shadelab
