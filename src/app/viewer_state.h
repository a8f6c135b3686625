// The viewer's state, shared by its frame loop (viewer.cpp), input (viewer_input.cpp) and
// panel (viewer_panel.cpp). Internal to app/.
#pragma once

#include "gpu/gl.h"  // epoxy before GLFW, which would otherwise pull in GL/gl.h

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <array>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "app/viewer.h"
#include "base/shader_source.h"
#include "demos/demo.h"
#include "gpu/context.h"
#include "live/live_scene.h"

namespace shadelab {

struct Viewer::State {
  ViewOptions options;
  std::string shaderDir;
  std::unique_ptr<Context> context;
  GLFWwindow* window = nullptr;
  bool imgui = false;
  // The scene (a built-in one or a scene file), its Params, the renderer drawing it, and the
  // files it watches; made once the window's context is.
  std::optional<LiveScene> live;
  glm::ivec2 renderSize{0};
  std::string sceneError;  // the last failed rebuild (the previous scene stays)
  bool dirty = false;
  double lastRebuild = 0.0;

  float time = 0.0f, speed = 1.0f;
  bool paused = false;
  bool fly = false;
  std::map<std::string, std::deque<glm::mat4>> furRing;  // newest first
  double lastRingSample = -1e9;

  double lastWatch = 0.0;
  std::string shaderError;

  std::array<float, 240> frameMs{};
  int frameCount = 0;
  int screenshots = 0;
  bool f12 = false;

  Result<void> openWindow();
  Result<void> selectScene(std::shared_ptr<const Demo> demo, bool applySets);
  void checkSceneFile();
  Result<void> rebuild();
  Result<void> resize(glm::ivec2 size);
  void pose(double now);
  void handleInput(float dt);
  // The frame's inputs for the shaders (FrameInputs): the clock, the frame, iMouse from the left
  // button over the picture, iDate.
  void updateInputs(float dt, int frame);
  bool mouseDown = false;  // the left button went down over the picture and is held
  void drawPanel(float dt);
  void drawProbe();
  void checkShaders(double now);
  void present();
  Result<void> saveScreenshot(const std::string& path);
  Image8 windowPixels() const;
  Image8 lastWindow;                   // withPanel: the last frame's window, read before the swap
  std::optional<Viewer::Probe> probe;  // the last pixel probed (P): shown in its window
  Result<Viewer::Probe> probeAt(glm::ivec2 pixel);
  std::optional<ShaderWatch> watch;   // what probeAt also reads at its pixel
  std::array<char, 512> watchText{};  // the probe window's field
  bool pKey = false;
};

// Seconds since the window system started (GLFW's clock).
inline float viewerClock() {
  return float(glfwGetTime());
}

}  // namespace shadelab
