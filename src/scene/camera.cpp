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

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(fovY, aspect, near, far);
}

}  // namespace shadelab
