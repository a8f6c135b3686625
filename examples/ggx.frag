#version 330 core
// Cook-Torrance with the GGX distribution on the surface entry point (common/entry.glsl): the
// microfacet specular D G F / (4 N.L N.V) with Smith's height-correlated masking (Heitz 2014)
// and Schlick's Fresnel, over a diffuse term that keeps what the coating does not reflect, in
// both directions: rho / pi (1 - F(N.L)) (1 - F(N.V)). Both terms are the same with L and V
// swapped, and nothing comes from below the horizon: `shadelab check ggx.frag --as brdf` holds
// all five properties at the defaults, and `shadelab brdf ggx.frag` plots it.
// brdf() returns what one light gives in the lecture's units: pi f_r N.L times the light
// (docs/shading.md, "BRDF Explorer's files": a Lambert of albedo rho is rho N.L there).
#include "common/entry.glsl"

uniform float roughness;  // param 0.35 [0.03, 1] perceptual roughness: GGX's alpha is its square
uniform float F0;         // param 0.04 [0, 1] reflectance at normal incidence (0.04: plastic)

const float PI = 3.14159265358979;

// D: how many microfacets face H (Trowbridge-Reitz / GGX), per steradian of H.
float ggx(float NH, float a2) {
  float d = NH * NH * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

// G / (4 N.L N.V): Smith's height-correlated masking and shadowing (Heitz 2014, eq. 99).
float visibility(float NL, float NV, float a2) {
  float l = NV * sqrt(NL * NL * (1.0 - a2) + a2);
  float v = NL * sqrt(NV * NV * (1.0 - a2) + a2);
  return 0.5 / (l + v);
}

float schlick(float cosine) {
  float c = 1.0 - clamp(cosine, 0.0, 1.0);
  return F0 + (1.0 - F0) * c * c * c * c * c;
}

vec3 brdf(Surface s, LightSample l) {
  float NL = dot(s.normal, l.L), NV = dot(s.normal, s.view);
  if (NL <= 0.0 || NV <= 0.0) return vec3(0.0);
  vec3 H = normalize(l.L + s.view);
  float NH = clamp(dot(s.normal, H), 0.0, 1.0);
  float a = roughness * roughness, a2 = a * a;
  float specular = ggx(NH, a2) * visibility(NL, NV, a2) * schlick(dot(H, s.view));
  vec3 diffuse = s.albedo / PI * (1.0 - schlick(NL)) * (1.0 - schlick(NV));
  return PI * NL * (diffuse * l.color + specular * l.specular);
}
