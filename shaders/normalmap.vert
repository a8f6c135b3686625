#version 330 core
// Normal mapping: the shared vertex stage plus the tangent frame (slides 49-50).
#include "common/vertex.glsl"

layout(location = 3) in vec4 vTangent;  // xyz: dp/du; w: handedness, B = w cross(N, T)

out vec4 tangent;  // world space; w flips with a mirroring transform (the mirror pass)

void main() {
  emitVertex(vPosition, vNormal);
  mat3 m = mat3(toWorld);
  tangent = vec4(m * vTangent.xyz, determinant(m) < 0.0 ? -vTangent.w : vTangent.w);
}
