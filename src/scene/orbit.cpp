// Orbit and fly camera control.
#include "scene/orbit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace shadelab {

namespace {

constexpr float kMaxPitch = 1.55f;  // just short of straight up or down

glm::vec3 forwardOf(float yaw, float pitch) {
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

}  // namespace

Orbit Orbit::fromCamera(const Camera& camera) {
  Orbit o;
  o.target = camera.target;
  glm::vec3 d = camera.target - camera.eye;
  o.distance = std::max(glm::length(d), 1e-4f);
  d /= o.distance;
  o.pitch = std::clamp(std::asin(std::clamp(d.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  o.yaw = std::atan2(d.x, -d.z);
  return o;
}

glm::vec3 Orbit::eye() const {
  return target - forwardOf(yaw, pitch) * distance;
}

void Orbit::applyTo(Camera& camera) const {
  camera.eye = eye();
  camera.target = target;
}

void Orbit::rotate(glm::vec2 delta, float pixelsPerTurn) {
  const float pi = std::numbers::pi_v<float>;
  yaw += delta.x / pixelsPerTurn * pi;
  pitch = std::clamp(pitch - delta.y / pixelsPerTurn * pi, -kMaxPitch, kMaxPitch);
}

void Orbit::zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.9f, steps), 1e-3f, 1e5f);
}

void Orbit::pan(glm::vec2 delta, float viewHeight, float fovY) {
  glm::vec3 forward = forwardOf(yaw, pitch);
  glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  glm::vec3 up = glm::cross(right, forward);
  float unitsPerPixel = 2.0f * distance * std::tan(fovY * 0.5f) / std::max(viewHeight, 1.0f);
  target += (-delta.x * right + delta.y * up) * unitsPerPixel;
}

void Orbit::fly(glm::vec3 move) {
  glm::vec3 forward = forwardOf(yaw, pitch);
  glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  glm::vec3 up = glm::cross(right, forward);
  target += move.x * right + move.y * up + move.z * forward;
}

}  // namespace shadelab
