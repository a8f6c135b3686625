#version 330 core
// My fragment shader (slide 27): every light of the scene, in world space, falling off as 1/d^2.
#include "common/blocks.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;

uniform sampler2D pixels;  // the material's texture (white when it has none)

out vec4 outputColor;

void main() {
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 albedo = texture(pixels, uv).rgb * materialColor;
  vec3 sum = vec3(0.0);
  for (int i = 0; i < lightCount; ++i) {
    vec3 L = lights[i].position - worldPos.xyz;
    float dist = length(L);  // not L.length(): that is 3 in GLSL
    L = normalize(L);
    float attenuation = 1.0 / (dist * dist);
    sum += albedo * max(0.0, dot(L, N)) * attenuation * lights[i].color;
  }
  outputColor = vec4(sum, 1.0);
}
