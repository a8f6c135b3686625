// A desktop window's mouse and keys (the viewer's) as a move of the one orbit camera
// (LiveScene::moveCamera, which the page's pointer drives too): a plain function of what was
// pressed, so that a test drives it without a window.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "live/live_scene.h"

namespace shadelab {

// One frame's input, as ImGui and GLFW report it.
struct CameraInput {
  glm::vec2 mouseDelta{0.0f};                            // pixels since the last frame
  bool left = false, right = false;                      // buttons held
  float wheel = 0.0f;                                    // notches
  bool panelHasMouse = false, panelHasKeyboard = false;  // ImGui's WantCapture*
  glm::vec3 keys{0.0f};                                  // D - A, E - Q, W - S: each -1, 0 or 1
  bool shift = false;
  bool flying = false;
  float dt = 0.0f;          // seconds since the last frame
  float viewHeight = 1.0f;  // the picture's pixels
};

// Left-drag turns (about the target, or flying about the eye), right-drag pans, the wheel
// zooms; flying, WASD/QE move along the view (shift: faster), by the distance a second.
CameraMove cameraMove(const CameraInput& in);

}  // namespace shadelab
