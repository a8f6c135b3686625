#version 330 core
// Phong (slide 34) over the scene's lights, plus a rim light where the surface turns away from
// the eye: (1 - N.V)^rimPower, in the first light's color. rimPower is set by the scene file.
// On the surface entry point (common/entry.glsl, docs/shaders.md): Phong's brdf, and the rim
// added in the output hook.
uniform float rimPower;
uniform float rimStrength;  // param 0.6 [0, 4] how bright the rim light is

#define SHADELAB_OUTPUT_HOOK
#include "common/entry.glsl"
#include "common/phong_brdf.glsl"

vec4 shade(Surface s, vec3 lit) {
  float rim = pow(1.0 - max(0.0, dot(s.normal, s.view)), rimPower);
  vec3 rimColor = lightCount > 0 ? lights[0].color * 0.02 : vec3(0.0);
  return vec4(lit + rim * rimStrength * rimColor, 1.0);
}
