// What both renderers made of one of check's scenes, and the judging of it: which pixels are
// the subject's, how far apart the pictures are there, and where the shader is furthest off.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "base/error.h"
#include "base/image.h"
#include "scene/scene.h"

namespace shadelab::checking {

struct Frame {
  int size = 0;
  Image8 raster, traced;
  std::vector<uint8_t> judged;     // 1: the subject, away from its outline
  std::vector<glm::vec3> points;   // the world point each pixel's centre sees
  std::vector<glm::vec3> normals;  // ... and its interpolated normal, facing the eye
};

glm::vec3 linearAt(const Image8& image, int x, int y);
// The largest difference of the two pictures' channels at a pixel, in 8-bit sRGB codes.
int codeDifference(const Frame& f, int x, int y);
// The subject's pixels whose 3x3 neighbourhood is all the subject, with the point and normal
// each sees: an outline pixel's one sample may fall on either side in either renderer.
Result<void> findSubject(const Scene& scene, Frame& f);
// Where the shader is furthest off: the point, the pixel, both values.
std::string worst(const Frame& f);
// The floor's mistake from how the shader's irradiance over the tracer's varies with distance
// and angle (log-log slopes), and per channel; empty where none is named.
std::string diagnoseFalloff(const Frame& f, const Scene& scene);

}  // namespace shadelab::checking
