#version 330 core
// The skybox: a screen quad on the far plane (depth 1), drawn where nothing else was.
layout(location = 0) in vec2 vPosition;
out vec2 ndc;

void main() {
  ndc = vPosition;
  gl_Position = vec4(vPosition, 1.0, 1.0);
  gl_ClipDistance[0] = 1.0;  // never clipped, also inside a mirror's view
}
