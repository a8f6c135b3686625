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
#include "base/clip.h"
#include "builtin/scene_spec.h"
#include "explain/instrument.h"
#include "gpu/context.h"
#include "gpu/framebuffer.h"
#include "live/live_scene.h"
#include "trace/progressive.h"

namespace shadelab {

struct Viewer::State {
  ViewOptions options;
  std::string shaderDir;
  // The scene (a built-in one or a scene file), its Params, the renderer drawing it, and the
  // files it watches; made once the window's context is.
  std::optional<LiveScene> live;

  // The window, its GL context and the panel's (ImGui).
  struct Window {
    std::unique_ptr<Context> context;
    GLFWwindow* glfw = nullptr;
    bool imgui = false;
    glm::ivec2 renderSize{0};
    Image8 lastPixels;  // withPanel: the last frame's window, read before the swap
    int screenshots = 0;
  } window;
  // What the scene's and the shaders' edits left: the last failed rebuild or reload (the
  // previous scene or programs stay) and when files were last looked at.
  struct Edits {
    std::string sceneError;
    std::string shaderError;
    bool dirty = false;  // a Param changed: rebuild
    double lastRebuild = 0.0;
    double lastWatch = 0.0;
  } edits;
  // The animation's clock and the frame times the panel plots.
  struct Clock {
    float time = 0.0f, speed = 1.0f;
    bool paused = false;
    std::array<float, 240> frameMs{};
    int frames = 0;
  } clock;
  // Keys and buttons held (each acts once per press).
  struct Keys {
    bool fly = false;  // F: the camera flies (WASD) instead of orbiting
    bool f12 = false, p = false, r = false, v = false;
    bool mouseDown = false;  // the left button went down over the picture and is held
  } keys;
  // V (or --record): the picture shown, a clip frame each frame drawn, at 60 frames a second.
  struct Recording {
    std::unique_ptr<ClipWriter> clip;
    std::string path;
    glm::ivec2 size{0};
    int frames = 0;
  } recording;
  // The probe window: the last pixel probed (P) and the watch it also reads there.
  struct Probing {
    std::optional<Viewer::Probe> last;
    std::optional<ShaderWatch> watch;
    std::array<char, 512> watchText{};  // the probe window's field
  } probing;
  // The live reference (viewer_reference.cpp): the picture shown, the tracer refining the view,
  // what it was last given, its newest picture and the FLIP map against the raster.
  struct Reference {
    Viewer::Picture picture = Viewer::Picture::Raster;
    std::unique_ptr<ProgressiveTrace> tracer;
    std::optional<ReferenceView> traced;  // what the tracer was last given
    Image8 tracedRaster;                  // the raster picture of that view (FLIP's other side)
    uint64_t tracedRasterView = 0;        // the view tracedRaster is of
    uint64_t requestedView = 0;  // the view the tracer was last given (ProgressiveTrace's count)
    std::shared_ptr<const ReferenceFrame> shown;  // the newest picture taken
    Framebuffer target;                           // the shown picture (or the FLIP map) to blit
    bool showsHeat = false;
    std::future<Result<ImageComparison>> heat;
    std::pair<uint64_t, int> heatOf;  // the view and spp of the frame the FLIP map is of
    float heatMean = 0.0f;
    int heatSpp = 0;  // of the reference the map on screen was computed from
    void stop();      // the raster shown again: the tracer stopped, its pictures dropped
  } reference;

  Result<void> openWindow();
  Result<void> selectScene(std::shared_ptr<const SceneSpec> spec, bool applySets);
  void checkSceneFile();
  Result<void> rebuild();
  Result<void> resize(glm::ivec2 size);
  void pose(double now);
  void handleInput(float dt);
  CameraMove cameraInput(float dt) const;
  // The frame's inputs for the shaders (FrameInputs): the clock, the frame, iMouse from the left
  // button over the picture, iDate.
  void updateInputs(float dt, int frame);
  void feedKeys();  // viewer_keys.cpp
  void drawPanel(float dt);
  void drawFrameTimes(float dt);
  void drawShaderError();
  void drawProbe();
  void checkShaders(double now);
  void present();
  Result<void> saveScreenshot(const std::string& path);
  // The picture the window shows without its panel: the raster, or the reference while R shows it.
  Image8 picture() const;
  // Recording (viewer_record.cpp): started at `path`, or stopped and the clip finished.
  Result<void> startRecording(const std::string& path);
  Result<void> stopRecording();
  void recordFrame();
  Image8 windowPixels() const;
  Result<Viewer::Probe> probeAt(glm::ivec2 pixel);

  const ReferenceFrame& referenceFrame() const {
    static const ReferenceFrame kNone;
    return reference.shown ? *reference.shown : kNone;
  }
  void updateReference();
  void updateHeat();
  void drawReferencePanel();
  bool presentReference();
  // Whether the window shows the reference (or its FLIP map) in place of the raster.
  bool showsReference() const;
  // Whether this frame draws the raster: but where the reference alone is shown and its view is
  // the one already traced (a picture nobody sees would take the tracer's cores).
  bool needsRaster() const;
};

// Seconds since the window system started (GLFW's clock).
inline float viewerClock() {
  return float(glfwGetTime());
}

}  // namespace shadelab
