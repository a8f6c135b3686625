// The records' queue between the tracer's workers and the shading thread.
#include "trace/record_queue.h"

#include <chrono>

namespace shadelab {

namespace {
// Records that may wait before a worker is held back: a few batches.
constexpr size_t kMostQueued = 2 * kRecordCapacity;
}  // namespace

RecordQueue::RecordQueue(const Scene& scene, RecordShader& shader, ImageF& out, bool inlined,
                         const std::vector<char>* takes, int lights, std::vector<RecordSink> pool)
    : scene_(scene),
      shader_(shader),
      out_(out),
      inlined_(inlined),
      takes_(takes),
      lights_(lights),
      spare_(std::move(pool)) {
  for (RecordSink& s : spare_) s.reuse(takes, lights);
}

RecordSink RecordQueue::sink() {
  std::unique_lock lock(mutex_, std::defer_lock);
  if (!inlined_) lock.lock();
  if (spare_.empty()) return RecordSink(takes_, lights_);
  RecordSink s = std::move(spare_.back());
  spare_.pop_back();
  return s;
}

void RecordQueue::giveBack(RecordSink sink) {
  std::unique_lock lock(mutex_, std::defer_lock);
  if (!inlined_) lock.lock();
  sink.clear();
  spare_.push_back(std::move(sink));
}

std::vector<RecordSink> RecordQueue::release() {
  std::lock_guard lock(mutex_);
  for (RecordSink& s : queued_) {
    s.clear();
    spare_.push_back(std::move(s));
  }
  queued_.clear();
  return std::move(spare_);
}

Result<void> RecordQueue::shade(std::vector<RecordSink>& sinks) {
  auto r = RecordSink::shade(sinks, scene_, shader_, out_, stats_);
  for (RecordSink& s : sinks) s.clear();
  if (!r) {
    error_ = r.error().message;
    failed_ = true;
  }
  return r;
}

void RecordQueue::push(RecordSink& sink, const std::function<bool()>& cancelled) {
  std::unique_lock lock(mutex_, std::defer_lock);
  if (!inlined_) {
    lock.lock();
    changed_.wait(lock, [&] { return queuedRecords_ < kMostQueued || failed() || cancelled(); });
  }
  queuedRecords_ += sink.size();
  queued_.push_back(std::move(sink));
  if (!spare_.empty()) {
    sink = std::move(spare_.back());
    spare_.pop_back();
  } else {
    sink = RecordSink(takes_, lights_);
  }
  if (inlined_) {
    if (queuedRecords_ >= kRecordCapacity && !failed()) {
      (void)shade(queued_);
      for (RecordSink& s : queued_) spare_.push_back(std::move(s));
      queued_.clear();
      queuedRecords_ = 0;
    }
    return;
  }
  changed_.notify_all();
}

void RecordQueue::wake() {
  std::lock_guard lock(mutex_);
  changed_.notify_all();
}

Result<void> RecordQueue::serve(const std::function<bool()>& finished,
                                const std::function<void()>& tick) {
  std::vector<RecordSink> taken;
  for (;;) {
    bool done;
    {
      std::unique_lock lock(mutex_);
      changed_.wait_for(lock, std::chrono::milliseconds(100),
                        [&] { return queuedRecords_ > 0 || finished(); });
      done = finished() && queuedRecords_ == 0;
      for (RecordSink& s : taken) spare_.push_back(std::move(s));  // shaded the last time
      taken.clear();
      std::swap(taken, queued_);
      queuedRecords_ = 0;
      changed_.notify_all();  // room for the workers again
    }
    if (tick) tick();
    if (!failed() && !taken.empty()) (void)shade(taken);
    if (done || failed()) break;
  }
  {
    std::lock_guard lock(mutex_);
    for (RecordSink& s : taken) spare_.push_back(std::move(s));  // the pool's again (release)
  }
  if (failed()) return makeError("{}", error_);
  return {};
}

}  // namespace shadelab
