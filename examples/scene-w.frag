#version 330 core
// Scene W (docs/scene-w.md): the one picture raw GL, OpenSceneGraph and three.js were
// timed drawing on the project's VM. One point light, E = color intensity / max(d^2, 0.01)
// max(N.L, 0); diffuse E albedo / pi; normalized Blinn-Phong with Schlick's Fresnel,
// E F (s/8 + 1/4) max(N.H, 0)^s / pi; the output gamma 2.2.
#include "common/blocks.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;

uniform sampler2D pixels;  // the checker, sRGB: decoded on sampling
// Per material (the file's "uniforms"): Fresnel reflectance at normal incidence, the exponent
// s, the texture's repeats.
uniform float F0;
uniform float exponent;
uniform float uvScale;

out vec4 outputColor;

const float PI = 3.14159265;

void main() {
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 L = lights[0].position - worldPos.xyz;
  float d2 = dot(L, L);
  L *= inversesqrt(d2);
  vec3 V = normalize(cameraPos - worldPos.xyz);
  vec3 H = normalize(L + V);
  vec3 E = lights[0].color / max(d2, 0.01) * max(dot(N, L), 0.0);
  vec3 albedo = texture(pixels, uv * uvScale).rgb;
  float F = F0 + (1.0 - F0) * pow(1.0 - max(dot(V, H), 0.0), 5.0);
  vec3 c = E * albedo / PI +
           E * F * (exponent / 8.0 + 0.25) * pow(max(dot(N, H), 0.0), exponent) / PI;
  // Scene W's bytes: gamma 2.2, encoded here (the file's "output": "display" has the renderer
  // store them as they are).
  outputColor = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
