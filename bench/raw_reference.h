// The framework's yardstick: a scene drawn with raw OpenGL calls — the same meshes, textures and
// shaders, the same passes (an sRGB8 target encoded on write, MSAA resolved), no framework. It
// covers the scenes whose materials are lit surfaces (diffuse, phong, normalmap shaders) without
// sky, mirror or fur: `diffuse`, `scenegraph`, `phong` and `normalmap`.
#pragma once

#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/image.h"
#include "scene/scene.h"

namespace shadelab {

struct RawFrames {
  double medianMs = 0;     // over the timed frames, each bounded by glFinish
  double medianCpuMs = 0;  // this thread's CPU time per frame: GL calls and the driver's part
  Image8 image;            // the last frame, RGB8, top row first: the framework's picture
};

// Why the raw reference cannot draw `scene` (empty when it can).
std::string rawUnsupported(const Scene& scene);

// A scene's GL objects, made as a hand-written program makes them. Needs a current GL 3.3
// context; the scene must outlive it.
class RawReference {
 public:
  static Result<std::unique_ptr<RawReference>> create(const Scene& scene, glm::ivec2 size,
                                                      int msaa,  // 0: resolveMsaa
                                                      const std::string& shaderDir);
  ~RawReference();
  void frame();             // draws one frame of the scene as it is now (no glFinish)
  Image8 readback() const;  // the last frame, RGB8, top row first

 private:
  RawReference() = default;
  struct State;
  std::unique_ptr<State> state_;
};

// Needs a current GL 3.3 context. `frames` frames (after one to warm up) of the scene as it is.
Result<RawFrames> rawFrames(const Scene& scene, glm::ivec2 size, int msaa, int frames,
                            const std::string& shaderDir);

}  // namespace shadelab
