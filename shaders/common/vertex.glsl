// The vertex stage the lit techniques share (shaders/surface.vert): slide 25's two matrices,
// the tangent frame (slides 49-50), and the mirror pass's clip plane (ViewBlock).
#include "common/blocks.glsl"

layout(location = SHADELAB_ATTRIBUTE_POSITION) in vec3 vPosition;
layout(location = SHADELAB_ATTRIBUTE_NORMAL) in vec3 vNormal;
layout(location = SHADELAB_ATTRIBUTE_UV) in vec2 vUV;
layout(location = SHADELAB_ATTRIBUTE_TANGENT) in vec4 vTangent;  // xyz: dp/du; w: handedness,
                                                                 // B = w cross(N, T); 0 if none
layout(location = SHADELAB_ATTRIBUTE_COLOR) in vec4 vColor;  // a model's vertex color; (1, 1, 1,
                                                             // 1) where it has none

uniform mat4 transform;      // full transform: model space to screen space
uniform mat4 toWorld;        // model space to world space
uniform mat3 normalToWorld;  // inverse transpose of toWorld: right under non-uniform scale too

out vec4 worldPos;
out vec4 normal;
out vec2 uv;
out vec4 vertexColor;
out vec4 tangent;  // world space; w flips with a mirroring transform (the mirror pass)

void emitVertex(vec3 position, vec3 n) {
  gl_Position = transform * vec4(position, 1.0);
  worldPos = toWorld * vec4(position, 1.0);
  normal = vec4(normalToWorld * n, 0.0);
  uv = vUV;
  vertexColor = vColor;
  gl_ClipDistance[0] = dot(clipPlane, worldPos);
}

void emitTangent(vec4 t) {
  mat3 m = mat3(toWorld);
  tangent = vec4(m * t.xyz, determinant(m) < 0.0 ? -t.w : t.w);
}
