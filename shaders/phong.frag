#version 330 core
// Phong: slide 34 — ambient + diffuse + specular, per pixel, in world space, with separate
// diffuse and specular colors for lights and material; Blinn-Phong by SHADELAB_SPECULAR
// (common/lights.glsl: specularTerm). The surface entry point (common/entry.glsl) builds the
// surface and loops the lights; this shader is its brdf.
#include "common/entry.glsl"
#include "common/phong_brdf.glsl"
