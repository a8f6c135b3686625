#version 330 core
// Environment mapping: slide 43 — at the fragment we have V and N; reflect V about N (slide 37:
// R = V - 2(V.N)N, V running from the eye) and look R up in the sky. Schlick's Fresnel mixes the
// reflection with the Phong-lit surface; `transmission` lets a refracted ray look through the
// surface (one interface, as for a thin shell: the ray does not exit again).
#include "common/lights.glsl"
#include "common/reflectance.glsl"
#include "common/surface.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;

uniform sampler2D pixels;
uniform samplerCube environment;  // the sky, linear HDR

out vec4 outputColor;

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

void main() {
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 V = normalize(cameraPos - worldPos.xyz);  // toward the eye
  vec3 R = reflect(-V, N);
  vec3 surface = phong(worldPos.xyz, N, V, texture(pixels, uv).rgb * materialColor * vertexColor.rgb);
#ifdef SHADELAB_TRANSMISSION
  if (SHADELAB_TRANSMISSION != 0)
#else
  if (transmission > 0.0)
#endif
    surface = mix(surface, sky(refract(-V, N, 1.0 / ior)), transmission);
  outputColor = vec4(mix(surface, glossySky(R), reflectance(N, V)) + emission(uv), 1.0);
}
