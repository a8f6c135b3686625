#version 330 core
// Phong (slide 34) over the scene's lights, plus a rim light where the surface turns away from
// the eye: (1 - N.V)^rimPower, in the first light's color. rimPower is set by the scene file.
#include "common/lights.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;

uniform sampler2D pixels;
uniform float rimPower;
uniform float rimStrength;  // param 0.6 [0, 4] how bright the rim light is

out vec4 outputColor;

void main() {
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 V = normalize(cameraPos - worldPos.xyz);
  vec3 albedo = texture(pixels, uv).rgb * materialColor;
  vec3 color = phong(worldPos.xyz, N, V, albedo);
  float rim = pow(1.0 - max(0.0, dot(N, V)), rimPower);
  vec3 rimColor = lightCount > 0 ? lights[0].color * 0.02 : vec3(0.0);
  outputColor = vec4(color + rim * rimStrength * rimColor, 1.0);
}
