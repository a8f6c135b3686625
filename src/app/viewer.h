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
  std::string record;         // a clip (.mp4, .webm, .gif) of every frame shown, from the start
  std::string watch;          // FILE:LINE:EXPR: its value at each probed pixel (the panel's too)
  bool withPanel = false;     // the screenshot shows the whole window, panel included
  bool reference = false;     // open showing the live reference (the R key's first picture)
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
    // The live reference's sRGB value there and its spp (0: no reference of this view yet).
    glm::ivec3 reference{0};
    int referenceSpp = 0;
  };
  Result<Probe> probe(glm::ivec2 pixel);

  // What the window shows; R cycles through them. While it is not the raster, the tracer
  // refines the view on screen in the background (trace/progressive.h), 1 spp first, starting
  // over on any change of the camera, a Param, the scene or the size (and, finishing its pass
  // first, of the animation's time).
  enum class Picture { Raster, Reference, Flip };
  void show(Picture picture);
  Picture shown() const;
  // The live reference as it stands: its picture, spp, which view it is of (counting from 1
  // with every restart), rays per second, and the time to its first picture. nullopt: none yet.
  struct Reference {
    Image8 image;
    int spp = 0;
    uint64_t view = 0;
    double raysPerSecond = 0.0;
    double firstSeconds = 0.0;
    // With FLIP shown: the mean of the map on screen, the raster against this view's reference
    // (-1 until one is computed), and the spp of the reference it was computed from.
    float flip = -1.0f;
    int flipSpp = 0;
  };
  std::optional<Reference> reference() const;
  // A Param as --set takes it ("light0.color=1,0,0", "camera.eye=0,2,8"), applied as the panel
  // applies it (the scene rebuilt), or for the camera's as a drag does (posed, not rebuilt); for
  // scripts and tests.
  Result<void> set(const std::string& assignment);
  // Ends run() after the frame being drawn.
  void close();

  struct State;

 private:
  Viewer() = default;
  std::unique_ptr<State> s_;
};

// The command: one line on stderr and exit code 2 on any failure.
int runView(const ViewOptions& options);

}  // namespace shadelab
