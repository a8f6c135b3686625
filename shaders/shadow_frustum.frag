#version 330 core
// shadow.debug=frustum: the lines in one color, yellow (not beyond 1: the post pass's filter
// would spread a brighter one into the pixels beside them).
out vec4 outputColor;

void main() {
  outputColor = vec4(1.0, 0.6, 0.0, 1.0);
}
