// A built scene's frames drawn headless, as `render` draws them: what `grade`, `compare` and
// `probe` judge a picture by.
#pragma once

#include <functional>

#include <ctime>
#include <string>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/image.h"
#include "builtin/scene_spec.h"
#include "scene/scene.h"

namespace shadelab {

// One headless frame of a built scene.
Result<Image8> rasterize(const Scene& scene, glm::ivec2 size, const std::string& shaderDir);
// Frame f of a sequence that starts at `time` (`render --frames`, `grade --frames`): the scene
// posed at time + f / fps (frame 0 is the scene as built), and the frame's inputs (iFrame,
// iTimeDelta, iDate from `started`).
void advanceFrame(const SceneSpec& spec, const Params& params, Scene& scene, float time, int f,
                  float fps, std::time_t started);
// A sequence of headless frames of a built scene (`render --frames`, `grade --frames`).
struct FramesDesc {
  const SceneSpec* spec = nullptr;  // what poses the scene frame by frame
  const Params* params = nullptr;   // ... with these Params
  Scene scene;                      // as built
  float time = 0.0f;                // frame 0's
  int frames = 1;
  float fps = 60.0f;
  glm::ivec2 size{320, 180};
  std::string shaderDir;
  // Called with every frame as it is drawn (grade --frames' clip); empty: only the last is read.
  std::function<Result<void>(const Image8&)> eachFrame;
};
// The frames drawn in order, as `render --frames` draws them (the screen passes' feedback
// accumulating): the last one.
Result<Image8> rasterizeFrames(FramesDesc desc);
}  // namespace shadelab
