// The live reference without threads (the page's): the mean of passes 0, 1, ... at 1 spp each,
// pass n the trace of sample set n (TraceDesc::sequence), as ProgressiveTrace's passes, traced a
// band of rows at a time for as long as step() is given, between the page's frames.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/image.h"
#include "scene/scene.h"
#include "trace/reference_shading.h"
#include "trace/tracer.h"

namespace shadelab {

class SteppedTrace {
 public:
  // What shades the custom materials on the surface entry point from the next restart() on
  // (null, as at first: they are traced as their trace_as technique, and one without fails).
  void setShading(std::unique_ptr<ReferenceShading> shading);
  // Starts over on a copy of `scene` at `size`, its world kept where its geometry is the last
  // view's (a camera move, most Params); fails as Tracer::create or the shading fails (the last
  // view's passes are dropped either way).
  Result<void> restart(const Scene& scene, glm::ivec2 size);
  // Traces bands of rows until `seconds` have passed (one band at least) or `maxSpp` passes are
  // done; true when a pass was completed (image() changed).
  Result<bool> step(double seconds, int maxSpp = 4096);

  bool started() const { return tracer_ != nullptr; }
  int spp() const { return spp_; }       // the passes completed, averaged in image()
  int rowsDone() const { return row_; }  // of the pass under way
  glm::ivec2 size() const { return size_; }
  const Image8& image() const { return image_; }  // RGB8 sRGB; empty before the first pass
  double raysPerSecond() const { return seconds_ > 0.0 ? double(rays_) / seconds_ : 0.0; }

 private:
  static constexpr int kBand = 16;  // rows a trace call: one row of tiles
  std::unique_ptr<Scene> scene_;    // the Tracer's, which keeps a reference to it
  std::unique_ptr<Tracer> tracer_;
  std::unique_ptr<ReferenceShading> shading_;
  RecordShader* shader_ = nullptr;  // shading_'s for scene_
  glm::ivec2 size_{0};
  std::vector<double> sum_;  // the completed passes' linear values, summed
  std::vector<float> pass_;  // the pass under way, rows 0 .. row_ - 1 filled
  int row_ = 0, spp_ = 0;
  Image8 image_;
  uint64_t rays_ = 0;
  double seconds_ = 0.0;
};

}  // namespace shadelab
