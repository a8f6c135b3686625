#version 330 core
// Shell fur: slides 54-60 — the strand texture holds each texel's strand length; shell i, at
// height h = i / shells, shows only where a strand reaches above h, so strands thin out toward
// their tips; the roots are darker (fur shadows itself). Shell 0 is the skin.
#include "common/lights.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;
flat in int shell;

uniform sampler2D pixels;   // fur color
uniform sampler2D strands;  // strand length per texel, 0: none

out vec4 outputColor;

void main() {
  float h = float(shell) / float(shellCount);
  float alpha = 1.0;
  if (shell > 0) {
    float strand = texture(strands, uv * strandScale).r;
    if (strand <= h) discard;
    alpha = clamp((strand - h) * 12.0, 0.0, 1.0);  // soft tips
  }
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 V = normalize(cameraPos - worldPos.xyz);
  vec3 albedo = texture(pixels, uv).rgb * materialColor * mix(rootShade, 1.0, h);
  outputColor = vec4(phong(worldPos.xyz, N, V, albedo), alpha);
}
