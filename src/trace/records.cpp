// The tracer's records: kept as found, shaded a batch of one material at a time.
#include "trace/records.h"

#include <chrono>

namespace shadelab {

glm::vec4* RecordSink::add(int material, uint32_t pixel, glm::vec3 weight) {
  materials_.push_back(material);
  pixels_.push_back(pixel);
  weights_.push_back(weight);
  texels_.resize(texels_.size() + size_t(texels()));
  return texels_.data() + texels_.size() - size_t(texels());
}

void RecordSink::clear() {
  materials_.clear();
  pixels_.clear();
  weights_.clear();
  texels_.clear();
}

// One material's records gathered into batches (layer by layer), each shaded when full.
struct RecordSink::Batcher {
  const Scene& scene;
  RecordShader& shader;
  ImageF& out;
  RecordStats& stats;
  RecordBatch batch;
  std::vector<glm::vec4> colors;
  std::vector<std::pair<const RecordSink*, size_t>> members;  // the batch's records

  void add(const RecordSink& sink, size_t i) {
    const size_t k = size_t(sink.texels()), j = members.size();
    const glm::vec4* from = &sink.texels_[i * k];
    for (size_t t = 0; t < k; ++t) batch.texels[t * kRecordCapacity + j] = from[t];
    members.emplace_back(&sink, i);
  }
  Result<void> flush() {
    batch.count = members.size();
    if (batch.count == 0) return {};
    if (auto r = shader.shade(scene, batch, colors); !r) return r;
    for (size_t j = 0; j < members.size(); ++j) {
      const auto& [sink, i] = members[j];
      glm::vec4 c = colors[j];
      stats.discarded += c.w == 0.0f;
      float* p = out.pixels.data() + size_t(sink->pixels_[i]) * 3;
      glm::vec3 w = sink->weights_[i];
      for (int ch = 0; ch < 3; ++ch) p[ch] += c[ch] * w[ch];
    }
    stats.records += members.size();
    ++stats.batches;
    members.clear();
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
  b.batch.texels.resize(size_t(sinks[0].texels()) * kRecordCapacity);
  for (int last = -1;;) {  // each material in turn, from the lowest index
    int material = -1;
    for (const RecordSink& sink : sinks)
      for (int m : sink.materials_)
        if (m > last && (material < 0 || m < material)) material = m;
    if (material < 0) break;
    b.batch.material = last = material;
    for (const RecordSink& sink : sinks)
      for (size_t i = 0; i < sink.pixels_.size(); ++i) {
        if (sink.materials_[i] != material) continue;
        b.add(sink, i);
        if (b.members.size() == kRecordCapacity)
          if (auto r = b.flush(); !r) return r;
      }
    if (auto r = b.flush(); !r) return r;
  }
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {};
}

}  // namespace shadelab
