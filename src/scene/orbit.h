// Interactive camera control without a window: orbit a target (drag), zoom (scroll), pan
// (right-drag), and fly (WASD + look), each a pure change to a Camera.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/camera.h"

namespace shadelab {

// Angles from the camera's up axis (taken as world y): yaw about y, pitch above the horizon.
struct Orbit {
  glm::vec3 target{0.0f};
  float distance = 5.0f;
  float yaw = 0.0f;    // radians; 0 looks down -z
  float pitch = 0.0f;  // radians, kept inside (-pi/2, pi/2)

  static Orbit fromCamera(const Camera& camera);
  glm::vec3 eye() const;
  // Writes eye and target (up stays) into the camera.
  void applyTo(Camera& camera) const;

  // Drag by `delta` pixels: half a turn per `pixelsPerTurn`.
  void rotate(glm::vec2 delta, float pixelsPerTurn = 600.0f);
  // Scroll `steps` notches: each moves 10% closer (positive) or further.
  void zoom(float steps);
  // Right-drag by `delta` pixels of a view `viewHeight` pixels high with vertical FOV `fovY`:
  // the target moves with the pointer.
  void pan(glm::vec2 delta, float viewHeight, float fovY);
  // Fly: move along (right, up, forward) in world units; the target moves with the eye.
  void fly(glm::vec3 move);
};

}  // namespace shadelab
