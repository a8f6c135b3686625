// How much of a mirror-like surface's color is reflection: a constant, or Schlick's Fresnel
// (reflectivity and fresnel: MaterialBlock).
#include "common/blocks.glsl"

// Schlick: F = F0 + (1 - F0)(1 - N.V)^5, from F0 facing the eye to 1 at grazing angles.
float reflectance(vec3 N, vec3 V) {
#ifdef SHADELAB_FRESNEL  // the material's choice compiled in by the renderer: no branch to run
  if (SHADELAB_FRESNEL == 0) return reflectivity;
#else
  if (fresnel == 0) return reflectivity;
#endif
  float c = clamp(dot(N, V), 0.0, 1.0);
  return reflectivity + (1.0 - reflectivity) * pow(1.0 - c, 5.0);
}
