// The live reference a band of rows at a time (trace/stepped.h).
#include "trace/stepped.h"

#include <algorithm>
#include <chrono>

#include "base/color.h"

namespace shadelab {

void SteppedTrace::setShading(std::unique_ptr<ReferenceShading> shading) {
  tracer_.reset();
  shader_ = nullptr;
  shading_ = std::move(shading);
}

Result<void> SteppedTrace::restart(const Scene& scene, glm::ivec2 size) {
  std::unique_ptr<Scene> last = std::move(scene_);  // the tracer's world points into it, for now
  scene_ = std::make_unique<Scene>(scene);
  size_ = size;
  sum_.assign(size_t(size.x) * size_t(size.y) * 3, 0.0);
  pass_.assign(sum_.size(), 0.0f);
  row_ = spp_ = 0;
  image_ = Image8();
  rays_ = 0;
  seconds_ = 0.0;
  shader_ = nullptr;
  if (!tracer_ || !tracer_->rebind(*scene_)) {
    tracer_.reset();
    auto tracer = Tracer::create(*scene_);
    if (!tracer) return tracer.error();
    tracer_ = std::move(*tracer);
  }
  if (shading_) {
    auto shader = shading_->shaderFor(*scene_);
    if (!shader) {
      tracer_.reset();
      return shader.error();
    }
    shader_ = *shader;
  }
  return {};
}

Result<bool> SteppedTrace::step(double seconds, int maxSpp) {
  if (!tracer_) return makeError("no scene to trace");
  auto start = std::chrono::steady_clock::now();
  const int w = size_.x, h = size_.y;
  bool completed = false;
  while (spp_ < maxSpp) {
    TraceDesc desc{.width = w,
                   .height = h,
                   .spp = 1,
                   .sequence = uint64_t(spp_),
                   .encode = false,
                   .shader = shader_};
    desc.region = {.x = 0, .y = row_, .width = w, .height = std::min(kBand, h - row_)};
    auto traced = tracer_->trace(desc);
    if (!traced) return traced.error();
    rays_ += traced->rays;
    seconds_ += traced->seconds;
    size_t from = size_t(row_) * size_t(w) * 3,
           to = size_t(row_ + desc.region.height) * size_t(w) * 3;
    std::copy(traced->linear.pixels.begin() + ptrdiff_t(from),
              traced->linear.pixels.begin() + ptrdiff_t(to), pass_.begin() + ptrdiff_t(from));
    row_ += desc.region.height;
    if (row_ == h) {  // the pass is done: into the mean
      for (size_t i = 0; i < sum_.size(); ++i) sum_[i] += double(pass_[i]);
      ++spp_;
      row_ = 0;
      image_ = Image8::create(w, h, 3);
      for (size_t i = 0; i < sum_.size(); ++i)
        image_.pixels[i] = linearToSrgb8(float(sum_[i] / double(spp_)));
      completed = true;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= seconds)
      break;
  }
  return completed;
}

}  // namespace shadelab
