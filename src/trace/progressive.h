// The live reference: a scene traced again and again in the background, one sample a pixel a
// pass, the passes averaged — 1 spp first, then more — starting over whenever it is given a new
// view. The viewer's reference pane.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <glm/vec2.hpp>

#include "base/image.h"
#include "scene/scene.h"
#include "trace/reference_shading.h"
#include "trace/tracer.h"

namespace shadelab {

// What the reference shows now.
struct ReferenceFrame {
  Image8 image;  // RGB8 sRGB, as TraceResult::image
  ImageF linear;
  int spp = 0;                 // the passes averaged
  uint64_t view = 0;           // which restart() it is of (1, 2, ...)
  double raysPerSecond = 0.0;  // every ray of this view's passes over their time
  double firstSeconds = 0.0;   // from restart() to this view's first (1 spp) picture
};

class ProgressiveTrace {
 public:
  // At most `maxSpp` passes a view; `threads` as TraceDesc's (0: every core), at a lower
  // priority than the caller's.
  // `shading`: what shades the custom materials on the surface entry point (null: they are
  // traced as their trace_as technique, and one without fails).
  explicit ProgressiveTrace(int maxSpp = 4096, int threads = 0,
                            std::unique_ptr<ReferenceShading> shading = nullptr);
  ~ProgressiveTrace();
  ProgressiveTrace(const ProgressiveTrace&) = delete;
  ProgressiveTrace& operator=(const ProgressiveTrace&) = delete;

  // Trace this scene (copied) at `size` from 1 spp again; returns the view's number. `now`:
  // drop the pass under way (the camera or a Param changed); otherwise it is finished and shown
  // first (a new animation frame: an animated scene still gets pictures).
  uint64_t restart(const Scene& scene, glm::ivec2 size, bool now);
  // The newest picture, if one is newer than (view, spp) `seen`; null otherwise. Shared, not
  // copied: the caller's frame loop takes it as it is.
  std::shared_ptr<const ReferenceFrame> newest(uint64_t seenView, int seenSpp) const;
  // Why the last view could not be traced ("" when it could).
  std::string error() const;

 private:
  struct Job {
    Scene scene;
    glm::ivec2 size;
    uint64_t view;
    std::chrono::steady_clock::time_point requested;
  };
  void run();
  void traceView(Job& job);
  // The worker's tracer for the job's scene: the last one's world kept where its geometry is the
  // same (a camera move, most Params), else built again; and its shader.
  Result<void> prepare(Job& job);

  const int maxSpp_, threads_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool stop_ = false;
  uint64_t views_ = 0;
  std::atomic<bool> cancel_{false};
  std::shared_ptr<const ReferenceFrame> shown_;
  std::string error_;
  // The worker's own: the scene traced, its tracer, what shades its custom materials.
  Scene traced_;
  std::unique_ptr<Tracer> tracer_;
  std::unique_ptr<ReferenceShading> shading_;
  RecordShader* shader_ = nullptr;
  std::thread worker_;
};

}  // namespace shadelab
