// The motions' evaluation: each a pure function of its data and t.
#include "scene/motion.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "scene/node.h"
#include "scene/transform.h"

namespace shadelab {

float Wave::at(float t) const {
  float x = frequency * t + phase;
  return offset + amplitude * (cosine ? std::cos(x) : std::sin(x));
}

glm::mat4 swingTransform(const glm::mat4& rest, const std::vector<Swing>& swings, float t) {
  glm::mat4 m = rest;
  for (const Swing& s : swings) m = m * rotate(s.angle.at(t), s.axis);
  return m;
}

glm::mat4 waveTransform(const glm::mat4& rest, const std::array<Wave, 3>& xyz, float t) {
  return translate({xyz[0].at(t), xyz[1].at(t), xyz[2].at(t)}) * rest;
}

glm::mat4 faceTransform(const glm::mat4& rest, glm::vec3 goal, glm::vec3 offset) {
  glm::vec3 position(rest[3]);
  if (!(glm::distance(position, goal) > 1e-6f)) return rest;  // on top of it: any direction
  glm::vec3 s(glm::length(glm::vec3(rest[0])), glm::length(glm::vec3(rest[1])),
              glm::length(glm::vec3(rest[2])));
  return translate(position) * glm::mat4(rotateTowards(position, goal)) * scale(s) *
         translate(offset);
}

}  // namespace shadelab
