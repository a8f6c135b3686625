// The vertex stage the lit techniques share: slide 25's two matrices, and the mirror pass's
// clip plane (ViewBlock).
#include "common/blocks.glsl"

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUV;
layout(location = 4) in vec4 vColor;  // a model's vertex color; (1, 1, 1, 1) where it has none

uniform mat4 transform;      // full transform: model space to screen space
uniform mat4 toWorld;        // model space to world space
uniform mat3 normalToWorld;  // inverse transpose of toWorld: right under non-uniform scale too

out vec4 worldPos;
out vec4 normal;
out vec2 uv;
out vec4 vertexColor;

void emitVertex(vec3 position, vec3 n) {
  gl_Position = transform * vec4(position, 1.0);
  worldPos = toWorld * vec4(position, 1.0);
  normal = vec4(normalToWorld * n, 0.0);
  uv = vUV;
  vertexColor = vColor;
  gl_ClipDistance[0] = dot(clipPlane, worldPos);
}
