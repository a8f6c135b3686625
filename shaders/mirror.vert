#version 330 core
// mirror: the shared surface vertex stage (common/vertex.glsl).
#include "common/vertex.glsl"

void main() {
  emitVertex(vPosition, vNormal);
}
