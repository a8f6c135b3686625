// The hits the tracer hands to a material's own shader (base/hit_records.h): as its tiles find
// them, each with the pixel it goes to and its weight there, then shaded in batches of one
// material and added to the picture.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "base/error.h"
#include "base/hit_records.h"
#include "base/image.h"

namespace shadelab {

struct RecordStats {
  uint64_t records = 0;    // hits shaded
  uint64_t discarded = 0;  // of them, those whose shader discarded the fragment
  uint64_t batches = 0;    // draws
  double seconds = 0.0;    // in the shader's calls (upload, draw, read-back)
};

class RecordSink {
 public:
  // `takes[i]`: whether material i's hits are recorded; `lights`: the lights that are on.
  RecordSink(const std::vector<char>* takes, int lights) : takes_(takes), lights_(lights) {}
  bool takes(int material) const {
    return material >= 0 && size_t(material) < takes_->size() && (*takes_)[size_t(material)];
  }
  int lights() const { return lights_; }
  int texels() const { return SHADELAB_RECORD_TEXELS(lights_); }
  // A new record's texels() texels, to fill (SHADELAB_RECORD_*: not cleared); its color times
  // `weight` goes to `pixel` (y * width + x).
  glm::vec4* add(int material, uint32_t pixel, glm::vec3 weight) {
    const size_t k = size_t(texels());
    if (used_ + k > capacity_) grow(used_ + k);
    records_.push_back({material, pixel, weight});
    glm::vec4* r = texels_.get() + used_;
    used_ += k;
    return r;
  }
  size_t size() const { return records_.size(); }
  // Empty, for another trace's records (its memory kept: a tracer's sinks serve trace after
  // trace without touching new pages).
  void reuse(const std::vector<char>* takes, int lights);
  void clear();  // keeps the memory, for the next tile
  // Every record of `sinks` shaded by `shader`, a batch at a time of one material (materials in
  // order, each one's records in order: a pixel's sum, its records all in one sink, does not
  // depend on how the sinks were batched), its color times its weight added to its pixel of
  // `out` (RGB).
  static Result<void> shade(const std::vector<RecordSink>& sinks, const Scene& scene,
                            RecordShader& shader, ImageF& out, RecordStats& stats);

 private:
  struct Batcher;
  struct Record {
    int material;
    uint32_t pixel;
    glm::vec3 weight;
  };
  void grow(size_t texels);
  const std::vector<char>* takes_;
  int lights_;
  std::vector<Record> records_;
  std::unique_ptr<glm::vec4[]> texels_;  // texels() a record, in order: used_ of capacity_
  size_t used_ = 0, capacity_ = 0;
};

}  // namespace shadelab
