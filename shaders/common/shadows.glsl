// Shadow maps (src/raster/renderer_shadows.cpp): how much of light i reaches a point, looked up
// in its map — a layer of one depth texture array per spot or directional light, six per point
// light (a cube's faces) — with percentage-closer filtering. Mirrored by
// src/raster/blocks.h's ShadowBlock, binding 3.
#include "common/blocks.glsl"

#define MAX_SHADOW_LAYERS (6 * MAX_LIGHTS)

layout(std140) uniform ShadowBlock {  // binding 3
  mat4 shadowMatrix[MAX_SHADOW_LAYERS];  // the maps' world to each layer's clip space
  mat4 shadowToLightWorld;               // this view's world to the maps' (a mirror's reflection)
  vec4 shadowLight[MAX_LIGHTS];          // xyz: position in the maps' world; w: first layer, -1
  vec4 shadowTexel[MAX_LIGHTS];          // x: a texel's world size (at distance 1 if y == 0)
  int shadowsOn;
  float shadowBias;          // texels, toward the light
  float shadowNormalOffset;  // texels, along the normal
  int shadowPcfRadius;       // (2r + 1)^2 taps
};

uniform sampler2DArrayShadow shadowMaps;

// The cube face (+x, -x, +y, -y, +z, -z) a point light's direction v falls in.
int cubeFace(vec3 v) {
  vec3 a = abs(v);
  if (a.x >= a.y && a.x >= a.z) return v.x > 0.0 ? 0 : 1;
  if (a.y >= a.z) return v.y > 0.0 ? 2 : 3;
  return v.z > 0.0 ? 4 : 5;
}

// 1 where light i reaches P (world position, this view), 0 in its shadow, between at edges. N is
// the unit normal, L the unit vector toward the light. The point looked up is moved toward the
// light by shadowBias texels of the map there and along the normal by shadowNormalOffset times
// (the filter's radius + 1.5) times sin(theta) texels — the depth the surface spans under the
// filter's reach at incidence theta — so that a lit surface does not shadow itself (acne), even
// under grazing light, while one lit head-on moves hardly at all (no gap at contact).
float shadowVisibility(int i, vec3 P, vec3 N, vec3 L) {
#ifndef SHADELAB_SHADOWS  // the renderer's program without shadows: nothing to look up
  return 1.0;
#else
  if (shadowsOn == 0 || shadowLight[i].w < 0.0) return 1.0;
  vec3 world = (shadowToLightWorld * vec4(P, 1.0)).xyz;
  mat3 toMaps = mat3(shadowToLightWorld);
  int layer = int(shadowLight[i].w);
  float texel = shadowTexel[i].x;
  if (shadowTexel[i].y == 0.0) {  // a perspective map: texels grow with distance
    vec3 v = world - shadowLight[i].xyz;
    vec3 a = abs(v);
    texel *= max(a.x, max(a.y, a.z));
    if (lights[i].type == 0) layer += cubeFace(v);
  }
  float cosTheta = clamp(dot(N, L), 0.0, 1.0);
  float normalTexels =
      shadowNormalOffset * (float(shadowPcfRadius) + 1.5) * sqrt(1.0 - cosTheta * cosTheta);
  vec3 moved = world + (normalize(toMaps * L) * shadowBias + normalize(toMaps * N) *
                        normalTexels) * texel;
  vec4 clip = shadowMatrix[layer] * vec4(moved, 1.0);
  vec3 s = clip.xyz / clip.w * 0.5 + 0.5;
  if (clip.w <= 0.0 || any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
  vec2 texelStep = 1.0 / vec2(textureSize(shadowMaps, 0).xy);
  float sum = 0.0;
  for (int y = -shadowPcfRadius; y <= shadowPcfRadius; ++y)
    for (int x = -shadowPcfRadius; x <= shadowPcfRadius; ++x)
      sum += texture(shadowMaps, vec4(s.xy + vec2(x, y) * texelStep, float(layer), s.z));
  float taps = float(2 * shadowPcfRadius + 1);
  return sum / (taps * taps);
#endif
}
