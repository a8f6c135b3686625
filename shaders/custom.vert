#version 330 core
// The vertex stage of a custom material that names only its fragment shader: the lab's outputs
// (common/vertex.glsl: worldPos, normal, uv, vertexColor, tangent), and the same values under the
// names other tools' built-in vertex stages hand on — glslViewer's default scene shader (world
// space: v_position, v_normal, v_texcoord, v_color; MODEL_VERTEX_* say which, as it does) and
// LearnOpenGL's lighting chapters (FragPos, Normal, TexCoords). What the fragment stage does not
// read, the linker drops.
#include "common/vertex.glsl"

out vec4 v_position;
out vec3 v_normal;
out vec2 v_texcoord;
out vec4 v_color;
out vec3 FragPos;
out vec3 Normal;
out vec2 TexCoords;

void main() {
  emitVertex(vPosition, vNormal);
  emitTangent(vTangent);
  v_position = worldPos;
  v_normal = normal.xyz;
  v_texcoord = uv;
  v_color = vertexColor;
  FragPos = worldPos.xyz;
  Normal = normal.xyz;
  TexCoords = uv;
}
