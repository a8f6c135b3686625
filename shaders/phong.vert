#version 330 core
// phong: the shared surface vertex stage (common/vertex.glsl).
#include "common/vertex.glsl"

void main() {
  emitVertex(vPosition, vNormal);
}
