#version 330 core
// My fragment shader (slide 27) on shadelab's surface entry point (common/entry.glsl): I write
// what one light reflects toward the eye; the entry point sums the scene's lights, each divided
// by its squared distance (1/d^2), in world space.
#include "common/entry.glsl"

vec3 brdf(Surface s, LightSample l) {
  return s.albedo * max(0.0, dot(l.L, s.normal)) * l.color;
}
