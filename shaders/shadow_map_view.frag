#version 330 core
// shadow.debug=map (src/raster/renderer_debug.cpp): one light's shadow map as the light sees it,
// its depth as gray from its nearest caster (dark) to the map's far end (light), white where
// nothing was drawn; a point light's six cube faces in a 3 x 2 grid, +x -x +y over -y +z -z.
// The maps, always, with the soft shadows' depth sampler (the renderer adds the frame's light
// types).
#ifndef SHADELAB_SHADOWS
#define SHADELAB_SHADOWS 1
#endif
#ifndef SHADELAB_SOFT_SHADOWS
#define SHADELAB_SOFT_SHADOWS 1
#endif
#include "common/color.glsl"
#include "common/shadows.glsl"

in vec2 uv;
uniform int debugLight;  // among the lights that are on
out vec4 outputColor;

void main() {
  int i = debugLight;
  vec3 shown = vec3(0.02, 0.02, 0.03);
  if (shadowLight[i].w >= 0.0) {
    vec2 grid = lights[i].type == SHADELAB_LIGHT_POINT ? vec2(3.0, 2.0) : vec2(1.0);
    float cell = min(viewportSize.x / grid.x, viewportSize.y / grid.y);
    vec2 p = (gl_FragCoord.xy - 0.5 * (viewportSize - grid * cell)) / cell;  // in cells
    if (all(greaterThanEqual(p, vec2(0.0))) && all(lessThan(p, grid))) {
      vec2 c = floor(p);
      int face = int(c.x) + 3 * int(grid.y - 1.0 - c.y);  // the top row first
      float d = texture(shadowDepths, vec3(p - c, shadowLight[i].w + float(face))).r;
      float nearest = shadowArea[i].w, far = shadowArea[i].z;
      float z = (shadowLinearDepth(i, d) - nearest) / max(far - nearest, 1e-6);
      shown = vec3(d >= 1.0 ? 1.0 : 0.85 * clamp(z, 0.0, 1.0));
    }
  }
  outputColor = vec4(srgbToLinear(shown), 1.0);
}
