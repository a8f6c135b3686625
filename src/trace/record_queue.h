// The records' way from the tracer's worker threads to the thread whose GL context shades them
// (trace/records.h): each tile's records queued as the tile ends, the queue served in batches as
// large as have come, the workers held back while too many wait.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>

#include "trace/records.h"

namespace shadelab {

class RecordQueue {
 public:
  // `inlined`: the workers are the serving thread itself (one thread, or the web's), which
  // shades as the records come.
  // `takes`, `lights`: the sinks' (RecordSink's); `pool`: sinks an earlier trace left, whose
  // memory it serves the workers with first (their pages touched already).
  RecordQueue(const Scene& scene, RecordShader& shader, ImageF& out, bool inlined,
              const std::vector<char>* takes, int lights, std::vector<RecordSink> pool = {});
  // A worker's sink for its first tile, and its last one given back when it is done.
  RecordSink sink();
  void giveBack(RecordSink sink);
  // Every sink, empty, once the trace is over: the next trace's pool.
  std::vector<RecordSink> release();
  // A tile's records, from a worker (taken; `sink` is left empty, with the memory of a sink
  // shaded before). Waits while more than a few batches' worth wait, unless failed() or
  // `cancelled`.
  void push(RecordSink& sink, const std::function<bool()>& cancelled);
  // On the shader's thread, until `finished()` (the workers are done) and nothing is left: shades
  // what has come; calls `tick` about every 100 ms.
  Result<void> serve(const std::function<bool()>& finished, const std::function<void()>& tick);
  // Wakes serve() to look at `finished` again.
  void wake();
  // Whether shading failed (the trace then stops; serve() returns the error).
  bool failed() const { return failed_.load(std::memory_order_relaxed); }
  const RecordStats& stats() const { return stats_; }

 private:
  Result<void> shade(std::vector<RecordSink>& sinks);  // and clears them

  const Scene& scene_;
  RecordShader& shader_;
  ImageF& out_;
  const bool inlined_;
  const std::vector<char>* takes_;
  const int lights_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<RecordSink> queued_;
  size_t queuedRecords_ = 0;
  std::vector<RecordSink> spare_;  // shaded, cleared: their memory for the next tiles
  std::atomic<bool> failed_{false};
  std::string error_;
  RecordStats stats_;
};

}  // namespace shadelab
