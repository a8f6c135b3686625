#version 330 core
// A physically plausible brdf on the surface entry point, for `check --as brdf`'s tests
// (tests/gl/test_gl_brdf_lab.cpp breaks it one line at a time): a diffuse term that throws more
// light back toward the light, and a normalized Phong lobe, (n + 2) / (2 pi) (R.V)^n, dimmed at
// grazing by a Fresnel-like factor of H.V. Each is the same with L and V swapped (R(L).V =
// R(V).L, H.V = H.L), the cosine of L is applied once, and nothing comes from below the horizon.
#include "common/entry.glsl"

uniform float n;   // param 20 [1, 1000] the lobe's exponent
uniform float ks;  // param 0.3 [0, 1] the lobe's share of the energy

vec3 brdf(Surface s, LightSample l) {
  float NL = dot(s.normal, l.L), NV = dot(s.normal, s.view);
  if (NL <= 0.0 || NV <= 0.0) return vec3(0.0);
  float back = (1.0 + 2.0 * max(dot(l.L, s.view), 0.0)) / 3.0;
  vec3 H = normalize(l.L + s.view);
  float c = 1.0 - dot(H, s.view);  // 0 to 1 (a hair below 0 where H.V rounds past 1)
  float F = 1.0 - 0.5 * c * c * c * c * c;
  vec3 R = reflect(-l.L, s.normal);
  float lobe = F * (n + 2.0) / 2.0 * pow(max(dot(R, s.view), 0.0), n);  // pi f_r of the lobe
  return ((1.0 - ks) * back * s.albedo + ks * lobe) * NL * l.color;
}
