// Params a shader file brings itself: an annotation on a uniform's line,
//   uniform float bands;  // param 4 [1, 8] number of bands
//   uniform int steps;    // param 3 [1, 16] steps of the ramp
//   uniform bool rim;     // param true light the silhouette
//   uniform vec3 tint;    // color 1,0.8,0.6 the light's tint (0..1)
//   uniform vec3 axis;    // param 0,1,0 [-1, 1] the ramp's direction
// makes a Param of the uniform's name, type, default, range and description.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "base/params.h"

namespace shadelab {

struct ShaderParam {
  Param param;          // name = the uniform's, or a .brdf parameter's (kBrdfUniformPrefix off)
  std::string glsl;     // the uniform's GLSL type: float, int, bool, vec3
  std::string uniform;  // the uniform's name in the program
};

// Every annotated uniform of `text` (one shader file, includes not expanded). A malformed
// annotation is an error naming file:line; uniforms without one are left alone.
Result<std::vector<ShaderParam>> annotatedUniforms(std::string_view text, const std::string& file);

// Adds `p` to `params` (it must not be there yet).
void declareParam(Params& params, const Param& p);

}  // namespace shadelab
