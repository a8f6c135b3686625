// The floor: for a scene, the cheapest plain GL 3.3 program we could write that draws the same
// picture (FLIP <= 0.01 against `shadelab render` at the same settings) — its own target format,
// passes, filtering and shaders, not the framework's (`shadelab bench --vs-floor`). Where the
// framework's frame is held against it, the ratio is what the pipeline itself costs; against
// bench/raw_reference.cpp (our own pipeline without the framework) it is what the framework's
// C++ costs.
#pragma once

#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/image.h"
#include "scene/scene.h"

namespace shadelab {

// Why the floor cannot draw `scene` (empty when it can): it covers lit surfaces (the diffuse,
// phong, Blinn-Phong and normal-map techniques), environment-mapped ones under a sky, one planar
// mirror drawn by the stencil method, and shell fur, with point lights, without shadows, custom
// shaders, emission or vertex colors; and
// Scene W (examples/scene-w.json), whose floor is written from its page
// (docs/scene-w.md: RGBA8, gamma 2.2 in the shader, back faces culled).
std::string lowerBoundUnsupported(const Scene& scene);

class LowerBound {
 public:
  // Needs a current GL 3.3 context; the scene must outlive the program. msaa: samples (1: off).
  static Result<std::unique_ptr<LowerBound>> create(const Scene& scene, glm::ivec2 size, int msaa);
  ~LowerBound();
  void frame();             // draws one frame of the scene as it is now (no glFinish)
  Image8 readback() const;  // the last frame, RGB8, top row first
  // Its choices, in a line: target, passes, shaders.
  static std::string describe();

 private:
  LowerBound() = default;
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace shadelab
