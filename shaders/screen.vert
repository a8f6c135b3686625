#version 330 core
// A screen pass's vertex stage (docs/foreign-shaders.md): the screen quad, handing on the
// texture coordinate as glslViewer's billboard (v_texcoord, v_position) and the lab's post pass
// (uv) name it. Shadertoy's shaders read gl_FragCoord instead.
layout(location = 0) in vec2 vPosition;
layout(location = 1) in vec2 vUV;
out vec2 v_texcoord;
out vec4 v_position;
out vec2 uv;

void main() {
  v_texcoord = vUV;
  uv = vUV;
  v_position = vec4(vPosition, 0.0, 1.0);
  gl_Position = v_position;
}
