// The CPU reference ray tracer: the same Scene, the same Phong and 1/d^2 equations as the
// shaders, but with what a rasterizer fakes done for real — mirror reflections of the whole
// scene on any surface, refraction through solids, hard shadows (Scene::shadows, off by default
// to match the rasterizer). Embree finds the hits; tiles run on every core; each pixel has its own
// PCG stream, so the image is the same for any thread count.
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "base/error.h"
#include "base/hit_records.h"
#include "base/image.h"
#include "scene/scene.h"
#include "trace/records.h"

namespace shadelab {

class World;

// What finds the hits: Embree, or our BVH (trace/bvh.h: the web build's; on the desktop the
// tests' second). Default: Embree where the build has it, else the BVH.
enum class Intersector { Default, Embree, Bvh };

struct TraceDesc {
  int width = 1280;
  int height = 720;
  int spp = 16;  // samples per pixel (stratified jitter: antialiasing)
  // One ray through each pixel's centre (spp ignored): the one sample a rasterizer without
  // MSAA takes, for comparing the two pixel by pixel (`check`).
  bool centres = false;
  // Only these pixels (x, y from the top left, width, height; width 0: all), the others left
  // 0: each traced as in the whole picture (its own random stream), e.g. around a probed pixel.
  struct {
    int x = 0, y = 0, width = 0, height = 0;
  } region;
  int maxDepth = 6;  // reflection and refraction bounces
  int threads = 0;   // 0: every core (one on the web: no threads there)
  // Which samples: 0 those of every trace; n > 0 another set, drawn from other streams, for a
  // picture refined pass by pass (ProgressiveTrace: pass n at 1 spp is sequence n).
  uint64_t sequence = 0;
  // Sequences `sequence` .. + sequences - 1 in one trace, each as a trace of its own would
  // give it, added to `sum` (RGB doubles a pixel) in that order instead of written
  // (ProgressiveTrace: several passes at once, the same sums); with records, 1 only.
  int sequences = 1;
  double* sum = nullptr;
  // When set (from another thread) the trace stops at the next tile and fails with "cancelled".
  const std::atomic<bool>* cancel = nullptr;
  // Its threads at a lower priority, so that a window drawing beside it stays interactive.
  bool background = false;
  // The sRGB picture too (TraceResult::image); off: the linear values alone (the live reference
  // encodes the mean of its passes itself).
  bool encode = true;
  // Called with the fraction done, from the calling thread, now and then.
  std::function<void(float)> progress;
  // What shades the materials that have shaders of their own on the surface entry point, with
  // those shaders, through the GPU driver (Renderer::recordShader), on the calling thread: the
  // tracer hands it their hits (trace/records.h). Null: such a material is traced as its
  // `traceAs` technique, and a trace of one without fails.
  RecordShader* shader = nullptr;
  // The records' texture lookups at level 0, bilinear, as the C++ equations sample, instead of
  // over each sample's footprint (the test that holds the GLSL brdfs to the C++ ones).
  bool levelZero = false;
};

struct TraceResult {
  ImageF linear;  // RGB, linear, before clamping
  Image8 image;   // RGB8 sRGB, as the rasterizer's post pass writes it
  double seconds = 0.0;
  uint64_t rays = 0;        // every ray cast: camera, bounce and shadow
  uint64_t cameraRays = 0;  // of them, camera rays (the pixels traced * spp)
  uint64_t shadowRays = 0;  // and shadow rays
  RecordStats records;      // the hits TraceDesc::shader shaded
};

// A scene ready to trace (Embree's scene built once) for any number of traces: of other sizes,
// sample sets or spp. The Scene must outlive it.
class Tracer {
 public:
  // Fails on a scene Embree cannot take. `with`: what finds the hits (Embree where the build
  // has it; the BVH on the web).
  static Result<std::unique_ptr<Tracer>> create(const Scene& scene,
                                                Intersector with = Intersector::Default);
  ~Tracer();
  // Fails on bad sizes or spp, a custom material that neither desc.shader shades nor a
  // technique stands for (`traceAs`), a failure of the shader, or when cancelled. `seconds`
  // counts this trace alone.
  Result<TraceResult> trace(const TraceDesc& desc) const;
  // Traces `scene` from now on where its world is this one's — the same meshes where they were,
  // fur's shells alike — keeping the world built (a camera moved, a Param that leaves the
  // geometry alone: its materials, lights and sky may differ); false, changing nothing,
  // otherwise. `scene` must outlive it.
  bool rebind(const Scene& scene);
  // The world it traces (trace/world.h): for a probe of the same scene (probePixel).
  const World& world() const;

 private:
  Tracer() = default;
  struct Run;  // one trace's tiles, threads and records (tracer.cpp)
  static Result<void> serveRun(Run& run, class RecordQueue* queue);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Tracer::create, then trace; `seconds` counts both (Embree's build included). Fails on bad
// sizes, a custom material without a technique to trace it as, or a scene Embree cannot take.
Result<TraceResult> traceScene(const Scene& scene, const TraceDesc& desc);

}  // namespace shadelab
