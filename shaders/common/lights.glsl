// Point lights and the Phong model (slide 34), in world space, each light attenuated by 1/d^2.
// The lights, ambient, specularColor, shininess and blinnPhong come from the blocks.
#include "common/blocks.glsl"

// Slide 32: R is V reflected in the plane with normal N; light arriving along R reflects
// straight into the eye, and (L.R)^alpha says how much arrives from nearby directions.
float specularTerm(vec3 N, vec3 L, vec3 V) {
  if (blinnPhong != 0) return pow(max(0.0, dot(N, normalize(L + V))), shininess);
  vec3 R = reflect(-V, N);
  return pow(max(0.0, dot(L, R)), shininess);
}

// M = ambient + sum over lights of (c_diff max(0, N.L) L_diff + c_spec (L.R)^alpha L_spec) / d^2.
// P is the fragment's world position, N the unit normal, V the unit vector toward the eye.
vec3 phong(vec3 P, vec3 N, vec3 V, vec3 albedo) {
  vec3 color = ambient * albedo;
  for (int i = 0; i < lightCount; ++i) {
    vec3 L = lights[i].position - P;
    float dist = length(L);
    L /= dist;
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) continue;  // the light is behind the surface: no diffuse, no highlight
    vec3 diffuse = albedo * NdotL * lights[i].color;
    vec3 specular = specularColor * specularTerm(N, L, V) * lights[i].specular;
    color += (diffuse + specular) / (dist * dist);
  }
  return color;
}
