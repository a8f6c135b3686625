// Perspective camera: eye, target, up; view built with the lecture's look-towards frame.
#pragma once

#include <glm/mat4x4.hpp>

#include <glm/vec3.hpp>
#include "base/error.h"

namespace shadelab {

struct Camera {
  glm::vec3 eye{0.0f, 4.0f, 10.0f};
  glm::vec3 target{0.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovY = 1.2f;  // radians, vertical (the course template's 1.2)
  float near = 0.1f;
  float far = 1000.0f;

  // World to camera. The camera looks down its -z axis, as OpenGL expects.
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  // Camera to world: columns are right, up, back, and the eye.
  glm::mat4 toWorld() const;
  bool operator==(const Camera&) const = default;
};

// A camera whose view cannot be built is an error, not a black image: eye on the target, `up`
// along the view direction, a field of view or clip range outside (0, pi) and 0 < near < far.
Result<void> validateCamera(const Camera& camera);

}  // namespace shadelab
