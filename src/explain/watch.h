// `--watch FILE:LINE:EXPR` and `--nan-map` (docs/explain.md): a GLSL expression's value at every
// pixel, computed by the driver from an instrumented copy of the program, and the pixels whose
// color (or watched value) is NaN, infinite or negative.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "base/error.h"
#include "base/image.h"
#include "explain/instrument.h"
#include "scene/scene.h"

namespace shadelab {

struct WatchMap {
  int width = 0, height = 0;
  std::vector<glm::vec3> values;  // per pixel, top row first: x, y, z (a vec4's w is not read)
  std::vector<int> components;    // per pixel: the value's; 0 where the line did not run
  int arity = 0;                  // the expression's components (1 to 4); 0: it never ran
  int reached = 0, nans = 0, infinities = 0, finite = 0;
  glm::vec3 min{0.0f}, max{0.0f};  // over the finite values of the pixels reached
  glm::vec3 at(int x, int y) const { return values[size_t(y) * size_t(width) + size_t(x)]; }
};

// Needs a current GL context. Fails where the expression does not compile at that line
// (the driver's message), or the scene's programs do not include the file.
Result<WatchMap> renderWatch(const Scene& scene, glm::ivec2 size, const std::string& shaderDir,
                             const ShaderWatch& watch);
// The map in false color: a scalar on a dark-blue-to-yellow ramp over [min, max], a vector's
// components each over its own range as red, green, blue; NaN magenta, infinities orange, where
// the line did not run a gray checker.
Image8 watchImage(const WatchMap& map);
// "diffuse.frag:24: dist (float): 2.6523 .. 14.2011 over 3502 pixels; NaN 0, Inf 0"
std::string watchSummary(const ShaderWatch& watch, const WatchMap& map);

struct NanMap {
  Image8 image;  // the picture dimmed to gray, NaN magenta, infinities orange, negative cyan
  int nans = 0, infinities = 0, negatives = 0;
};
// The scene's linear color before clamping (a linear target, one sample).
Result<NanMap> renderNanMap(const Scene& scene, glm::ivec2 size, const std::string& shaderDir);
// The pixels where the watched value is NaN, infinite or negative marked (and counted) too.
void markWatched(NanMap& map, const WatchMap& watched);

}  // namespace shadelab
