// Motions a scene's nodes are animated by, as plain data and the one function that evaluates
// each: the built-in scenes and scene files (docs/scene-format.md, "animation") share them, so
// that a scene written to a file moves as the built-in one does, to the bit.
#pragma once

#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace shadelab {

// offset + amplitude * sin(frequency * t + phase); cos with `cosine`.
struct Wave {
  float offset = 0.0f;
  float amplitude = 0.0f;
  float frequency = 1.0f;  // radians per second
  float phase = 0.0f;
  bool cosine = false;
  bool operator==(const Wave&) const = default;
  float at(float t) const;
};

// A joint's swing: a rotation about `axis` (unit, in the node's space) by wave(t) radians.
struct Swing {
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  Wave angle;
  bool operator==(const Swing&) const = default;
};

// rest * rotate(swings[0] at t) * rotate(swings[1] at t) * ...: joints swinging in turn.
glm::mat4 swingTransform(const glm::mat4& rest, const std::vector<Swing>& swings, float t);
// translate(x, y, z at t) * rest: a node moved along three waves.
glm::mat4 waveTransform(const glm::mat4& rest, const std::array<Wave, 3>& xyz, float t);
// The node at rest's position, turned so that its +z points at `goal` (in its parent's space,
// like rest), its scale kept, then `offset` along the turned axes (a head above its neck).
glm::mat4 faceTransform(const glm::mat4& rest, glm::vec3 goal, glm::vec3 offset);

}  // namespace shadelab
