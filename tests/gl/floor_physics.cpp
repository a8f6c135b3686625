// The diffuse floor's physics check (floor_physics.h): each pixel's floor point, by the formula.
#include "gl/floor_physics.h"

#include <cmath>
#include <sstream>

#include <glm/matrix.hpp>

#include "base/color.h"
#include "scene/camera.h"

namespace shadelab::test {

PhysicsCheck checkFloorIrradiance(const Result<Image8>& image, int width, int height) {
  const int kWidth = width, kHeight = height;
  PhysicsCheck result;
  if (!image) {
    result.failures.push_back(image.error().message);
    return result;
  }
  const glm::vec3 intensity = glm::vec3(10, 10, 8) * kFloorExposure, lightPos(0, 10, 0);
  Camera camera{.eye = {0, 7, 9}, .target = {0, 0, 0}};
  glm::mat4 viewProj = camera.projection(float(kWidth) / kHeight) * camera.view();
  glm::mat4 inverse = glm::inverse(viewProj);
  const float albedo = srgb8ToLinear(200);
  const glm::vec3 points[] = {{0, 0, 0},   {3, 0, 0},  {-3, 0, 1}, {0, 0, 4}, {5, 0, -3},
                              {-6, 0, -6}, {2, 0, -8}, {-8, 0, 2}, {7, 0, 5}, {0, 0, -9}};
  for (glm::vec3 p : points) {
    glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    int px = int(std::floor((ndc.x * 0.5f + 0.5f) * kWidth));
    int py = int(std::floor((0.5f - ndc.y * 0.5f) * kHeight));  // top row first
    if (px < 0 || py < 0 || px >= kWidth || py >= kHeight) continue;
    // The floor point this pixel's center actually sees.
    glm::vec2 center((px + 0.5f) / kWidth * 2.0f - 1.0f, 1.0f - (py + 0.5f) / kHeight * 2.0f);
    glm::vec4 a = inverse * glm::vec4(center, -1.0f, 1.0f),
              b = inverse * glm::vec4(center, 1.0f, 1.0f);
    glm::vec3 origin = glm::vec3(a) / a.w, dir = glm::normalize(glm::vec3(b) / b.w - origin);
    glm::vec3 hit = origin + dir * (-origin.y / dir.y);
    glm::vec3 L = lightPos - hit;
    float d = glm::length(L);
    float cosTheta = std::max(0.0f, L.y / d);  // N = (0, 1, 0)
    glm::vec3 expected = albedo * intensity * cosTheta / (d * d);
    const uint8_t* got = image->at(px, py);
    ++result.checked;
    for (int c = 0; c < 3; ++c) {
      int want = linearToSrgb8(expected[c]);
      if (std::abs(int(got[c]) - want) > 1) {
        std::ostringstream s;
        s << "floor (" << hit.x << ", " << hit.z << ") pixel (" << px << ", " << py << ") channel "
          << c << ": got " << int(got[c]) << ", I cos(theta)/d^2 gives " << want;
        result.failures.push_back(s.str());
      }
    }
  }
  return result;
}

}  // namespace shadelab::test
