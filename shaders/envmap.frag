#version 330 core
// Environment mapping: slide 43 — at the fragment we have V and N; reflect V about N (slide 37:
// R = V - 2(V.N)N, V running from the eye) and look R up in the sky. Schlick's Fresnel mixes the
// reflection with the Phong-lit surface; `transmission` lets a refracted ray look through the
// surface (one interface, as for a thin shell: the ray does not exit again). The surface entry
// point (common/entry.glsl) lights the surface with Phong's brdf; shade() adds the sky.
#define SHADELAB_OUTPUT_HOOK
#include "common/entry.glsl"
#include "common/phong_brdf.glsl"
#include "common/reflectance.glsl"

uniform samplerCube environment;  // the sky, linear HDR

vec3 sky(vec3 direction) {
  return texture(environment, direction).rgb * environmentIntensity;
}

// A glossy reflection, approximated: the sky's mipmap level whose texels are as wide as the
// lobe (cos^n falls to half at about 1.18 / sqrt(n) radians). The tracer samples the lobe.
vec3 glossySky(vec3 direction) {
#ifdef SHADELAB_GLOSSY  // the material's choices compiled in by the renderer (techniques.cpp)
  if (SHADELAB_GLOSSY == 0) return sky(direction);
#else
  if (glossiness <= 0.0) return sky(direction);
#endif
  float width = 1.18 / sqrt(glossiness);
  float lod = max(0.0, log2(width * environmentSize * 2.0 / 3.14159265));
  return textureLod(environment, direction, lod).rgb * environmentIntensity;
}

vec4 shade(Surface s, vec3 lit) {
  vec3 R = reflect(-s.view, s.normal);
#ifdef SHADELAB_TRANSMISSION
  if (SHADELAB_TRANSMISSION != 0)
#else
  if (transmission > 0.0)
#endif
    lit = mix(lit, sky(refract(-s.view, s.normal, 1.0 / ior)), transmission);
  return vec4(mix(lit, glossySky(R), reflectance(s.normal, s.view)) + emission(s.uv), 1.0);
}
