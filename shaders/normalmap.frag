#version 330 core
// Normal mapping: slides 46-50 — a normal looked up in a texture, stored in tangent space, and
// taken to world space by the interpolated frame: N' = x T + y B + z N (slide 50), Phong-lit.
#include "common/color.glsl"
#include "common/lights.glsl"
#include "common/surface.glsl"

in vec2 uv;
in vec4 normal;
in vec4 worldPos;
in vec4 tangent;

uniform sampler2D pixels;
uniform sampler2D normalMap;  // linear RGB8, or RG8 with z rebuilt (slide 48)

out vec4 outputColor;

vec3 tangentSpaceNormal() {
  vec3 bytes = texture(normalMap, uv).rgb * 255.0;
  vec3 n = normalDecode == 1 ? bytes / 128.0 - 1.0 : bytes / 127.5 - 1.0;
  if (normalMapChannels == 2) n.z = sqrt(max(0.0, 1.0 - dot(n.xy, n.xy)));  // x²+y²+z² = 1
  if (normalGreenDown != 0) n.y = -n.y;
  n.xy *= normalStrength;
  return normalize(n);
}

void main() {
  vec3 N = normalize(normal.xyz);
  // Interpolation bends the frame: make T perpendicular to N again; B follows from both.
  vec3 T = tangent.xyz - N * dot(N, tangent.xyz);
  float length_T = length(T);
  T = length_T > 1e-6 ? T / length_T : vec3(0.0);
  vec3 B = (tangent.w < 0.0 ? -1.0 : 1.0) * cross(N, T);
  vec3 mapped = N;
  if (hasNormalMap != 0 && length_T > 1e-6) {
    vec3 n = tangentSpaceNormal();
    mapped = normalize(n.x * T + n.y * B + n.z * N);
  }
  if (!gl_FrontFacing) mapped = -mapped;  // the teapot is open: light the inside from inside

  vec3 shown;
  if (debugView == 1) shown = mapped * 0.5 + 0.5;
  else if (debugView == 2) shown = T * 0.5 + 0.5;
  else if (debugView == 3) shown = tangent.w < 0.0 ? vec3(0.9, 0.1, 0.1) : vec3(0.1, 0.8, 0.1);
  else if (debugView == 4) shown = vec3(fract(uv), 0.0);
  if (debugView != 0) {
    outputColor = vec4(srgbToLinear(shown), 1.0);
    return;
  }
  vec3 V = normalize(cameraPos - worldPos.xyz);
  vec3 albedo = texture(pixels, uv).rgb * materialColor * vertexColor.rgb;
  outputColor = vec4(phong(worldPos.xyz, mapped, V, albedo) + emission(uv), 1.0);
}
