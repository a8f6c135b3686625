// One submission of `shadelab grade` (docs/explain.md, "Grading"): a folder holding a scene file,
// or a shader in the reference's technique; drawn as the reference was, compared with it (FLIP,
// PSNR, SSIM), its shader checked (explain/check.h), traced where asked. The grade's process
// (app/grade_worker.cpp) confines its reads and writes the row.
#pragma once

#include <functional>
#include <string>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/image.h"

namespace shadelab {

struct GradeDesc {
  std::string reference;  // a built-in scene or a scene file
  std::string as;         // the technique a submission's shader replaces
  glm::ivec2 size{320, 180};
  float time = 0.0f;
  int frames = 1;  // frames drawn in order, the last one graded
  float fps = 60.0f;
  float flipMax = 0.05f;  // a submission passes at most this mean FLIP from the reference
  bool trace = false;     // the scene also traced: FLIP against the tracer
  std::string shaderDir;
  // Where `check` writes each judged property's two pictures (NAME.shader.png,
  // NAME.reference.png) for the feedback page; empty: nowhere.
  std::string imagesDir;
  // With frames > 1: called with each frame drawn (the worker's clip for the feedback page).
  std::function<Result<void>(const Image8&)> eachFrame;
};

struct GradedSubmission {
  // submission, kind, flip, psnr, ssim, properties, failed, passed; and "probe": the tracer's
  // terms at the pixel where FLIP is largest ({"pixel", "lines"}), or "probe_error"
  nlohmann::ordered_json row;
  Image8 render, heat;
};

// The submission in `folder` graded against `reference` (the reference's picture, drawn as
// desc says); an error where it cannot be (what it holds, a shader outside its folder, an endless
// loop, a build or a draw that failed).
Result<GradedSubmission> gradeSubmission(const GradeDesc& desc, const std::string& folder,
                                         const Image8& reference);

}  // namespace shadelab
