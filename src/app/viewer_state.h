// The viewer's state, shared by its frame loop (viewer.cpp), input (viewer_input.cpp) and
// panel (viewer_panel.cpp). Internal to app/.
#pragma once

#include "gpu/gl.h"  // epoxy before GLFW, which would otherwise pull in GL/gl.h

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <array>
#include <deque>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "app/app.h"
#include "app/viewer.h"
#include "demos/demo.h"
#include "explain/instrument.h"
#include "gpu/context.h"
#include "gpu/framebuffer.h"
#include "live/live_scene.h"
#include "trace/progressive.h"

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
  CameraMove cameraInput(float dt) const;
  // The frame's inputs for the shaders (FrameInputs): the clock, the frame, iMouse from the left
  // button over the picture, iDate.
  void updateInputs(float dt, int frame);
  bool mouseDown = false;  // the left button went down over the picture and is held
  void drawPanel(float dt);
  void drawFrameTimes(float dt);
  void drawShaderError();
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

  // The live reference (viewer_reference.cpp): the picture shown, the tracer refining the view,
  // what it was last given, its newest picture and the FLIP map against the raster.
  Viewer::Picture picture = Viewer::Picture::Raster;
  std::unique_ptr<ProgressiveTrace> tracer;
  std::optional<ReferenceView> traced;  // what the tracer was last given
  Image8 tracedRaster;                  // the raster picture of that view (FLIP's other side)
  uint64_t tracedRasterView = 0;        // the view tracedRaster is of
  uint64_t requestedView = 0;  // the view the tracer was last given (ProgressiveTrace's count)
  std::shared_ptr<const ReferenceFrame> referenceShown;  // the newest picture taken
  const ReferenceFrame& referenceFrame() const {
    static const ReferenceFrame kNone;
    return referenceShown ? *referenceShown : kNone;
  }
  Framebuffer referenceTarget;  // referenceFrame's picture (or the FLIP map) to blit
  bool referenceShowsHeat = false;
  std::future<Result<ImageComparison>> heat;
  std::pair<uint64_t, int> heatOf;  // the view and spp of the frame the FLIP map is of
  float heatMean = 0.0f;
  int heatSpp = 0;  // of the reference the map on screen was computed from
  bool rKey = false;
  void updateReference();
  void drawReferencePanel();
  bool presentReference();
  // Whether the window shows the reference (or its FLIP map) in place of the raster.
  bool showsReference() const;
};

// Seconds since the window system started (GLFW's clock).
inline float viewerClock() {
  return float(glfwGetTime());
}

}  // namespace shadelab
