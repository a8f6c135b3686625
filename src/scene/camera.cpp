// Camera matrices.
#include "scene/camera.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <glm/geometric.hpp>

namespace shadelab {

glm::mat4 Camera::toWorld() const {
  // The "Operations" slide's frame: z from eye to target, x = z x up, y = x x z. A GL camera
  // looks down its -z axis, so its third axis is -z.
  glm::vec3 z = glm::normalize(target - eye);
  glm::vec3 x = glm::normalize(glm::cross(z, up));
  glm::vec3 y = glm::cross(x, z);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(x, 0.0f);
  m[1] = glm::vec4(y, 0.0f);
  m[2] = glm::vec4(-z, 0.0f);
  m[3] = glm::vec4(eye, 1.0f);
  return m;
}

glm::mat4 Camera::view() const {
  // Inverse of a rigid transform: transpose the rotation, rotate back the translation.
  glm::mat4 w = toWorld();
  glm::mat3 rt = glm::transpose(glm::mat3(w));
  glm::mat4 v(rt);
  v[3] = glm::vec4(-(rt * glm::vec3(w[3])), 1.0f);
  return v;
}

Result<void> validateCamera(const Camera& c) {
  glm::vec3 forward = c.target - c.eye;
  float distance = glm::length(forward);
  if (!(distance > 1e-6f)) return makeError("camera: eye and target are the same point");
  float upLength = glm::length(c.up);
  if (!(upLength > 1e-6f)) return makeError("camera: up is a zero vector");
  if (glm::length(glm::cross(forward / distance, c.up / upLength)) < 1e-4f)
    return makeError("camera: up points along the view direction; pick another up");
  if (!(c.fovY > 0.0f && c.fovY < 3.14159f))
    return makeError("camera: field of view {} is outside (0, pi)", c.fovY);
  if (!(c.near > 0.0f && c.far > c.near)) return makeError("camera: needs 0 < near < far");
  return {};
}

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(fovY, aspect, near, far);
}

}  // namespace shadelab
