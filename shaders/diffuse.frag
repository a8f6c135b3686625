#version 330 core
// Diffuse: slide 27, as it is meant — a world-space point light with 1/d^2 attenuation (or a
// spot, or a directional light: common/lights.glsl).
#include "common/blocks.glsl"
#include "common/lights.glsl"
#include "common/surface.glsl"

// Slide 27's names for the one light it uses: the first light of the lights block.
#define lightPos lights[0].position  // light position in world space
#define lightColor lights[0].color  // slide 27: vec3(10, 10, 8), here times the scene's exposure

in vec2 uv;         // interpolated texture coordinates
in vec4 normal;     // interpolated normal, world space
in vec4 worldPos;   // world space position of fragment

uniform sampler2D pixels;  // texture sampler (sRGB: decoded to linear on sampling)

out vec4 outputColor;

void main() {
  vec3 L = lightPos - worldPos.xyz;
  float dist = length(L);  // not L.length(): in GLSL that is the component count, 3
  L = normalize(L);
  float attenuation = 1.0 / (dist * dist);
  // The other light types (common/lights.glsl): a spot's cone, a directional light's direction.
#ifdef SHADELAB_LIGHT_TYPES  // the renderer's define where a spot or directional light is on
  if (lights[0].type == SHADELAB_LIGHT_SPOT) attenuation *= spotCone(0, -L);
  if (lights[0].type == SHADELAB_LIGHT_DIRECTIONAL) {
    L = -lights[0].direction;
    attenuation = 1.0;
  }
#endif
  // Interpolation shortens normals; a back face (the teapot is open) is lit from its own side.
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  attenuation *= shadowVisibility(0, worldPos.xyz, N, L);  // 1 without shadows
  vec3 color = texture(pixels, uv).rgb * materialColor * vertexColor.rgb;
  outputColor = vec4(color * max(0.0, dot(L, N)) * attenuation * lightColor + emission(uv), 1.0);
}
