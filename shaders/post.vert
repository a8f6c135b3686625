#version 330 core
// The post pass: a screen quad, as in the course template.
layout(location = 0) in vec2 vPosition;
layout(location = 1) in vec2 vUV;
out vec2 uv;

void main() {
  uv = vUV;
  gl_Position = vec4(vPosition, 0.0, 1.0);
}
