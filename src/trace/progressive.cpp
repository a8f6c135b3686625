// The live reference: a worker thread traces pass after pass of the newest view.
#include "trace/progressive.h"

#include <chrono>

#include "base/color.h"

namespace shadelab {

ProgressiveTrace::ProgressiveTrace(int maxSpp, int threads,
                                   std::unique_ptr<ReferenceShading> shading)
    : maxSpp_(maxSpp),
      threads_(threads),
      shading_(std::move(shading)),
      worker_([this] { run(); }) {}

ProgressiveTrace::~ProgressiveTrace() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    cancel_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

uint64_t ProgressiveTrace::restart(const Scene& scene, glm::ivec2 size, bool now) {
  std::lock_guard lock(mutex_);
  pending_ = Job{.scene = scene,
                 .size = size,
                 .view = ++views_,
                 .requested = std::chrono::steady_clock::now()};
  if (now) cancel_ = true;
  wake_.notify_all();
  return views_;
}

std::shared_ptr<const ReferenceFrame> ProgressiveTrace::newest(uint64_t seenView,
                                                               int seenSpp) const {
  std::shared_ptr<const ReferenceFrame> frame;
  {
    std::lock_guard lock(mutex_);
    frame = shown_;
  }
  if (!frame || (frame->view == seenView && frame->spp == seenSpp)) return nullptr;
  return frame;
}

std::string ProgressiveTrace::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void ProgressiveTrace::run() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_; });
      if (stop_) break;
      job = std::move(*pending_);
      pending_.reset();
      cancel_ = false;
    }
    traceView(job);
  }
  tracer_.reset();
  if (shading_) shading_->release();  // on this thread, where its context is current
}

Result<void> ProgressiveTrace::prepare(Job& job) {
  Scene last = std::move(traced_);  // what the tracer's world still points into, for now
  traced_ = std::move(job.scene);
  if (!tracer_ || !tracer_->rebind(traced_)) {
    tracer_.reset();
    auto tracer = Tracer::create(traced_);
    if (!tracer) return tracer.error();
    tracer_ = std::move(*tracer);
  }
  shader_ = nullptr;
  if (shading_) {
    auto shader = shading_->shaderFor(traced_);
    if (!shader) return shader.error();
    shader_ = *shader;
  }
  return {};
}

// The mean of `spp` passes' sums (1: the pass itself, exactly).
static std::shared_ptr<ReferenceFrame> meanFrame(const std::vector<double>& sum, glm::ivec2 size,
                                                 int spp) {
  auto frame = std::make_shared<ReferenceFrame>();
  frame->spp = spp;
  frame->linear = ImageF::create(size.x, size.y, 3);
  frame->image = Image8::create(size.x, size.y, 3);
  for (size_t i = 0; i < sum.size(); ++i) {
    frame->linear.pixels[i] = float(sum[i] / double(spp));
    frame->image.pixels[i] = linearToSrgb8(frame->linear.pixels[i]);
  }
  return frame;
}

// Pass n is sequence n at 1 spp (pass 0: the picture `trace --spp 1` draws); the passes' linear
// values are summed and the mean shown after each. Ends at maxSpp, or when a newer view waits
// (at once when it was asked for `now`, else after the pass under way).
void ProgressiveTrace::traceView(Job& job) {
  auto prepared = prepare(job);
  {
    std::lock_guard lock(mutex_);
    error_ = prepared ? "" : prepared.error().message;
  }
  if (!prepared) {
    tracer_.reset();
    return;
  }
  const int w = job.size.x, h = job.size.y;
  std::vector<double> sum(size_t(w) * size_t(h) * 3, 0.0);
  uint64_t rays = 0;
  double seconds = 0.0, first = 0.0;
  auto lastShown = std::chrono::steady_clock::now();
  for (int spp = 0; spp < maxSpp_;) {
    // A pass a trace while there are few; then four at once, each the same as alone (their
    // samples coherent: faster), summed in the same order. Records go one pass a trace.
    int passes = spp < 8 || shader_ ? 1 : std::min(4, maxSpp_ - spp);
    auto traced = tracer_->trace({.width = w,
                                  .height = h,
                                  .spp = 1,
                                  .threads = threads_,
                                  .sequence = uint64_t(spp),
                                  .sequences = passes,
                                  .sum = passes > 1 ? sum.data() : nullptr,
                                  .cancel = &cancel_,
                                  .background = true,
                                  .encode = false,
                                  .shader = shader_});
    if (!traced) {
      std::lock_guard lock(mutex_);
      if (!cancel_) error_ = traced.error().message;
      return;
    }
    rays += traced->rays;
    seconds += traced->seconds;
    if (passes == 1)
      for (size_t i = 0; i < sum.size(); ++i) sum[i] += double(traced->linear.pixels[i]);
    spp += passes;
    auto now = std::chrono::steady_clock::now();
    if (spp == 1) first = std::chrono::duration<double>(now - job.requested).count();
    // Every pass while there are few; then about four pictures a second.
    bool show = spp <= 8 || spp == maxSpp_ || now - lastShown > std::chrono::milliseconds(250);
    std::lock_guard lock(mutex_);
    if (show || pending_) {
      auto frame = meanFrame(sum, job.size, spp);
      frame->view = job.view;
      frame->raysPerSecond = seconds > 0.0 ? double(rays) / seconds : 0.0;
      frame->firstSeconds = first;
      shown_ = std::move(frame);
      lastShown = now;
    }
    if (pending_ || stop_) return;
  }
}

}  // namespace shadelab
