// What one pixel of the scene on screen sees (LiveScene::probe), for the viewer's P and the
// page's Shift+click: the report `probe` prints, from the pictures on screen.
#include "compare/metrics.h"
#include "explain/probe_shaded.h"
#include "explain/watch.h"
#include "live/live_scene.h"
#include "trace/tracer.h"

namespace shadelab {

struct LiveScene::ProbeWorld {
  Scene scene;  // what `tracer` traces: a copy of scene_ when it was probed
  std::unique_ptr<Tracer> tracer;
  // The records pass of the renderer's scene (custom materials' own shaders), made for the
  // scene's `version`: kept across camera moves and clicks.
  std::unique_ptr<RecordShader> own;
  uint64_t version = 0;
};

void LiveScene::dropProbeShader() {
  if (probeWorld_) probeWorld_->own.reset();
}

RecordShader* LiveScene::probeShader() {
  if (!probeWorld_) probeWorld_ = std::make_shared<ProbeWorld>();
  ProbeWorld& p = *probeWorld_;
  if (!p.own || p.version != version_) {
    p.own.reset();
    if (auto shader = renderer_->recordShader(scene_)) p.own = std::move(*shader);
    p.version = version_;
  }
  return p.own.get();
}

Result<const LiveScene::ProbeWorld*> LiveScene::probeWorld() {
  if (!probeWorld_) probeWorld_ = std::make_shared<ProbeWorld>();
  ProbeWorld& p = *probeWorld_;
  Scene last = std::move(p.scene);  // the tracer's world points into it, for now
  p.scene = scene_;
  if (!p.tracer || !p.tracer->rebind(p.scene)) {
    p.tracer.reset();
    auto tracer = Tracer::create(p.scene);
    if (!tracer) return tracer.error();
    p.tracer = std::move(*tracer);
  }
  return &p;
}

Result<ProbeReport> LiveScene::probe(const LiveProbeDesc& d) {
  const int w = renderer_->width(), h = renderer_->height(), x = d.pixel.x, y = d.pixel.y;
  if (x < 0 || y < 0 || x >= w || y >= h)
    return makeError("pixel {},{}: outside the {}x{} picture", x, y, w, h);
  // One world (one BVH build, kept for the next probe) for the terms and the trace where the
  // scene is traced now.
  auto world = d.spp > 0 && scene_.passes.empty()
                   ? probeWorld()
                   : Result<const ProbeWorld*>(makeError(
                         "the scene's screen passes run over a trace in the desktop's probe only"));
  auto terms = d.spp > 0 && world ? probePixel(scene_, (*world)->tracer->world(), w, h, x, y)
                                  : probePixel(scene_, w, h, x, y);
  if (!terms) return terms.error();
  // A custom material its own shader shades: its brdf per light, and the tracer's value, from
  // the shader itself, run by this renderer (the window's GL, the page's WebGL2).
  RecordShader* own = probeShader();
  if (own)
    if (auto r = probeOwnShader(scene_, *own, {w, h}, d.pixel, *terms); !r) return r.error();
  if (d.redraw) render();
  Image8 raster = renderer_->readback();  // as `render` writes it
  ProbeInputs in{.pixel = d.pixel, .size = {w, h}, .raster = &raster, .traced = d.reference};
  Result<TraceResult> traced = makeError("no reference of this view yet");
  if (!d.reference && d.spp > 0) {
    // The tracer over the pixels FLIP at (x, y) reads (flipAt's window), each as in a whole
    // trace.
    const FlipWindow win = flipWindow(x, y, w, h);
    TraceDesc desc{.width = w, .height = h, .spp = d.spp, .shader = own};
    desc.region = {.x = win.x, .y = win.y, .width = win.width, .height = win.height};
    traced = world ? (*world)->tracer->trace(desc) : Result<TraceResult>(world.error());
    if (traced) in.traced = &traced->image, in.tracedLinear = &traced->linear;
  }
  if (!in.traced) in.tracerError = traced.error().message;
  Result<WatchMap> drawn = makeError("no watch");
  std::string watchError;
  if (d.watch && !d.watched) {  // drawn by the driver from an instrumented copy of the programs
    drawn = renderWatch(scene_, {w, h}, shaderDir_, *d.watch);
    if (!drawn) watchError = drawn.error().message;
  }
  in.watch = d.watch;
  in.watched = d.watched ? d.watched : drawn ? &*drawn : nullptr;
  auto report = assembleProbe(std::move(*terms), in);
  if (report) report->watchError = std::move(watchError);
  return report;
}

}  // namespace shadelab
