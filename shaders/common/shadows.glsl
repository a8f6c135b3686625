// Shadow maps (src/raster/renderer_shadows.cpp): how much of light i reaches a point, looked up
// in its map — a layer of one depth texture array per spot or directional light, six per point
// light (a cube's faces) — with percentage-closer filtering. The maps' matrices and settings:
// ShadowBlock (common/abi.h).
#include "common/blocks.glsl"

uniform sampler2DArrayShadow shadowMaps;
#ifdef SHADELAB_SOFT_SHADOWS
uniform sampler2DArray shadowDepths;  // the same maps without comparison: the depths themselves

#define SHADOW_BLOCKER_TAPS 16
#define SHADOW_FILTER_TAPS 32
#define SHADOW_MAX_TEXELS 64.0  // the widest blocker search and penumbra radius, map texels

// Light i's map depth d (0 to 1) as a distance from the light along the map's axis.
float shadowLinearDepth(int i, float d) {
  float n = shadowArea[i].y, f = shadowArea[i].z;
  if (shadowTexel[i].y != 0.0) return n + d * (f - n);  // orthographic: depth is linear
  return 2.0 * n * f / (f + n - (2.0 * d - 1.0) * (f - n));
}

// Soft shadows of an area light (PCSS): the blockers' mean depth zb over the region through
// which the light's disc sees the receiver (depth zr) gives the penumbra's radius, K (zr - zb)
// / (zb zr) texels for a sphere of radius R (K = R / a texel's size at distance 1), K (zr - zb)
// for a sun disc of angular radius a (K = tan a / a texel's size); that many texels are then
// filtered. Each tap is compared with the receiver's plane at the tap (N, in the maps' world),
// not with its centre's depth, so a tilted receiver does not shadow itself across the filter.
// Taps: a Vogel disc turned per pixel (interleaved gradient noise).
float softShadow(int i, int layer, vec3 world, vec3 N, vec4 clip, vec3 s, float texel) {
  vec2 texelStep = 1.0 / vec2(textureSize(shadowMaps, 0).xy);
  bool ortho = shadowTexel[i].y != 0.0;
  // The receiver's plane as depth against the map's uv: from two points on it a texel away.
  vec3 t1 = normalize(cross(N, abs(N.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
  vec3 t2 = cross(N, t1);
  vec4 c1 = shadowMatrix[layer] * vec4(world + t1 * texel, 1.0);
  vec4 c2 = shadowMatrix[layer] * vec4(world + t2 * texel, 1.0);
  vec3 d1 = c1.xyz / c1.w * 0.5 + 0.5 - s, d2 = c2.xyz / c2.w * 0.5 + 0.5 - s;
  mat2 uvs = mat2(d1.xy, d2.xy);
  float det = determinant(uvs);
  vec2 slope = abs(det) > 1e-14 ? vec2(d1.z, d2.z) * inverse(uvs) : vec2(0.0);
  slope = clamp(slope, vec2(-4.0), vec2(4.0));  // a plane seen edge-on from the light

  float zr = ortho ? shadowLinearDepth(i, s.z) : clip.w;
  float K = shadowArea[i].x, zNear = max(shadowArea[i].w, 1e-4);
  float search = ortho ? K * (zr - zNear) : K * (zr - zNear) / (zNear * zr);
  search = clamp(search, 1.0, SHADOW_MAX_TEXELS);
  float noise = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  float angle = 6.2831853 * noise;
  vec2 dir = vec2(cos(angle), sin(angle));
  const mat2 golden = mat2(-0.7373688, 0.6754903, -0.6754903, -0.7373688);  // 2.39996 rad

  float blockers = 0.0, zSum = 0.0;
  vec2 d = dir;
  for (int k = 0; k < SHADOW_BLOCKER_TAPS; ++k) {
    vec2 offset = d * sqrt((float(k) + 0.5) / float(SHADOW_BLOCKER_TAPS)) * search * texelStep;
    float depth = texture(shadowDepths, vec3(s.xy + offset, float(layer))).r;
    if (depth < s.z + dot(slope, offset)) {
      blockers += 1.0;
      zSum += shadowLinearDepth(i, depth);
    }
    d = golden * d;
  }
  if (blockers == 0.0) return 1.0;  // nothing between this point and any of the light
  float zb = zSum / blockers;
  float radius = ortho ? K * (zr - zb) : K * (zr - zb) / (max(zb, 1e-4) * zr);
  radius = clamp(radius, 0.5, SHADOW_MAX_TEXELS);
  float sum = 0.0;
  d = dir;
  for (int k = 0; k < SHADOW_FILTER_TAPS; ++k) {
    vec2 offset = d * sqrt((float(k) + 0.5) / float(SHADOW_FILTER_TAPS)) * radius * texelStep;
    sum += texture(shadowMaps, vec4(s.xy + offset, float(layer), s.z + dot(slope, offset)));
    d = golden * d;
  }
  return sum / float(SHADOW_FILTER_TAPS);
}
#endif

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
    if (lights[i].type == SHADELAB_LIGHT_POINT) layer += cubeFace(v);
  }
  float cosTheta = clamp(dot(N, L), 0.0, 1.0);
  float normalTexels =
      shadowNormalOffset * (float(shadowPcfRadius) + 1.5) * sqrt(1.0 - cosTheta * cosTheta);
  vec3 moved = world + (normalize(toMaps * L) * shadowBias + normalize(toMaps * N) *
                        normalTexels) * texel;
  vec4 clip = shadowMatrix[layer] * vec4(moved, 1.0);
  vec3 s = clip.xyz / clip.w * 0.5 + 0.5;
  if (clip.w <= 0.0 || any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
#ifdef SHADELAB_SOFT_SHADOWS
  if (shadowArea[i].x > 0.0)
    return softShadow(i, layer, moved, normalize(toMaps * N), clip, s, texel);
#endif
  vec2 texelStep = 1.0 / vec2(textureSize(shadowMaps, 0).xy);
  float sum = 0.0;
  for (int y = -shadowPcfRadius; y <= shadowPcfRadius; ++y)
    for (int x = -shadowPcfRadius; x <= shadowPcfRadius; ++x)
      sum += texture(shadowMaps, vec4(s.xy + vec2(x, y) * texelStep, float(layer), s.z));
  float taps = float(2 * shadowPcfRadius + 1);
  return sum / (taps * taps);
#endif
}
