#version 330 core
// A planar mirror's surface (slides 38-42): Phong-lit, over the mirrored scene the renderer drew
// behind it — in the frame buffer (stencil method) or in a texture (render-to-texture method).
#include "common/lights.glsl"
#include "common/reflectance.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;

uniform sampler2D pixels;
uniform int mirrorMode;        // 0: blended over the stencil reflection, 1: mixed with the
                               // reflection texture, 2: the surface alone (seen from behind)
uniform sampler2D reflection;  // mode 1: the mirrored scene, screen-aligned

out vec4 outputColor;

void main() {
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 V = normalize(cameraPos - worldPos.xyz);
  vec3 surface = phong(worldPos.xyz, N, V, texture(pixels, uv).rgb * materialColor);
  float F = reflectance(N, V);
  if (mirrorMode == 0) {
    // Blending: surface (1 - F) + reflection F, the surface's part premultiplied here: an 8-bit
    // target clamps what the shader writes before blending, which would clamp a highlight
    // brighter than 1 before the (1 - F) dims it.
    outputColor = vec4(surface * (1.0 - F), 1.0 - F);
  } else if (mirrorMode == 1) {
    vec3 mirrored = texture(reflection, gl_FragCoord.xy / viewportSize).rgb;
    outputColor = vec4(mix(surface, mirrored, F), 1.0);
  } else {
    outputColor = vec4(surface, 1.0);
  }
}
