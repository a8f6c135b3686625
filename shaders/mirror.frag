#version 330 core
// A planar mirror's surface (slides 38-42): Phong-lit, over the mirrored scene the renderer drew
// behind it — in the frame buffer (stencil method) or in a texture (render-to-texture method).
// The surface entry point (common/entry.glsl) lights it; shade() puts it over the reflection.
#define SHADELAB_OUTPUT_HOOK
#include "common/entry.glsl"
#include "common/phong_brdf.glsl"
#include "common/reflectance.glsl"

uniform sampler2D reflection;  // SHADELAB_MIRROR_TEXTURE: the mirrored scene, screen-aligned

// How this draw puts the surface over the reflection (SHADELAB_MIRROR_*), compiled in by the
// renderer, a program per mode; a shader compiled without it asks the uniform.
#ifdef SHADELAB_MIRROR_MODE
#define MIRROR_MODE SHADELAB_MIRROR_MODE
#else
uniform int mirrorMode;
#define MIRROR_MODE mirrorMode
#endif

vec4 shade(Surface s, vec3 lit) {
  float F = reflectance(s.normal, s.view);
  if (MIRROR_MODE == SHADELAB_MIRROR_BLENDED) {
    // Blending: surface (1 - F) + reflection F, the surface's part premultiplied here: an 8-bit
    // target clamps what the shader writes before blending, which would clamp a highlight
    // brighter than 1 before the (1 - F) dims it.
    return vec4(lit * (1.0 - F), 1.0 - F);
  } else if (MIRROR_MODE == SHADELAB_MIRROR_TEXTURE) {
    vec3 mirrored = texture(reflection, gl_FragCoord.xy / viewportSize).rgb;
    return vec4(mix(lit, mirrored, F), 1.0);
  }
  return vec4(lit, 1.0);
}
