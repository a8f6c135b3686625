#version 330 core
// Cel shading: the diffuse term of slide 27, cut into flat bands, plus a hard-edged highlight,
// written on the surface entry point (common/entry.glsl): brdf() is what one light gives, and
// the entry point loops the scene's lights — points, spots, suns — with their cones and shadows.
// The uniforms with a "param" annotation become Params: widgets in the viewer, --set keys.
#define SHADELAB_OUTPUT_HOOK  // this file writes shade(): the outline
#include "common/entry.glsl"

uniform int bands;       // param 4 [1, 8] number of flat bands the light falls into
uniform float edge;      // param 0.35 [0, 1] how dark the silhouette outline is (0: black)
uniform vec3 shadowTint; // color 0.25,0.2,0.35 the color the darkest band takes

vec3 brdf(Surface s, LightSample l) {
  float lit = max(0.0, dot(s.normal, l.L));
  // Quantize the lighting, not the color: each band a flat level.
  float band = ceil(lit * float(bands)) / float(bands);
  vec3 level = mix(shadowTint, vec3(1.0), band);
  float highlight = pow(max(0.0, dot(reflect(-l.L, s.normal), s.view)), shininess);
  return s.albedo * level * l.color + specularColor * step(0.5, highlight) * l.specular;
}

vec4 shade(Surface s, vec3 lit) {
  float rim = dot(s.normal, s.view) < 0.25 ? edge : 1.0;  // an outline where it turns away
  return vec4(lit * rim, 1.0);
}
