// The framework's yardstick: the `diffuse` scene drawn with raw OpenGL calls — the same meshes,
// textures and shaders, the same passes (4x MSAA HDR, resolve, sRGB post), no framework.
#pragma once

#include <string>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/image.h"
#include "scene/scene.h"

namespace shadelab {

struct RawFrames {
  double medianMs = 0;  // over the timed frames, each bounded by glFinish
  Image8 image;         // the last frame, RGB8, top row first: the framework's picture
};

// Needs a current GL 3.3 context. `frames` frames (after one to warm up) of a scene built by
// the `diffuse` demo (diffuse materials, one light).
Result<RawFrames> rawDiffuseFrames(const Scene& scene, glm::ivec2 size, int msaa, int frames,
                                   const std::string& shaderDir);

}  // namespace shadelab
