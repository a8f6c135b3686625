// Lights and the Phong model (slide 34), in world space: point lights attenuated by 1/d^2,
// spots a point light times a cone, directional lights without falloff (docs/shading.md).
// The lights, ambient, specularColor, shininess and blinnPhong come from the blocks.
#include "common/blocks.glsl"
#include "common/shadows.glsl"

// A spot's cone: 1 within its inner angle, 0 beyond its outer one, smoothstep in cos between.
// `fromLight`: the unit vector from the light to the point.
float spotCone(int i, vec3 fromLight) {
  float c = dot(fromLight, lights[i].direction);
  float outer = lights[i].cosOuter, inner = lights[i].cosInner;
  if (inner - outer < 1e-6) return c >= outer ? 1.0 : 0.0;
  return smoothstep(outer, inner, c);
}

// Light i at world position P: L, the unit vector toward the light; d2, what its intensity is
// divided by there (the squared distance; 1 for a directional light); and the returned factor
// it is multiplied by (a spot's cone, else 1).
// Spots and directional lights are compiled in where a light that is on is one
// (SHADELAB_LIGHT_TYPES, set by the renderer): a software rasterizer runs every branch.
float lightIncidence(int i, vec3 P, out vec3 L, out float d2) {
#ifdef SHADELAB_LIGHT_TYPES
  if (lights[i].type == SHADELAB_LIGHT_DIRECTIONAL) {
    L = -lights[i].direction;
    d2 = 1.0;
    return 1.0;
  }
#endif
  L = lights[i].position - P;
  float dist = length(L);  // not L.length(): in GLSL that is the component count, 3
  L /= dist;
  d2 = dist * dist;
#ifdef SHADELAB_LIGHT_TYPES
  return lights[i].type == SHADELAB_LIGHT_SPOT ? spotCone(i, -L) : 1.0;
#else
  return 1.0;
#endif
}

// Slide 32: R is V reflected in the plane with normal N; light arriving along R reflects
// straight into the eye, and (L.R)^alpha says how much arrives from nearby directions.
// The renderer compiles the model in (SHADELAB_SPECULAR 0: Phong, 1: Blinn-Phong, by the
// material's technique): a software rasterizer runs both sides of a branch; a shader compiled
// without it asks the material block.
float specularTerm(vec3 N, vec3 L, vec3 V) {
#ifdef SHADELAB_SPECULAR
  const bool blinn = SHADELAB_SPECULAR == 1;
#else
  bool blinn = blinnPhong != 0;
#endif
  if (blinn) return pow(max(0.0, dot(N, normalize(L + V))), shininess);
  vec3 R = reflect(-V, N);
  return pow(max(0.0, dot(L, R)), shininess);
}

// M = ambient + sum over lights of (c_diff max(0, N.L) L_diff + c_spec (L.R)^alpha L_spec) / d^2
// (for a spot times its cone; for a directional light without the 1/d^2).
// P is the fragment's world position, N the unit normal, V the unit vector toward the eye.
// The loop's length: the renderer writes the number of lights that are on into its programs
// (SHADELAB_LIGHT_COUNT, a program per count), so that the compiler knows it; a shader compiled
// without it reads the lights block's lightCount.
#ifdef SHADELAB_LIGHT_COUNT
#define SHADELAB_LIGHTS SHADELAB_LIGHT_COUNT
#else
#define SHADELAB_LIGHTS lightCount
#endif
// One light's c_diff max(0, N.L) L_diff + c_spec (L.R)^alpha L_spec, before the 1/d^2, cone and
// shadow: 0 where the light is behind the surface (no diffuse, no highlight).
vec3 phongTerm(vec3 N, vec3 L, vec3 V, vec3 albedo, vec3 lightColor, vec3 lightSpecular) {
  float NdotL = dot(N, L);
  if (NdotL <= 0.0) return vec3(0.0);
  vec3 diffuse = albedo * NdotL * lightColor;
  vec3 specular = specularColor * specularTerm(N, L, V) * lightSpecular;
  return diffuse + specular;
}

// The whole sum, for a shader with its own main() (fur); the surface entry point
// (common/entry.glsl) loops the lights itself.
vec3 phong(vec3 P, vec3 N, vec3 V, vec3 albedo) {
  vec3 color = ambient * albedo;
  for (int i = 0; i < SHADELAB_LIGHTS; ++i) {
    vec3 L;
    float d2;
    float cone = lightIncidence(i, P, L, d2);
    if (dot(N, L) <= 0.0) continue;  // the light is behind the surface
    vec3 term = phongTerm(N, L, V, albedo, lights[i].color, lights[i].specular);
    color += term / d2 * cone * shadowVisibility(i, P, N, L);
  }
  return color;
}
