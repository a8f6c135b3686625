#version 330 core
// Phong: slide 34 — ambient + diffuse + specular, per pixel, in world space, with separate
// diffuse and specular colors for lights and material; Blinn-Phong as an option.
#include "common/lights.glsl"
#include "common/surface.glsl"

in vec2 uv;
in vec4 normal;    // interpolated normal, world space
in vec4 worldPos;  // world space position of fragment

uniform sampler2D pixels;  // diffuse texture (sRGB: decoded to linear on sampling)

out vec4 outputColor;

void main() {
  // Interpolation shortens normals; a back face (the teapot is open) is lit from its own side.
  vec3 N = normalize(normal.xyz) * (gl_FrontFacing ? 1.0 : -1.0);
  vec3 V = normalize(cameraPos - worldPos.xyz);
  vec3 albedo = texture(pixels, uv).rgb * materialColor * vertexColor.rgb;
  outputColor = vec4(phong(worldPos.xyz, N, V, albedo) + emission(uv), 1.0);
}
