// The diffuse floor's physics, shared by the built-in scene's test and the scene-file test: a
// plain gray floor (sRGB 200) lit by (10, 10, 8) * kFloorExposure at (0, 10, 0), seen from
// (0, 7, 9) looking at the origin (fov 1.2), must show E = I max(0, N.L) / d^2 times the
// albedo at each chosen floor point, to one 8-bit code value.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "base/image.h"

namespace shadelab::test {

inline constexpr float kFloorExposure = 2.0f;

struct PhysicsCheck {
  int checked = 0;
  std::vector<std::string> failures;
};

PhysicsCheck checkFloorIrradiance(const Result<Image8>& image, int width, int height);

}  // namespace shadelab::test
