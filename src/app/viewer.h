// `shadelab view`: a window onto any scene — orbit/fly camera, every Param as a widget, time
// controls, a frame-time graph, screenshots — with live shader editing (save a shader, see it).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/image.h"
#include "trace/probe.h"

#include <glm/vec2.hpp>

namespace shadelab {

class Viewer;

struct ViewOptions {
  std::string scene = "diffuse";
  std::string size = "1280x720";  // the window; scripted runs render exactly this size
  int msaa = 4;
  std::vector<std::string> sets;  // "name=value"
  std::string shaderDir;          // "" : found next to the binary
  bool glDebug = false;
  int frames = 0;             // > 0: scripted — draw this many frames, then exit
  std::optional<float> time;  // a fixed animation time (no clock)
  std::string screenshot;     // written after the last scripted frame
  std::string watch;          // FILE:LINE:EXPR: its value at each probed pixel (the panel's too)
  bool withPanel = false;     // the screenshot shows the whole window, panel included
  bool visible = true;
  // Called after every frame is shown (tests script edits between frames with it).
  std::function<void(Viewer&, int frame)> afterFrame;
};

class Viewer {
 public:
  ~Viewer();
  // Opens the window (fails with a clear message when there is no display) and the scene.
  static Result<std::unique_ptr<Viewer>> open(const ViewOptions& options);
  // The frame loop, until the window closes or the scripted frames are done.
  Result<void> run();

  // The last compile or link error of a shader edit ("" when the shaders are good).
  const std::string& shaderError() const;
  // The last failed rebuild or scene-file reload ("" when the scene on screen is current).
  const std::string& sceneError() const;
  // The scene as last drawn (without the panel), RGB8 top row first.
  Image8 readback() const;
  // What pixel (x, y) of the picture as last drawn sees ((0, 0) top left): the tracer's terms
  // (trace/probe.h) and the rasterizer's sRGB value there, shown in the panel's probe window
  // until the next probe. The P key probes the pixel under the cursor.
  struct Probe {
    glm::ivec2 pixel{0};
    PixelProbe terms;
    glm::ivec3 raster{0};
    // With a watch (--watch, or the probe window's field): the expression's value there, its
    // component count (0: the line did not run for this pixel), or why there is none.
    glm::vec3 watched{0.0f};
    int watchedComponents = 0;
    std::string watchError;
  };
  Result<Probe> probe(glm::ivec2 pixel);

  struct State;

 private:
  Viewer() = default;
  std::unique_ptr<State> s_;
};

// The command: one line on stderr and exit code 2 on any failure.
int runView(const ViewOptions& options);

}  // namespace shadelab
