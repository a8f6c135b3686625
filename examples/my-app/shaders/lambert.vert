#version 330 core
// My vertex shader (slide 25): two matrices, one to the screen and one to world space.
#include "common/blocks.glsl"  // shadelab's uniform blocks: view, lights, material

layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUV;
layout(location = 4) in vec4 vColor;  // a model's vertex color, white where it has none

uniform mat4 transform;      // model space to screen space
uniform mat4 toWorld;        // model space to world space
uniform mat3 normalToWorld;  // for normals: the inverse transpose of toWorld

out vec4 worldPos;
out vec4 normal;
out vec2 uv;
out vec4 vertexColor;  // what the surface entry point multiplies the albedo by

void main() {
  gl_Position = transform * vec4(vPosition, 1.0);
  worldPos = toWorld * vec4(vPosition, 1.0);
  normal = vec4(normalToWorld * vNormal, 0.0);
  uv = vUV;
  vertexColor = vColor;
  gl_ClipDistance[0] = dot(clipPlane, worldPos);  // shadelab's mirrors clip here
}
