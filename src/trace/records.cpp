// The tracer's records: kept as found, shaded a batch of one material at a time.
#include "trace/records.h"

#include <algorithm>
#include <chrono>

namespace shadelab {

void RecordSink::grow(size_t texels) {
  size_t capacity = std::max({texels, 2 * capacity_, size_t(4096)});
  std::unique_ptr<glm::vec4[]> more(new glm::vec4[capacity]);  // not cleared: add() fills it
  std::copy_n(texels_.get(), used_, more.get());
  texels_ = std::move(more);
  capacity_ = capacity;
}

void RecordSink::reuse(const std::vector<char>* takes, int lights) {
  takes_ = takes;
  lights_ = lights;
  clear();
}

void RecordSink::clear() {
  records_.clear();
  used_ = 0;
}

// One material's records gathered into a batch, run by run where the tracer wrote them, each
// batch shaded when full.
struct RecordSink::Batcher {
  const Scene& scene;
  RecordShader& shader;
  ImageF& out;
  RecordStats& stats;
  RecordBatch batch;
  struct Run {
    const RecordSink* sink;
    size_t first, count;
  };
  std::vector<Run> runs;  // the batch's records

  Result<void> flush() {
    if (batch.count == 0) return {};
    std::vector<glm::vec4>& colors = shader.colors;
    if (auto r = shader.shade(scene, batch, colors); !r) return r;
    const glm::vec4* c = colors.data();
    for (const Run& run : runs)
      for (size_t i = run.first; i < run.first + run.count; ++i, ++c) {
        stats.discarded += c->w == 0.0f;
        const Record& record = run.sink->records_[i];
        float* p = out.pixels.data() + size_t(record.pixel) * 3;
        for (int ch = 0; ch < 3; ++ch) p[ch] += (*c)[ch] * record.weight[ch];
      }
    stats.records += batch.count;
    ++stats.batches;
    runs.clear();
    batch.pieces.clear();
    batch.count = 0;
    return {};
  }
  // Every record of `sink` of `material`, in order, a run of them a piece.
  Result<void> addAll(const RecordSink& sink, int material) {
    const size_t n = sink.records_.size(), k = size_t(sink.texels());
    for (size_t i = 0; i < n;) {
      if (sink.records_[i].material != material) {
        ++i;
        continue;
      }
      size_t end = i + 1, room = kRecordCapacity - batch.count;
      while (end < n && end - i < room && sink.records_[end].material == material) ++end;
      runs.push_back({&sink, i, end - i});
      batch.pieces.push_back({sink.texels_.get() + i * k, end - i});
      batch.count += end - i;
      i = end;
      if (batch.count == kRecordCapacity)
        if (auto r = flush(); !r) return r;
    }
    return {};
  }
};

Result<void> RecordSink::shade(const std::vector<RecordSink>& sinks, const Scene& scene,
                               RecordShader& shader, ImageF& out, RecordStats& stats) {
  if (sinks.empty()) return {};
  auto start = std::chrono::steady_clock::now();
  Batcher b{.scene = scene,
            .shader = shader,
            .out = out,
            .stats = stats,
            .batch = {.lights = sinks[0].lights_}};
  for (int last = -1;;) {  // each material in turn, from the lowest index
    int material = -1;
    for (const RecordSink& sink : sinks)
      for (const Record& r : sink.records_)
        if (r.material > last && (material < 0 || r.material < material)) material = r.material;
    if (material < 0) break;
    b.batch.material = last = material;
    for (const RecordSink& sink : sinks)
      if (auto r = b.addAll(sink, material); !r) return r;
    if (auto r = b.flush(); !r) return r;
  }
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {};
}

}  // namespace shadelab
