#version 330 core
// Normal mapping: slides 46-50 — a normal looked up in a texture, stored in tangent space, and
// taken to world space by the interpolated frame: N' = x T + y B + z N (slide 50), Phong-lit.
// The surface entry point (common/entry.glsl) builds the frame; surface() replaces the normal.
#define SHADELAB_SURFACE_HOOK
#include "common/entry.glsl"
#include "common/phong_brdf.glsl"

uniform sampler2D normalMap;  // linear RGB8, or RG8 with z rebuilt (slide 48)

// The material's map settings, compiled in by the renderer (raster/techniques.cpp); a shader
// compiled without them asks the material block.
#ifdef SHADELAB_NORMAL_MAP
#define NORMAL_MAP_ON (SHADELAB_NORMAL_MAP != 0)
#define NORMAL_TWO_CHANNELS (SHADELAB_NORMAL_CHANNELS == 2)
#define NORMAL_DECODE_SLIDE47 (SHADELAB_NORMAL_DECODE == 1)
#define NORMAL_GREEN_DOWN (SHADELAB_NORMAL_GREEN_DOWN != 0)
#else
#define NORMAL_MAP_ON (hasNormalMap != 0)
#define NORMAL_TWO_CHANNELS (normalMapChannels == 2)
#define NORMAL_DECODE_SLIDE47 (normalDecode == 1)
#define NORMAL_GREEN_DOWN (normalGreenDown != 0)
#endif

vec3 tangentSpaceNormal(vec2 uv) {
  vec3 bytes = texture(normalMap, uv).rgb * 255.0;
  vec3 n = NORMAL_DECODE_SLIDE47 ? bytes / 128.0 - 1.0 : bytes / 127.5 - 1.0;
  if (NORMAL_TWO_CHANNELS) n.z = sqrt(max(0.0, 1.0 - dot(n.xy, n.xy)));  // x²+y²+z² = 1
  if (NORMAL_GREEN_DOWN) n.y = -n.y;
  n.xy *= normalStrength;
  return normalize(n);
}

void surface(inout Surface s) {
  // No frame where the mesh has no tangents: the interpolated normal stays.
  if (NORMAL_MAP_ON && dot(s.tangent, s.tangent) > 0.0)
    s.normal = tangentToWorld(s, tangentSpaceNormal(s.uv));
}
