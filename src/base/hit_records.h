// The tracer's hit records as they cross to the GPU driver: a batch of one material's hits
// (shaders/common/abi.h: SHADELAB_RECORD_*), and what runs the material's own shader on them.
// The tracer (trace/records.h) fills batches; the rasterizer (raster/pass_records.h) shades them.
#pragma once

#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "base/error.h"
#include "base/shader_abi.h"

namespace shadelab {

inline constexpr size_t kRecordCapacity = size_t(SHADELAB_RECORD_WIDTH) * SHADELAB_RECORD_ROWS;

struct RecordBatch {
  int material = -1;  // in Scene::materials
  int lights = 0;     // the lights that are on: SHADELAB_RECORD_TEXELS(lights) texels a record
  size_t count = 0;   // records, at most kRecordCapacity: the pieces' records together
  // The records where the tracer wrote them, in runs: piece p holds pieces[p].records records,
  // texel k of its record r at texels[r * texelsPerRecord() + k]. Batch record i is the i-th
  // record of the pieces taken in order.
  struct Piece {
    const glm::vec4* texels;
    size_t records;
  };
  std::vector<Piece> pieces;
  int texelsPerRecord() const { return SHADELAB_RECORD_TEXELS(lights); }
};

struct Scene;  // scene/scene.h

// What shades a scene's surface entry-point materials for the tracer, with each material's own
// shader (its brdf and hooks), through the GPU driver. Made for one scene, and good for any
// copy of it whose materials keep their shaders and textures (a moved camera, other Params);
// called from the thread whose GL context it was made in.
class RecordShader {
 public:
  virtual ~RecordShader() = default;
  // Whether it shades material i of its scene (one on the surface entry point).
  virtual bool shades(int material) const = 0;
  // The color each record's fragment wrote, in out[0, batch.count): rgb, and a = 1, or 0 where
  // the shader discarded it; `scene`: the traced one (its lights, camera, materials' values).
  virtual Result<void> shade(const Scene& scene, const RecordBatch& batch,
                             std::vector<glm::vec4>& out) = 0;
  // The same with `light` >= 0: that light's brdf(s, l) alone, before 1/d2, cone and
  // visibility (`probe`'s terms).
  virtual Result<void> shadeLight(const Scene& scene, const RecordBatch& batch, int light,
                                  std::vector<glm::vec4>& out) = 0;
  // What differs from the rasterizer's picture, once each ("toon.frag:23: shade() reads
  // gl_FragCoord, ..."), for the caller to report.
  virtual std::vector<std::string> notes() const = 0;

  // The colors a batch gets back, kept with the shader (used on its one thread) from batch to
  // batch and trace to trace: their memory, not their contents.
  std::vector<glm::vec4> colors;
};

}  // namespace shadelab
