#version 330 core
// shadow.debug=mask (src/raster/renderer_debug.cpp), drawn with diffuse.vert: how much of one
// light reaches each surface point, its shadow map's verdict alone — white where all of it does,
// black in its shadow, gray in a penumbra — and blue where the surface faces away from it.
// The maps, always, with the soft shadows' depth sampler (the renderer adds the frame's light
// types).
#ifndef SHADELAB_SHADOWS
#define SHADELAB_SHADOWS 1
#endif
#ifndef SHADELAB_SOFT_SHADOWS
#define SHADELAB_SOFT_SHADOWS 1
#endif
#include "common/color.glsl"
#include "common/lights.glsl"

in vec4 worldPos;
in vec4 normal;
in vec2 uv;
in vec4 vertexColor;
uniform int debugLight;  // among the lights that are on
out vec4 outputColor;

void main() {
  vec3 N = normalize(normal.xyz);
  if (!gl_FrontFacing) N = -N;
  vec3 L;
  float d2;
  lightIncidence(debugLight, worldPos.xyz, L, d2);
  vec3 shown = dot(N, L) <= 0.0 ? vec3(0.15, 0.2, 0.6)
                                : vec3(shadowVisibility(debugLight, worldPos.xyz, N, L));
  outputColor = vec4(srgbToLinear(shown), 1.0);
}
