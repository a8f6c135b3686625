// The tracer's records pass (pass_records.cpp): a surface entry-point material's own shader run
// on the reference tracer's hits instead of on rasterized fragments. Each hit's record (position,
// normals, view, uv and its footprint, tangent frame, vertex color, and every light as the
// tracer's shadow rays found it: base/hit_records.h) is a texel of a float texture array; one
// draw over a target as large as the batch runs the material's file through common/entry.glsl
// (SHADELAB_TRACE_RECORDS) — its brdf and its hooks — a fragment a record, and the colors are read
// back.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "base/hit_records.h"
#include "gpu/buffer.h"
#include "gpu/framebuffer.h"
#include "gpu/program.h"
#include "raster/scene_gpu.h"

namespace shadelab {

// Whether the material's fragment shader is on the surface entry point (it includes
// common/entry.glsl): the tracer can run it. Reads the files; no GL.
bool onSurfaceEntry(const std::string& shaderDir, const Material& material);

// What a shader reads that only the rasterizer has — gl_FragCoord, derivatives, gl_FrontFacing,
// a mirror's reflection texture — in its own files (not the lab's common/), one line each:
// "toon.frag:23: shade() reads gl_FragCoord, which ...". `text`: the assembled source.
std::vector<std::string> rasterOnlyReads(const ShaderSource& source);

class RecordPass {
 public:
  static inline const char* kVertexShader = "records.vert";
  // The programs of the scene's materials it shades: the custom ones on the surface entry point,
  // and with `builtins` the built-in brdfs there too (phong, blinn-phong, normalmap: for the
  // test that holds them to the C++ equations). Needs the scene uploaded to `gpu`.
  static Result<RecordPass> create(SceneGpu& gpu, const Scene& scene, const std::string& shaderDir,
                                   bool builtins);
  bool shades(int material) const { return programs_.count(material) != 0; }
  // The batch's colors (base/hit_records.h), in the scene's frame: its lights, ambient, camera.
  // `probeLight` >= 0: that light's brdf alone (the probe variant, made on first use).
  Result<void> shade(SceneGpu& gpu, const Scene& scene, const RecordBatch& batch,
                     std::vector<glm::vec4>& out, int probeLight = -1);
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  Result<void> ensureRecords(int layers);
  void uploadRecords(const RecordBatch& batch);

  Result<Program*> program(SceneGpu& gpu, const Scene& scene, int material, bool probe);

  std::map<int, Program> programs_;       // by material
  std::map<int, Program> probePrograms_;  // by material, made on first use
  TextureName records_;
  int layers_ = 0;
  Framebuffer target_;
  VertexArray vao_;
  std::vector<std::string> notes_;
};

}  // namespace shadelab
