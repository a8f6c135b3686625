#version 330 core
// Diffuse: slide 25 — two matrices, one to the screen and one to world space.
#include "common/blocks.glsl"

layout(location = SHADELAB_ATTRIBUTE_POSITION) in vec3 vPosition;
layout(location = SHADELAB_ATTRIBUTE_NORMAL) in vec3 vNormal;
layout(location = SHADELAB_ATTRIBUTE_UV) in vec2 vUV;
layout(location = SHADELAB_ATTRIBUTE_COLOR) in vec4 vColor;  // a model's vertex color; (1, 1, 1,
                                                             // 1) where it has none

uniform mat4 transform;      // full transform: model space to screen space
uniform mat4 toWorld;        // model space to world space
uniform mat3 normalToWorld;  // inverse transpose of toWorld: right under non-uniform scale too

out vec4 worldPos;
out vec4 normal;
out vec2 uv;
out vec4 vertexColor;

void main() {
  gl_Position = transform * vec4(vPosition, 1.0);
  worldPos = toWorld * vec4(vPosition, 1.0);
  // Slide 25 writes toWorld * vec4(vNormal, 0), which holds for rotation and uniform scale only.
  normal = vec4(normalToWorld * vNormal, 0.0);
  uv = vUV;
  vertexColor = vColor;
  gl_ClipDistance[0] = dot(clipPlane, worldPos);
}
