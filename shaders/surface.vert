#version 330 core
// The vertex stage of the lit techniques and of the surface entry point (common/entry.glsl):
// slide 25's two matrices, the tangent frame, the mirror pass's clip plane (common/vertex.glsl).
#include "common/vertex.glsl"

void main() {
  emitVertex(vPosition, vNormal);
  emitTangent(vTangent);
}
