#version 330 core
// Shell fur: slide 59 — the mesh drawn again and again, each shell pushed out along the normal
// by shellOffset (i * 0.02 for shell i there). Here all shells are one instanced draw
// (shell = shellBase + gl_InstanceID), and shell i takes the object's pose from i / lagShells
// steps ago: the lecture's ring, prevMat[19 - i / 4], of SHADELAB_FUR_HISTORY poses.
#include "common/blocks.glsl"

layout(location = SHADELAB_ATTRIBUTE_POSITION) in vec3 vPosition;
layout(location = SHADELAB_ATTRIBUTE_NORMAL) in vec3 vNormal;
layout(location = SHADELAB_ATTRIBUTE_UV) in vec2 vUV;

uniform mat4 pastToWorld[SHADELAB_FUR_HISTORY];  // [k]: model to world space k steps ago ([0]: now)
uniform int shellBase;         // 0 for the instanced draw; the shell, drawing one at a time

out vec4 worldPos;
out vec4 normal;
out vec2 uv;
flat out int shell;

void main() {
  shell = shellBase + gl_InstanceID;
  mat4 toWorld = pastToWorld[min(shell / lagShells, SHADELAB_FUR_HISTORY - 1)];
  float h = float(shell) / float(shellCount);
  worldPos = toWorld * vec4(vPosition + float(shell) * shellOffset * vNormal, 1.0);
  worldPos.xyz += furGravity * h * h;
  normal = vec4(transpose(inverse(mat3(toWorld))) * vNormal, 0.0);
  uv = vUV;
  gl_Position = viewProj * worldPos;
  gl_ClipDistance[0] = dot(clipPlane, worldPos);
}
