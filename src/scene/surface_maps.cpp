// Height fields, normal maps and strand textures, deterministic for a seed.
#include "scene/surface_maps.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "base/pcg.h"
#include "scene/procedural.h"

namespace shadelab {

namespace {

uint8_t toByte(float v) {
  return uint8_t(std::lround(glm::clamp(v, 0.0f, 1.0f) * 255.0f));
}

float heightAt(const ImageF& h, int x, int y) {
  x = ((x % h.width) + h.width) % h.width;
  y = ((y % h.height) + h.height) % h.height;
  return *h.at(x, y);
}

}  // namespace

BrickMaps createBricks(const BrickDesc& d) {
  BrickMaps maps{ImageF::create(d.size, d.size, 1), Image8::create(d.size, d.size, 3)};
  ValueNoise grain(d.seed, 16, 16, 4);
  float course = float(d.size) / float(d.rows);    // texels per course
  float length = float(d.size) / float(d.perRow);  // texels per brick
  for (int y = 0; y < d.size; ++y) {
    int row = int(float(y) / course);
    float fy = (float(y) + 0.5f) / course - float(row);  // 0..1 within the course
    float shift = row % 2 ? 0.5f : 0.0f;
    for (int x = 0; x < d.size; ++x) {
      float bx = (float(x) + 0.5f) / length + shift;
      int brick = int(std::floor(bx));
      float fx = bx - float(brick);
      // Distance to the brick's edge, in brick heights; the mortar takes `mortar` of it.
      float edge = std::min({fy, 1.0f - fy, fx * length / course, (1.0f - fx) * length / course});
      float inside = glm::smoothstep(d.mortar * 0.5f, d.mortar * 0.5f + d.bevel, edge);
      float n = grain.at(float(x) / float(d.size) * 16.0f, float(y) / float(d.size) * 16.0f);
      *maps.height.at(x, y) = inside * (0.9f + 0.1f * n);
      Pcg32 rng(d.seed, uint64_t(row * 1000 + ((brick % d.perRow) + d.perRow) % d.perRow));
      float tone = 0.8f + 0.35f * rng.nextFloat();
      glm::vec3 brickColor = d.brick * tone * (0.85f + 0.3f * n);
      glm::vec3 c = glm::mix(d.joint * (0.8f + 0.3f * n), brickColor, glm::step(0.02f, inside));
      for (int k = 0; k < 3; ++k) maps.color.at(x, y)[k] = toByte(c[k]);
    }
  }
  return maps;
}

ImageF createRivetHeight(const RivetDesc& d) {
  ImageF h = ImageF::create(d.size, d.size, 1);
  ValueNoise noise(d.seed, 8, 8, 4);
  float cell = 1.0f / float(d.perSide);
  for (int y = 0; y < d.size; ++y)
    for (int x = 0; x < d.size; ++x) {
      glm::vec2 p((float(x) + 0.5f) / float(d.size), (float(y) + 0.5f) / float(d.size));
      // Nearest rivet, at the center of its cell.
      glm::vec2 c = (glm::floor(p / cell) + 0.5f) * cell;
      float r = glm::length(p - c) / d.radius;
      float dome = r < 1.0f ? std::sqrt(1.0f - r * r) : 0.0f;
      // A groove where plates meet, at the texture's edges.
      glm::vec2 e = glm::min(p, 1.0f - p);
      float groove = glm::smoothstep(0.0f, 0.012f, std::min(e.x, e.y));
      float hammered = 0.06f * noise.at(p.x * 8.0f, p.y * 8.0f);
      *h.at(x, y) = 0.35f * groove + 0.55f * dome + hammered;
    }
  return h;
}

ImageF createNoiseHeight(const NoiseDesc& d) {
  const int size = d.size, cells = d.cells;
  ImageF h = ImageF::create(size, size, 1);
  ValueNoise noise(d.seed, cells, cells, 5);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      *h.at(x, y) = noise.fractal(float(x) / float(size) * float(cells),
                                  float(y) / float(size) * float(cells), 5);
  return h;
}

Image8 heightToNormalMap(const ImageF& height, float depth, int channels) {
  Image8 map = Image8::create(height.width, height.height, channels);
  for (int y = 0; y < height.height; ++y)
    for (int x = 0; x < height.width; ++x) {
      float du = 0.5f * (heightAt(height, x + 1, y) - heightAt(height, x - 1, y)) * depth;
      // Rows run down the image; v runs up it.
      float dv = 0.5f * (heightAt(height, x, y - 1) - heightAt(height, x, y + 1)) * depth;
      glm::vec3 n = glm::normalize(glm::vec3(-du, -dv, 1.0f));
      for (int c = 0; c < channels; ++c)
        map.at(x, y)[c] = uint8_t(std::lround((n[c] + 1.0f) * 127.5f));
    }
  return map;
}

Image8 createStrandTexture(const StrandDesc& d) {
  const float density = d.density;
  Image8 strands = Image8::create(d.size, d.size, 1);
  Pcg32 rng(d.seed);
  for (uint8_t& v : strands.pixels) {
    float present = rng.nextFloat(), length = rng.nextFloat();
    v = present < density ? toByte(0.5f + 0.5f * length) : 0;
  }
  return strands;
}

}  // namespace shadelab
