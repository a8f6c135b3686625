// The three transforms a scene is built from, as matrices on their own (column vectors:
// world = parent * local, so translate(t) * rotate(a, axis) * scale(s) scales first).
#pragma once

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace shadelab {

inline glm::mat4 translate(glm::vec3 offset) {
  return glm::translate(glm::mat4(1.0f), offset);
}
inline glm::mat4 rotate(float radians, glm::vec3 axis) {
  return glm::rotate(glm::mat4(1.0f), radians, axis);
}
inline glm::mat4 scale(glm::vec3 factors) {
  return glm::scale(glm::mat4(1.0f), factors);
}

}  // namespace shadelab
